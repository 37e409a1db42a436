//! The Taylor-Green vortex on the periodic unit square (Re = 100 by default): a decaying
//! array of vortices with an exact solution, the standard test of viscous flow without
//! walls. u = -U e^{bt} cos(2 pi x) sin(2 pi y), v = U e^{bt} sin(2 pi x) cos(2 pi y),
//! p = -rho U^2 e^{2bt} (cos(4 pi x) + cos(4 pi y)) / 4, b = -8 pi^2 / Re.

use super::cases::{run_scene, RunOptions};
use super::fluid::{add_viscous_fluid, check_viscous_flow, ViscousFluid};
pub use super::fluid::{FlowModel, PhysicalViscosity, Scheme};
use crate::callbacks::{Every, RunState};
use crate::integrators::{RunStats, StepSize};
use crate::neighbors::{CellGrid, NeighborSearch};
use crate::{Kernel, Real, Result, Scene, Vector};
use std::f64::consts::PI;

#[derive(Clone, Debug)]
pub struct TaylorGreenSetup {
    pub particles_per_side: usize,
    pub reynolds: f64,
    /// h / spacing.
    pub smoothing_factor: f64,
    pub model: FlowModel,
}

/// Box side, peak velocity, density.
pub const SIDE: f64 = 1.0;
pub const U: f64 = 1.0;
pub const RHO0: f64 = 1.0;

impl TaylorGreenSetup {
    /// Ramachandran & Puri's case: EDAC with the transport velocity and Adami's viscosity.
    pub fn new(particles_per_side: usize) -> Self {
        TaylorGreenSetup {
            particles_per_side,
            reynolds: 100.0,
            smoothing_factor: 1.0,
            model: FlowModel::default(),
        }
    }
    pub fn spacing(&self) -> f64 {
        SIDE / self.particles_per_side as f64
    }
    pub fn smoothing_length(&self) -> f64 {
        self.smoothing_factor * self.spacing()
    }
    /// c0 = 10 U: Mach 0.1.
    pub fn sound_speed(&self) -> f64 {
        10.0 * U
    }
    pub fn nu(&self) -> f64 {
        U * SIDE / self.reynolds
    }
    /// The decay rate b of the exact solution (velocities go as e^{bt}).
    pub fn decay_rate(&self) -> f64 {
        -8.0 * PI * PI * self.nu() / (SIDE * SIDE)
    }

    /// The exact velocity at (x, y) and time t.
    pub fn velocity(&self, x: f64, y: f64, t: f64) -> [f64; 2] {
        let k = 2.0 * PI / SIDE;
        let e = U * (self.decay_rate() * t).exp();
        [
            -e * (k * x).cos() * (k * y).sin(),
            e * (k * x).sin() * (k * y).cos(),
        ]
    }
    pub fn pressure(&self, x: f64, y: f64, t: f64) -> f64 {
        let k = 4.0 * PI / SIDE;
        -RHO0 * U * U * (2.0 * self.decay_rate() * t).exp() * ((k * x).cos() + (k * y).cos()) / 4.0
    }

    pub fn build<T: Real, K: Kernel>(&self) -> Result<TaylorGreenScene<T, K>> {
        check_viscous_flow(
            self.particles_per_side,
            self.reynolds,
            self.smoothing_factor,
        )?;
        let n = self.particles_per_side;
        let dp = self.spacing();
        let x: Vec<Vector<T, 2>> = (0..n * n)
            .map(|i| {
                let (ix, iy) = (i % n, i / n);
                Vector::<T, 2>::new(T::of((ix as f64 + 0.5) * dp), T::of((iy as f64 + 0.5) * dp))
            })
            .collect();
        let v0: Vec<Vector<T, 2>> = x
            .iter()
            .map(|p| {
                let v = self.velocity(p[0].f64(), p[1].f64(), 0.0);
                Vector::<T, 2>::new(T::of(v[0]), T::of(v[1]))
            })
            .collect();
        let p0: Vec<f64> = x
            .iter()
            .map(|p| self.pressure(p[0].f64(), p[1].f64(), 0.0))
            .collect();
        let terms = self.model.terms(false, false);
        let mut scene = Scene::<T, 2, K>::new(self.smoothing_length())?;
        let viscous = ViscousFluid {
            spacing: dp,
            rho0: RHO0,
            h: self.smoothing_length(),
            c0: self.sound_speed(),
            u_max: U,
            nu: self.nu(),
            edac_alpha: self.model.edac_alpha,
            body_force: [0.0; 3],
        };
        let fluid = add_viscous_fluid(&mut scene, &viscous, x, v0, &p0, None, &terms);
        scene.set_periodic([0.0, 0.0], [SIDE, SIDE], &[0, 1])?;
        scene.prepare()?;
        Ok(TaylorGreenScene {
            scene,
            fluid,
            setup: self.clone(),
        })
    }
}

pub struct TaylorGreenScene<T: Real, K: Kernel> {
    pub scene: Scene<T, 2, K>,
    pub fluid: usize,
    pub setup: TaylorGreenSetup,
}

impl<T: Real, K: Kernel> TaylorGreenScene<T, K> {
    pub fn positions(&self) -> &[Vector<T, 2>] {
        self.scene.positions(self.fluid)
    }
    pub fn velocities(&self) -> Vec<[f64; 2]> {
        let v = self
            .scene
            .field(self.fluid, "v")
            .expect("a fluid has a velocity");
        (0..v.len())
            .map(|i| [v.get(i, 0).f64(), v.get(i, 1).f64()])
            .collect()
    }

    /// Relative L1 error of the velocity magnitude against the exact solution at t
    /// (sum |(|v| - |v_exact|)| / sum |v_exact|, as PySPH reports it).
    pub fn velocity_l1_error(&self, t: f64) -> f64 {
        let (mut num, mut den) = (0.0, 0.0);
        for (x, v) in self.positions().iter().zip(self.velocities()) {
            let e = self.setup.velocity(x[0].f64(), x[1].f64(), t);
            let (m, me) = (v[0].hypot(v[1]), e[0].hypot(e[1]));
            num += (m - me).abs();
            den += me;
        }
        num / den
    }

    /// The smallest distance between two particles over the spacing (clumping shows as
    /// values well below 1).
    pub fn min_pair_distance(&self) -> f64 {
        min_pair_distance(&self.scene, self.fluid, self.setup.spacing())
    }
}

/// Largest speed of any particle.
pub fn max_speed<T: Real, K: Kernel>(scene: &Scene<T, 2, K>, fluid: usize) -> f64 {
    let v = scene.field(fluid, "v").expect("a fluid has a velocity");
    (0..v.len())
        .map(|i| v.get(i, 0).f64().hypot(v.get(i, 1).f64()))
        .fold(0.0, f64::max)
}

pub struct TaylorGreenResult<T: Real, K: Kernel> {
    pub tgv: TaylorGreenScene<T, K>,
    pub stats: RunStats,
    /// (t, largest speed, exact largest speed U e^{bt}).
    pub decay: Vec<(f64, f64, f64)>,
    /// The smallest pair distance over the spacing at each sample.
    pub min_pair_distance: f64,
}

impl<T: Real, K: Kernel> TaylorGreenResult<T, K> {
    /// The decay rate of the peak velocity: a least-squares fit of ln max|v| over time.
    pub fn fitted_decay_rate(&self) -> f64 {
        let pts: Vec<(f64, f64)> = self.decay.iter().map(|d| (d.0, d.1.ln())).collect();
        let n = pts.len() as f64;
        let (st, sy) = pts.iter().fold((0.0, 0.0), |(a, b), p| (a + p.0, b + p.1));
        let (mt, my) = (st / n, sy / n);
        let (mut sxy, mut sxx) = (0.0, 0.0);
        for p in &pts {
            sxy += (p.0 - mt) * (p.1 - my);
            sxx += (p.0 - mt) * (p.0 - mt);
        }
        sxy / sxx
    }
}

/// Runs the vortex to `opts.t_end`, sampling the peak velocity and the smallest pair
/// distance `samples` times.
pub fn run_taylor_green<T: Real, K: Kernel>(
    setup: &TaylorGreenSetup,
    opts: &RunOptions,
    samples: usize,
) -> Result<TaylorGreenResult<T, K>> {
    let mut tgv = setup.build::<T, K>()?;
    let fluid = tgv.fluid;
    let b = setup.decay_rate();
    let mut decay = Vec::new();
    let mut min_distance = f64::INFINITY;
    let spacing = setup.spacing();
    let mut probe = Every::new(
        opts.t_end / samples.max(1) as f64,
        |scene: &Scene<T, 2, K>, state: &RunState| {
            decay.push((state.t, max_speed(scene, fluid), U * (b * state.t).exp()));
            min_distance = min_distance.min(min_pair_distance(scene, fluid, spacing));
            Ok(())
        },
    );
    let stats = run_scene(&mut tgv.scene, opts, StepSize::cfl(opts.cfl), &mut probe)?;
    Ok(TaylorGreenResult {
        tgv,
        stats,
        decay,
        min_pair_distance: min_distance,
    })
}

/// The smallest distance between two particles of a system (across periodic faces), over
/// `spacing`.
pub fn min_pair_distance<T: Real, const D: usize, K: Kernel>(
    scene: &Scene<T, D, K>,
    system: usize,
    spacing: f64,
) -> f64 {
    nearest_neighbour_distances(scene, system)
        .into_iter()
        .fold(f64::INFINITY, f64::min)
        / spacing
}

/// How many particles of a system have no other within `radius` (no more than the
/// kernel's support): the drops a free surface has shed.
pub fn isolated_particles<T: Real, const D: usize, K: Kernel>(
    scene: &Scene<T, D, K>,
    system: usize,
    radius: f64,
) -> usize {
    nearest_neighbour_distances(scene, system)
        .into_iter()
        .filter(|&d| d > radius)
        .count()
}

/// Each particle's distance to its nearest neighbour of the same system (across periodic
/// faces), infinite where none is within the kernel's support.
fn nearest_neighbour_distances<T: Real, const D: usize, K: Kernel>(
    scene: &Scene<T, D, K>,
    system: usize,
) -> Vec<f64> {
    let x = scene.positions(system);
    let mut grid = CellGrid::<T, D>::new(scene.kernel().radius);
    if let Some(p) = scene.periodic() {
        grid.set_periodic(p.clone());
    }
    grid.update(x);
    x.iter()
        .enumerate()
        .map(|(i, xi)| {
            let mut min2 = f64::INFINITY;
            grid.for_each_neighbor(xi, |j, _, r2| {
                if j != i {
                    min2 = min2.min(r2.f64());
                }
            });
            min2.sqrt()
        })
        .collect()
}
