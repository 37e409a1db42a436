//! Time integrators and the step-size control. The position's derivative is the velocity;
//! every other integrated field's derivative is what the terms accumulated.

use crate::adaptive::{Adaptive, Tolerances};
use crate::callbacks::{Callback, RunState};
use crate::error::{input, Result};
use crate::scene::Scene;
use crate::{Kernel, Real};
use std::time::Instant;

#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Integrator {
    /// Kick all integrated fields with the derivatives at t_n, then drift with the new velocity.
    SymplecticEuler,
    /// Kick-drift-kick leapfrog; the derivatives at the end of a step serve the next one.
    VerletKdk,
    /// Carpenter & Kennedy (1994), five-stage fourth-order low-storage Runge-Kutta.
    CarpenterKennedy2N54,
    /// Dormand-Prince 5(4) with error control (`adaptive`): the step size follows the
    /// tolerances, within the CFL-free bounds of `StepSize::limit`. CPU only.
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
    pub fn parse(s: &str) -> Result<Self> {
        match s {
            "symplectic-euler" => Ok(Integrator::SymplecticEuler),
            "verlet" | "kdk" => Ok(Integrator::VerletKdk),
            "ck2n54" | "carpenter-kennedy" => Ok(Integrator::CarpenterKennedy2N54),
            "dp54" | "adaptive" => Ok(Integrator::DormandPrince54(Tolerances::default())),
            _ => input(format!(
                "unknown integrator `{s}`: use symplectic-euler, verlet, ck2n54 or dp54 (adaptive)"
            )),
        }
    }
    pub fn name(&self) -> &'static str {
        match self {
            Integrator::SymplecticEuler => "symplectic-euler",
            Integrator::VerletKdk => "verlet",
            Integrator::CarpenterKennedy2N54 => "ck2n54",
            Integrator::DormandPrince54(_) => "dp54",
        }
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

    /// Advances the scene by `dt`. `fresh` says whether the derivatives in storage belong to
    /// the current state (Verlet reuses them); it is updated.
    pub fn step<T: Real, const D: usize, K: Kernel>(
        &self,
        scene: &mut Scene<T, D, K>,
        dt: f64,
        fresh: &mut bool,
    ) -> Result<()> {
        let dt_t = T::of(dt);
        let before = scene.times.neighbor_search + scene.times.interactions;
        let start = Instant::now();
        match self {
            Integrator::SymplecticEuler => {
                scene.rhs()?;
                for s in &mut scene.slots {
                    s.system.kick(dt_t);
                    s.system.drift(dt_t);
                }
                scene.wrap_positions();
                *fresh = false;
            }
            Integrator::VerletKdk => {
                if !*fresh {
                    scene.rhs()?;
                }
                let half = T::of(0.5 * dt);
                for s in &mut scene.slots {
                    s.system.kick(half);
                    s.system.drift(dt_t);
                }
                scene.wrap_positions();
                scene.rhs()?;
                for s in &mut scene.slots {
                    s.system.kick(half);
                }
                *fresh = true;
            }
            Integrator::CarpenterKennedy2N54 => {
                for stage in 0..5 {
                    scene.rhs()?;
                    let (a, b) = (T::of(CK_A[stage]), T::of(CK_B[stage]));
                    for s in &mut scene.slots {
                        s.system.lsrk_stage(a, b, dt_t);
                    }
                    scene.wrap_positions();
                }
                *fresh = false;
            }
            Integrator::DormandPrince54(_) => {
                unreachable!("the adaptive integrator chooses its own steps (`run`)")
            }
        }
        let rhs = scene.times.neighbor_search + scene.times.interactions - before;
        scene.times.integration += start.elapsed().as_secs_f64() - rhs;
        Ok(())
    }
}

/// The step size: dt = min(cfl h / (c0 + |v|max), 0.25 sqrt(h / |g|), 0.125 h^2 / nu).
#[derive(Clone, Copy, Debug)]
pub struct StepSize {
    pub cfl: f64,
    pub sound_speed: f64,
    pub gravity: f64,
    pub viscosity: f64,
    /// An upper bound, e.g. the output interval.
    pub max: f64,
}

impl StepSize {
    pub fn dt<T: Real, const D: usize, K: Kernel>(&self, scene: &Scene<T, D, K>) -> f64 {
        let h = scene.kernel.h.f64();
        let v = scene.max_speed().f64();
        (self.cfl * h / (self.sound_speed + v)).min(self.limit(h))
    }

    /// The bounds that do not depend on the velocities: gravity, viscosity, `max`.
    pub fn limit(&self, h: f64) -> f64 {
        let mut dt = self.max;
        if self.gravity > 0.0 {
            dt = dt.min(0.25 * (h / self.gravity).sqrt());
        }
        if self.viscosity > 0.0 {
            dt = dt.min(0.125 * h * h / self.viscosity);
        }
        dt
    }
}

/// What a run did.
#[derive(Clone, Debug, Default)]
pub struct RunStats {
    /// The energy budget, where the run recorded one (`energy::EnergyBudget`).
    pub energy: Option<crate::energy::EnergyLog>,
    pub time_steps: u64,
    pub rhs_evaluations: u64,
    pub wall_seconds: f64,
    pub min_dt: f64,
    pub max_dt: f64,
    pub t: f64,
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
    pub fn name(&self) -> &'static str {
        match self {
            Backend::Cpu => "cpu",
            Backend::Gpu => "gpu",
        }
    }
}

/// Runs the scene on the chosen backend; the GPU computes in f32 and refuses an f64
/// scene rather than silently rounding it.
pub fn run_on<T: Real, const D: usize, K: Kernel>(
    backend: Backend,
    scene: &mut Scene<T, D, K>,
    integrator: Integrator,
    step: StepSize,
    t_end: f64,
    callbacks: &mut [&mut dyn Callback<T, D, K>],
) -> Result<RunStats> {
    match backend {
        Backend::Cpu => run(scene, integrator, step, t_end, callbacks),
        Backend::Gpu if T::NAME != "f32" => input(format!(
            "the GPU computes in f32, but the scene is {}: use --precision f32 (the default on the GPU) or --backend cpu",
            T::NAME
        )),
        #[cfg(feature = "gpu")]
        Backend::Gpu => crate::gpu::run(scene, integrator, step, t_end, callbacks),
        #[cfg(not(feature = "gpu"))]
        Backend::Gpu => {
            let _ = (integrator, step, t_end, callbacks);
            input("this build of sph-runtime has no GPU backend: enable its `gpu` feature")
        }
    }
}

/// The next time a run stops at: the end, or the earliest time a callback asks to see.
pub fn next_stop<T: Real, const D: usize, K: Kernel>(
    callbacks: &[&mut dyn Callback<T, D, K>],
    t: f64,
    t_end: f64,
) -> f64 {
    let tiny = 1e-12 * t_end.max(1e-300);
    callbacks
        .iter()
        .filter_map(|c| c.next_time())
        .filter(|&s| s > t + tiny)
        .fold(t_end, f64::min)
}

/// Lands on a stop `remaining` seconds away rather than stepping past it: the rest is
/// taken whole within one step, and halved within 1.5 steps (no sliver of a last step).
/// The device does the same in f32 (`gpu` step size).
pub fn land(dt: f64, remaining: f64) -> (f64, bool) {
    if dt >= remaining {
        (remaining, true)
    } else if 1.5 * dt > remaining {
        (0.5 * remaining, false)
    } else {
        (dt, false)
    }
}

pub(crate) fn check_end_time(t_end: f64) -> Result<()> {
    if !(t_end >= 0.0 && t_end.is_finite()) {
        return input(format!(
            "the end time must be a non-negative number of seconds, got {t_end}"
        ));
    }
    Ok(())
}

/// One evaluation before the first step, outside the run's count, so that what callbacks
/// see at t = 0 has its auxiliary fields (pressure, deformation gradient, stress) from the
/// initial state, as every later output has. The stepping does not use it.
pub fn initial_evaluation<T: Real, const D: usize, K: Kernel>(
    scene: &mut Scene<T, D, K>,
) -> Result<()> {
    let rhs0 = scene.rhs_evaluations;
    scene.rhs()?;
    scene.rhs_evaluations = rhs0;
    Ok(())
}

/// Whether a step of `dt` is below the crawl guard's floor (`Scene::step_floor` times the
/// first step).
pub fn crawling<T: Real, const D: usize, K: Kernel>(
    scene: &Scene<T, D, K>,
    first_dt: f64,
    dt: f64,
) -> bool {
    scene.step_floor > 0.0 && dt < scene.step_floor * first_dt
}

/// The crawl guard: an error naming the fastest and the most accelerated particle when the
/// step `dt` (as the step-size rule chose it, before landing) is below the floor.
pub fn check_crawl<T: Real, const D: usize, K: Kernel>(
    scene: &Scene<T, D, K>,
    first_dt: f64,
    dt: f64,
    time: f64,
    step: u64,
) -> Result<()> {
    if !crawling(scene, first_dt, dt) {
        return Ok(());
    }
    let (fastest, accelerated) = scene.extremes();
    Err(crate::Error::Crawl(Box::new(crate::error::Crawl {
        dt,
        floor: scene.step_floor * first_dt,
        fraction: scene.step_floor,
        first_dt,
        time,
        step,
        fastest,
        accelerated,
    })))
}

/// Runs the scene from t = 0 to `t_end` on the CPU. The watchdog checks every field after
/// every step and stops with the first non-finite value; callbacks see the state after
/// each step, and steps land on the times callbacks ask for (`Callback::next_time`).
pub fn run<T: Real, const D: usize, K: Kernel>(
    scene: &mut Scene<T, D, K>,
    integrator: Integrator,
    step: StepSize,
    t_end: f64,
    callbacks: &mut [&mut dyn Callback<T, D, K>],
) -> Result<RunStats> {
    check_end_time(t_end)?;
    scene.prepare()?;
    let start = Instant::now();
    initial_evaluation(scene)?;
    let rhs0 = scene.rhs_evaluations;
    let mut state = RunState::new(t_end, scene.particles());
    let mut stats = RunStats {
        min_dt: f64::INFINITY,
        ..Default::default()
    };
    for c in callbacks.iter_mut() {
        c.start(scene, &state)?;
    }
    let mut fresh = false;
    let first_dt = step.dt(scene);
    let mut adaptive = match integrator {
        Integrator::DormandPrince54(tol) => Some(Adaptive::<T>::new(tol, step.dt(scene))),
        _ => None,
    };
    while state.t < t_end * (1.0 - 1e-12) {
        let t_stop = next_stop(callbacks, state.t, t_end);
        let remaining = t_stop - state.t;
        let (dt, landed) = if let Some(a) = adaptive.as_mut() {
            let start = Instant::now();
            let before = scene.times.neighbor_search + scene.times.interactions;
            let max = remaining.min(step.limit(scene.kernel.h.f64()));
            let dt = a.step(scene, max, state.t)?;
            let rhs = scene.times.neighbor_search + scene.times.interactions - before;
            scene.times.integration += start.elapsed().as_secs_f64() - rhs;
            if dt < remaining {
                check_crawl(scene, first_dt, dt, state.t, state.step)?;
            }
            (dt, dt >= remaining)
        } else {
            let dt_start = Instant::now();
            let ruled = step.dt(scene);
            check_crawl(scene, first_dt, ruled, state.t, state.step)?;
            let (dt, landed) = land(ruled, remaining);
            scene.times.integration += dt_start.elapsed().as_secs_f64();
            if dt.is_nan() || dt <= 0.0 {
                return input(format!("the step size became {dt} at t = {}", state.t));
            }
            integrator.step(scene, dt, &mut fresh)?;
            (dt, landed)
        };
        state.t = if landed { t_stop } else { state.t + dt };
        state.step += 1;
        state.dt = dt;
        state.rhs_evaluations = scene.rhs_evaluations - rhs0;
        state.wall_seconds = start.elapsed().as_secs_f64();
        stats.min_dt = stats.min_dt.min(dt);
        stats.max_dt = stats.max_dt.max(dt);
        let check = Instant::now();
        scene.check_finite(state.t, state.step)?;
        scene.times.integration += check.elapsed().as_secs_f64();
        for c in callbacks.iter_mut() {
            c.step(scene, &state)?;
        }
    }
    for c in callbacks.iter_mut() {
        c.finish(scene, &state)?;
    }
    stats.time_steps = state.step;
    stats.rhs_evaluations = scene.rhs_evaluations - rhs0;
    stats.wall_seconds = start.elapsed().as_secs_f64();
    stats.t = state.t;
    if stats.time_steps == 0 {
        stats.min_dt = 0.0;
    }
    Ok(stats)
}
