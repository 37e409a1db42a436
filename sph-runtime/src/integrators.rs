//! The time integrators and the step-size rule, as both backends know them. How the CPU
//! takes a step is in `cpu::integrators`, how the GPU does in `gpu`; the time loop both
//! share is `driver`, re-exported here.

use crate::adaptive::Tolerances;

use crate::scene::Scene;
use crate::{Kernel, Named, Real};

pub use crate::driver::{
    check_crawl, crawl_floor, crawling, initial_evaluation, land, next_stop, run, run_on, RunStats,
};

#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Integrator {
    /// Kick all integrated fields with the derivatives at t_n, then drift with the new velocity.
    SymplecticEuler,
    /// Kick-drift-kick leapfrog; the derivatives at the end of a step serve the next one.
    VerletKdk,
    /// Carpenter & Kennedy (1994), five-stage fourth-order low-storage Runge-Kutta.
    CarpenterKennedy2N54,
    /// Dormand-Prince 5(4) with error control (`adaptive`): the step size follows the
    /// tolerances, within the CFL-free bounds of `StepSize::ceiling`. CPU only.
    DormandPrince54(Tolerances),
}

/// Carpenter & Kennedy (1994) 2N storage coefficients.
pub(crate) const CK_A: [f64; 5] = [
    0.0,
    -567301805773.0 / 1357537059087.0,
    -2404267990393.0 / 2016746695238.0,
    -3550918686646.0 / 2091501179385.0,
    -1275806237668.0 / 842570457699.0,
];
pub(crate) const CK_B: [f64; 5] = [
    1432997174477.0 / 9575080441755.0,
    5161836677717.0 / 13612068292357.0,
    1720146321549.0 / 2090206949498.0,
    3134564353537.0 / 4481467310338.0,
    2277821191437.0 / 14882151754819.0,
];

impl Integrator {
    /// Its own name (as `Named::name`, without the trait in scope).
    pub fn name(&self) -> &'static str {
        Named::name(self)
    }
    /// Right-hand-side evaluations per step (after the first).
    pub fn stages(&self) -> u64 {
        match self {
            Integrator::CarpenterKennedy2N54 => 5,
            Integrator::DormandPrince54(_) => 6,
            _ => 1,
        }
    }
    /// A CFL number that is stable for the scheme with WCSPH.
    pub fn default_cfl(&self) -> f64 {
        match self {
            Integrator::CarpenterKennedy2N54 => 0.9,
            // only the first step's guess: the controller takes over
            Integrator::DormandPrince54(_) => 0.5,
            _ => 0.25,
        }
    }
}

impl Named for Integrator {
    /// The names a flag or a file gives an integrator (the first of each is its own).
    const NAMES: &'static [(&'static str, Self)] = &[
        ("ck2n54", Integrator::CarpenterKennedy2N54),
        ("carpenter-kennedy", Integrator::CarpenterKennedy2N54),
        ("verlet", Integrator::VerletKdk),
        ("kdk", Integrator::VerletKdk),
        ("symplectic-euler", Integrator::SymplecticEuler),
        ("dp54", Integrator::DormandPrince54(Tolerances::DEFAULT)),
        ("adaptive", Integrator::DormandPrince54(Tolerances::DEFAULT)),
    ];
    /// Its own name, whatever the adaptive tolerances.
    fn name(&self) -> &'static str {
        match self {
            Integrator::SymplecticEuler => "symplectic-euler",
            Integrator::VerletKdk => "verlet",
            Integrator::CarpenterKennedy2N54 => "ck2n54",
            Integrator::DormandPrince54(_) => "dp54",
        }
    }
}

/// The step-size rule of a run: each step is the least of the scene's step limits (which
/// the methods name: `Scene::step_limit`, evaluated at the run's CFL number) and `max`, as
/// TrixiParticles' `calculate_dt` takes the least over its systems. A scene that names no
/// limit steps at `max`: `StepSize::fixed`.
#[derive(Clone, Copy, Debug)]
pub struct StepSize {
    /// The CFL number the limits scale with (`k.cfl` in a `#[sph::step_limit]`).
    pub cfl: f64,
    /// An upper bound on every step, e.g. the output interval (infinite: none).
    pub max: f64,
    /// Whether the scene's step limits apply (`fixed` turns them off).
    pub limits: bool,
}

impl StepSize {
    /// The scene's step limits at CFL number `cfl`, with no upper bound.
    pub fn cfl(cfl: f64) -> Self {
        StepSize {
            cfl,
            max: f64::INFINITY,
            limits: true,
        }
    }

    /// A fixed step of `dt` seconds, whatever the scene's limits (the landing on output
    /// times may still shorten one).
    pub fn fixed(dt: f64) -> Self {
        StepSize {
            cfl: f64::INFINITY,
            max: dt,
            limits: false,
        }
    }

    /// The same rule with no step longer than `max`.
    pub fn at_most(self, max: f64) -> Self {
        StepSize {
            max: self.max.min(max),
            ..self
        }
    }

    /// The next step's size, from the scene's current state.
    pub fn dt<T: Real, const D: usize, K: Kernel>(&self, scene: &mut Scene<T, D, K>) -> f64 {
        self.with_cfl(scene, self.cfl)
    }

    /// The bound that does not scale with the CFL number (the limits at an infinite one,
    /// and `max`): the adaptive integrator's ceiling.
    pub fn ceiling<T: Real, const D: usize, K: Kernel>(&self, scene: &mut Scene<T, D, K>) -> f64 {
        self.with_cfl(scene, f64::INFINITY)
    }

    fn with_cfl<T: Real, const D: usize, K: Kernel>(
        &self,
        scene: &mut Scene<T, D, K>,
        cfl: f64,
    ) -> f64 {
        if !self.limits {
            return self.max;
        }
        scene.step_limit_at(T::of(cfl)).min(self.max)
    }
}

/// Where a run computes.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Backend {
    /// rayon over the machine's cores, in the scene's precision.
    #[default]
    Cpu,
    /// wgpu compute kernels, in f32 (see `gpu`).
    Gpu,
}

impl Backend {
    /// `cpu` or `gpu` (as `Named::name`, without the trait in scope).
    pub fn name(&self) -> &'static str {
        Named::name(self)
    }
}

impl Named for Backend {
    /// The names a flag gives a backend.
    const NAMES: &'static [(&'static str, Self)] = &[("cpu", Backend::Cpu), ("gpu", Backend::Gpu)];
}
