//! The oscillating plate of Gray, Monaghan & Swift (2001): a cantilever plate, clamped at
//! one end, started with the shape of its first bending mode as a transverse velocity and
//! left to oscillate (TLSPH). Thin-plate theory gives its period; at large amplitudes the
//! case tests that nothing grows: energy or hourglass modes.

use super::beam::Oscillation;
use super::cases::{run_scene, RunOptions};
use super::structure::{add_solid, non_affine_residual, ElasticMaterial, SolidSpec};
use crate::callbacks::{Every, RunState};
use crate::integrators::{RunStats, StepSize};
use crate::methods::tlsph::TlsphSolid;
use crate::setups::lattice;
use crate::{input, Kernel, Real, Result, Scene, Vector};

/// kL of the first bending mode of a cantilever: cos kL cosh kL = -1.
pub const FIRST_MODE_KL: f64 = 1.875;

#[derive(Clone, Debug)]
pub struct PlateSetup {
    /// Particles across the thickness, surface to surface (the resolution).
    pub particles_across: usize,
    /// The free length L.
    pub length: f64,
    pub thickness: f64,
    /// How far the plate runs on into the clamp, whose particles are held fixed.
    pub clamp_length: f64,
    pub material: ElasticMaterial,
    /// V_f: the tip's initial speed over the solid's bulk sound speed.
    pub velocity_factor: f64,
    pub smoothing_factor: f64,
    /// Hourglass penalty coefficient (0: no term).
    pub hourglass: f64,
    /// Particles at cell centres (spacing H / n, the body exactly H thick) instead of on
    /// the surfaces (spacing H / (n - 1), as Gray et al.'s and the beam's).
    pub cell_centred: bool,
}

impl PlateSetup {
    /// Gray, Monaghan & Swift (2001): L = 0.2 m, H = 0.02 m, E = 2e6 Pa, rho = 1000 kg/m^3,
    /// nu = 0.3975, clamped over 0.06 m.
    pub fn new(particles_across: usize, velocity_factor: f64) -> Self {
        PlateSetup {
            particles_across,
            length: 0.2,
            thickness: 0.02,
            clamp_length: 0.06,
            material: ElasticMaterial {
                density: 1000.0,
                young: 2e6,
                poisson: 0.3975,
            },
            velocity_factor,
            smoothing_factor: std::f64::consts::SQRT_2,
            hourglass: 0.0,
            cell_centred: false,
        }
    }

    pub fn spacing(&self) -> f64 {
        if self.cell_centred {
            self.thickness / self.particles_across.max(2) as f64
        } else {
            self.thickness / (self.particles_across.max(2) - 1) as f64
        }
    }

    /// The bulk sound speed sqrt(K / rho), K = E / (3 (1 - 2 nu)): Gray et al.'s c, which
    /// scales the initial velocity.
    pub fn bulk_sound_speed(&self) -> f64 {
        let m = &self.material;
        (m.young / (3.0 * (1.0 - 2.0 * m.poisson) * m.density)).sqrt()
    }

    /// Thin-plate (plane-strain Euler-Bernoulli) theory: omega^2 = E H^2 k^4 /
    /// (12 rho (1 - nu^2)), k = 1.875 / L. Returns (period, amplitude V_f c / omega).
    pub fn theory(&self) -> (f64, f64) {
        let m = &self.material;
        let k = FIRST_MODE_KL / self.length;
        let omega = (m.young * self.thickness.powi(2) * k.powi(4)
            / (12.0 * m.density * (1.0 - m.poisson.powi(2))))
        .sqrt();
        (
            2.0 * std::f64::consts::PI / omega,
            self.velocity_factor * self.bulk_sound_speed() / omega,
        )
    }

    /// The first mode's shape f(x) / f(L), x from the clamp:
    /// f(x) = (sin kL + sinh kL)(cos kx - cosh kx) - (cos kL + cosh kL)(sin kx - sinh kx).
    pub fn mode_shape(&self, x: f64) -> f64 {
        let kl = FIRST_MODE_KL;
        let k = kl / self.length;
        let f = |x: f64| {
            let kx = k * x;
            (kl.sin() + kl.sinh()) * (kx.cos() - kx.cosh())
                - (kl.cos() + kl.cosh()) * (kx.sin() - kx.sinh())
        };
        f(x) / f(self.length)
    }

    /// The plate's particles on a lattice from the clamp's end (x = -clamp length) to the
    /// tip (x = L), y from 0 to H; those at x <= 0 are clamped, the free ones start with
    /// v_y = V_f c f(x) / f(L). The tip particle is the middle one of the free end.
    pub fn build<T: Real, K: Kernel>(&self) -> Result<PlateScene<T, K>> {
        if self.particles_across < 2 {
            return input(format!(
                "a plate needs at least 2 particles across, got {}",
                self.particles_across
            ));
        }
        for (name, v) in [
            ("length", self.length),
            ("thickness", self.thickness),
            ("clamp length", self.clamp_length),
            ("smoothing length factor", self.smoothing_factor),
        ] {
            if !(v > 0.0 && v.is_finite()) {
                return input(format!("the plate's {name} must be positive, got {v}"));
            }
        }
        if !(self.velocity_factor >= 0.0 && self.velocity_factor.is_finite()) {
            return input(format!(
                "the velocity factor V_f must be zero or positive, got {}",
                self.velocity_factor
            ));
        }
        let dp = self.spacing();
        let clamp_cells = (self.clamp_length / dp).round() as usize;
        let across = self.particles_across;
        let (along, start, clamped_below) = if self.cell_centred {
            // Cells from the clamp's end to the tip, centred; those left of x = 0 clamped.
            let along = (self.length / dp).round() as usize + clamp_cells;
            (along, [(0.5 - clamp_cells as f64) * dp, 0.5 * dp], 0.0)
        } else {
            let along = (self.length / dp).round() as usize + clamp_cells + 1;
            (along, [-(clamp_cells as f64) * dp, 0.0], 1e-9 * dp)
        };
        let positions = lattice::<T, 2>(dp, start, [along, across])?;
        let clamped: Vec<bool> = positions
            .iter()
            .map(|p| p[0].f64() <= clamped_below)
            .collect();
        let tip_speed = self.velocity_factor * self.bulk_sound_speed();
        let velocities: Vec<Vector<T, 2>> = positions
            .iter()
            .zip(&clamped)
            .map(|(p, &c)| {
                let vy = if c {
                    0.0
                } else {
                    tip_speed * self.mode_shape(p[0].f64())
                };
                Vector::<T, 2>::new(T::zero(), T::of(vy))
            })
            .collect();
        let tip = (across / 2 + 1) * along - 1;
        let mut scene = Scene::new(self.smoothing_factor * dp)?;
        let solid = add_solid(
            &mut scene,
            "plate",
            SolidSpec {
                positions,
                clamped,
                spacing: dp,
                material: self.material,
                gravity: [0.0, 0.0],
                hourglass: self.hourglass,
            },
        )?;
        scene.get_mut(solid).v = velocities;
        Ok(PlateScene {
            scene,
            solid: solid.index,
            tip,
            setup: self.clone(),
        })
    }
}

pub struct PlateScene<T: Real, K: Kernel> {
    pub scene: Scene<T, 2, K>,
    pub solid: usize,
    /// The particle at the middle of the free end.
    pub tip: usize,
    pub setup: PlateSetup,
}

impl<T: Real, K: Kernel> PlateScene<T, K> {
    pub fn solid(&self) -> &TlsphSolid<T, 2> {
        let h = self
            .scene
            .handle(self.solid)
            .expect("the plate is a TLSPH solid");
        self.scene.get(h)
    }
}

pub struct PlateResult<T: Real, K: Kernel> {
    pub plate: PlateScene<T, K>,
    pub stats: RunStats,
    /// (t, tip uy, largest non-affine residual of the free particles).
    pub samples: Vec<(f64, f64, f64)>,
}

impl<T: Real, K: Kernel> PlateResult<T, K> {
    pub fn oscillation(&self) -> Option<Oscillation> {
        let uy: Vec<(f64, f64)> = self.samples.iter().map(|s| (s.0, s.1)).collect();
        Oscillation::of(&uy)
    }

    /// The largest non-affine residual over the first and over the last period of the run
    /// (by thin-plate theory's period): hourglass modes grow from one to the other.
    pub fn residual_first_and_last(&self) -> (f64, f64) {
        let period = self.plate.setup.theory().0;
        let t_end = self.samples.last().map(|s| s.0).unwrap_or(0.0);
        let max_over = |keep: &dyn Fn(f64) -> bool| {
            self.samples
                .iter()
                .filter(|s| keep(s.0))
                .map(|s| s.2)
                .fold(0.0, f64::max)
        };
        (
            max_over(&|t| t <= period),
            max_over(&|t| t >= t_end - period),
        )
    }
}

/// Builds and runs the plate to `opts.t_end`, sampling the tip and the non-affine residual
/// `samples_per_period` times per theoretical period.
pub fn run_plate<T: Real, K: Kernel>(
    setup: &PlateSetup,
    opts: &RunOptions,
    samples_per_period: usize,
) -> Result<PlateResult<T, K>> {
    let mut plate = setup.build::<T, K>()?;
    let step = StepSize::cfl(opts.cfl);
    let (solid, tip) = (plate.solid, plate.tip);
    let support = plate.scene.kernel_of(solid).radius;
    let mut samples = Vec::new();
    let interval = setup.theory().0 / samples_per_period.max(1) as f64;
    let mut probe = Every::new(interval, |scene: &Scene<T, 2, K>, state: &RunState| {
        let h = scene.handle(solid).expect("the plate is a TLSPH solid");
        let s: &TlsphSolid<T, 2> = scene.get(h);
        let uy = (s.x[tip][1] - s.x0[tip][1]).f64();
        samples.push((state.t, uy, non_affine_residual(s, support)));
        Ok(())
    });
    let stats = run_scene(&mut plate.scene, opts, step, &mut probe)?;
    Ok(PlateResult {
        plate,
        stats,
        samples,
    })
}
