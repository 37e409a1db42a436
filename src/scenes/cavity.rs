//! The lid-driven cavity: a unit square of fluid in no-slip walls whose top (the lid)
//! slides at U = 1, run to a steady state and compared with Ghia, Ghia & Shin (1982) along
//! the vertical centre line. EDAC with the transport velocity by default, WCSPH on request.

use super::cases::{run_scene, RunOptions};
use super::fluid::{add_viscous_fluid, check_viscous_flow, ViscousFluid};
pub use super::fluid::{FlowModel, PhysicalViscosity, Scheme};
use crate::callbacks::{Every, RunState};
use crate::integrators::{RunStats, StepSize};
use crate::methods::boundary::WallBoundary;
use crate::setups::RectangularTank;
use crate::{Kernel, Real, Result, Scene, Vector};

pub const SIDE: f64 = 1.0;
pub const LID_VELOCITY: f64 = 1.0;
pub const RHO0: f64 = 1.0;

/// Ghia, Ghia & Shin (1982), Re = 100: u along the vertical centre line, (y, u).
pub const GHIA_RE100_U: [(f64, f64); 13] = [
    (1.0, 1.0),
    (0.9766, 0.84123),
    (0.9531, 0.68717),
    (0.8516, 0.23151),
    (0.7344, 0.00332),
    (0.6172, -0.13641),
    (0.5, -0.20581),
    (0.4531, -0.21090),
    (0.2813, -0.15662),
    (0.1719, -0.10150),
    (0.1016, -0.06434),
    (0.0547, -0.03717),
    (0.0, 0.0),
];

/// Ghia, Ghia & Shin (1982, Table I), Re = 1000: u along the vertical centre line, (y, u).
pub const GHIA_RE1000_U: [(f64, f64); 17] = [
    (1.0, 1.0),
    (0.9766, 0.65928),
    (0.9688, 0.57492),
    (0.9609, 0.51117),
    (0.9531, 0.46604),
    (0.8516, 0.33304),
    (0.7344, 0.18719),
    (0.6172, 0.05702),
    (0.5, -0.06080),
    (0.4531, -0.10648),
    (0.2813, -0.27805),
    (0.1719, -0.38289),
    (0.1016, -0.29730),
    (0.0703, -0.22220),
    (0.0625, -0.20196),
    (0.0547, -0.18109),
    (0.0, 0.0),
];

/// Ghia et al.'s centre line at this Reynolds number, where stored (100 and 1000).
pub fn ghia_reference(reynolds: f64) -> Option<&'static [(f64, f64)]> {
    if (reynolds - 100.0).abs() < 1e-9 {
        Some(&GHIA_RE100_U)
    } else if (reynolds - 1000.0).abs() < 1e-9 {
        Some(&GHIA_RE1000_U)
    } else {
        None
    }
}

#[derive(Clone, Debug)]
pub struct CavitySetup {
    pub particles_per_side: usize,
    pub reynolds: f64,
    pub smoothing_factor: f64,
    pub model: FlowModel,
}

impl CavitySetup {
    pub fn new(particles_per_side: usize) -> Self {
        CavitySetup {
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
    pub fn sound_speed(&self) -> f64 {
        10.0 * LID_VELOCITY
    }
    pub fn nu(&self) -> f64 {
        LID_VELOCITY * SIDE / self.reynolds
    }

    pub fn build<T: Real, K: Kernel>(&self) -> Result<CavityScene<T, K>> {
        check_viscous_flow(
            self.particles_per_side,
            self.reynolds,
            self.smoothing_factor,
        )?;
        let dp = self.spacing();
        let h = self.smoothing_length();
        let mut scene = Scene::<T, 2, K>::new(h)?;
        // Enough wall layers to fill the kernel's support.
        let layers = (scene.kernel().radius.f64() / dp).ceil() as usize;
        let tank = RectangularTank::<T>::new(dp, [SIDE, SIDE], [SIDE, SIDE], layers)?;
        // The lid: the same lattice continued above the fluid, across the side walls too,
        // as in PySPH's cavity (fixed corner columns under a sliding lid make a singular
        // shear that throws particles out at this resolution).
        let n = self.particles_per_side as i64;
        let mut wall_x = tank.wall;
        let mut wall_v = vec![Vector::<T, 2>::zeros(); wall_x.len()];
        for j in n..n + layers as i64 {
            for i in -(layers as i64)..n + layers as i64 {
                let x =
                    Vector::<T, 2>::new(T::of((i as f64 + 0.5) * dp), T::of((j as f64 + 0.5) * dp));
                wall_x.push(x);
                wall_v.push(Vector::<T, 2>::new(T::of(LID_VELOCITY), T::zero()));
            }
        }
        let c0 = self.sound_speed();
        let mut wall = WallBoundary::<T, 2>::new(wall_x);
        wall.m = vec![T::of(RHO0 * dp * dp); wall.x.len()];
        wall.v_wall = wall_v;
        wall.rho0 = T::of(RHO0);
        wall.c0 = T::of(c0);
        wall.gamma = T::one();
        let terms = self.model.terms(true, false);
        let count = tank.fluid.len();
        let viscous = ViscousFluid {
            spacing: dp,
            rho0: RHO0,
            h,
            c0,
            u_max: LID_VELOCITY,
            nu: self.nu(),
            edac_alpha: self.model.edac_alpha,
            body_force: [0.0; 3],
        };
        let w = scene.add("wall", wall);
        let v0 = vec![Vector::zeros(); count];
        let fluid = add_viscous_fluid(
            &mut scene,
            &viscous,
            tank.fluid,
            v0,
            &vec![0.0; count],
            Some(w),
            &terms,
        );
        scene.prepare()?;
        Ok(CavityScene {
            scene,
            fluid,
            setup: self.clone(),
        })
    }
}

pub struct CavityScene<T: Real, K: Kernel> {
    pub scene: Scene<T, 2, K>,
    pub fluid: usize,
    pub setup: CavitySetup,
}

/// The velocity at `points`, interpolated from the fluid by Shepard's kernel average
/// (sum_b V_b v_b W / sum_b V_b W); points without fluid neighbours get NaN.
pub fn interpolate_velocity<T: Real, K: Kernel>(
    scene: &Scene<T, 2, K>,
    fluid: usize,
    points: &[[f64; 2]],
) -> Vec<[f64; 2]> {
    let x = scene.positions(fluid);
    let v = scene.field(fluid, "v").expect("a fluid has a velocity");
    let m = scene.field(fluid, "m").expect("a fluid has a mass");
    let rho = scene.field(fluid, "rho").expect("a fluid has a density");
    let kernel = scene.kernel_of(fluid);
    let radius = kernel.radius;
    points
        .iter()
        .map(|p| {
            let (mut sum, mut weight) = ([0.0; 2], 0.0);
            for (b, xb) in x.iter().enumerate() {
                let r = ((p[0] - xb[0].f64()).powi(2) + (p[1] - xb[1].f64()).powi(2)).sqrt();
                if r >= radius {
                    continue;
                }
                let w = kernel.w(r) * m.get(b, 0).f64() / rho.get(b, 0).f64();
                sum[0] += w * v.get(b, 0).f64();
                sum[1] += w * v.get(b, 1).f64();
                weight += w;
            }
            if weight > 0.0 {
                [sum[0] / weight, sum[1] / weight]
            } else {
                [f64::NAN; 2]
            }
        })
        .collect()
}

impl<T: Real, K: Kernel> CavityScene<T, K> {
    /// u along the vertical centre line at heights `ys` (the lid's velocity at y = 1 and
    /// no slip at y = 0 are the walls', the interior interpolated).
    pub fn centerline_u(&self, ys: &[f64]) -> Vec<f64> {
        let pts: Vec<[f64; 2]> = ys.iter().map(|y| [0.5 * SIDE, *y]).collect();
        let v = interpolate_velocity(&self.scene, self.fluid, &pts);
        ys.iter()
            .zip(v)
            .map(|(y, v)| {
                if *y >= SIDE {
                    LID_VELOCITY
                } else if *y <= 0.0 {
                    0.0
                } else {
                    v[0]
                }
            })
            .collect()
    }

    /// v along the horizontal centre line at `xs`.
    pub fn centerline_v(&self, xs: &[f64]) -> Vec<f64> {
        let pts: Vec<[f64; 2]> = xs.iter().map(|x| [*x, 0.5 * SIDE]).collect();
        interpolate_velocity(&self.scene, self.fluid, &pts)
            .into_iter()
            .zip(xs)
            .map(|(v, x)| if *x <= 0.0 || *x >= SIDE { 0.0 } else { v[1] })
            .collect()
    }

    /// The largest and the mean absolute difference from Ghia et al. (Re = 100 or 1000),
    /// over the lid velocity (None for other Reynolds numbers: no reference is stored).
    pub fn ghia_errors(&self) -> Option<(f64, f64)> {
        let reference = ghia_reference(self.setup.reynolds)?;
        let ys: Vec<f64> = reference.iter().map(|g| g.0).collect();
        let u = self.centerline_u(&ys);
        let d: Vec<f64> = u
            .iter()
            .zip(reference.iter())
            .map(|(u, g)| (u - g.1).abs() / LID_VELOCITY)
            .collect();
        let max = d.iter().copied().fold(0.0, f64::max);
        Some((max, d.iter().sum::<f64>() / d.len() as f64))
    }

    pub fn kinetic_energy(&self) -> f64 {
        kinetic_energy(&self.scene, self.fluid)
    }
}

/// sum m |v|^2 / 2 of a system.
pub fn kinetic_energy<T: Real, const D: usize, K: Kernel>(scene: &Scene<T, D, K>, s: usize) -> f64 {
    let v = scene.field(s, "v").expect("a fluid has a velocity");
    let m = scene.field(s, "m").expect("a fluid has a mass");
    (0..v.len())
        .map(|i| {
            let v2: f64 = (0..D).map(|k| v.get(i, k).f64().powi(2)).sum();
            0.5 * m.get(i, 0).f64() * v2
        })
        .sum()
}

pub struct CavityResult<T: Real, K: Kernel> {
    pub cavity: CavityScene<T, K>,
    pub stats: RunStats,
    /// (t, kinetic energy) at 100 times.
    pub energy: Vec<(f64, f64)>,
}

impl<T: Real, K: Kernel> CavityResult<T, K> {
    /// How far from steady: the relative change of the kinetic energy over the last tenth
    /// of the run.
    pub fn unsteadiness(&self) -> f64 {
        let Some(&(t_end, e_end)) = self.energy.last() else {
            return f64::NAN;
        };
        let before = self
            .energy
            .iter()
            .rev()
            .find(|(t, _)| *t <= 0.9 * t_end)
            .map(|e| e.1)
            .unwrap_or(0.0);
        (e_end - before).abs() / e_end.max(1e-300)
    }
}

pub fn run_cavity<T: Real, K: Kernel>(
    setup: &CavitySetup,
    opts: &RunOptions,
) -> Result<CavityResult<T, K>> {
    let mut cavity = setup.build::<T, K>()?;
    let fluid = cavity.fluid;
    let mut energy = Vec::new();
    let mut probe = Every::new(
        opts.t_end / 100.0,
        |scene: &Scene<T, 2, K>, s: &RunState| {
            energy.push((s.t, kinetic_energy(scene, fluid)));
            Ok(())
        },
    );
    let stats = run_scene(&mut cavity.scene, opts, StepSize::cfl(opts.cfl), &mut probe)?;
    Ok(CavityResult {
        cavity,
        stats,
        energy,
    })
}
