//! Time integrators and the step-size control. The position's derivative is the velocity;
//! every other integrated field's derivative is what the terms accumulated.

use crate::callbacks::{Callback, RunState};
use crate::error::{input, Result};
use crate::scene::Scene;
use crate::{Kernel, Real};
use std::time::Instant;

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Integrator {
    /// Kick all integrated fields with the derivatives at t_n, then drift with the new velocity.
    SymplecticEuler,
    /// Kick-drift-kick leapfrog; the derivatives at the end of a step serve the next one.
    VerletKdk,
    /// Carpenter & Kennedy (1994), five-stage fourth-order low-storage Runge-Kutta.
    CarpenterKennedy2N54,
}

/// Carpenter & Kennedy (1994) 2N storage coefficients.
const CK_A: [f64; 5] = [
    0.0,
    -567301805773.0 / 1357537059087.0,
    -2404267990393.0 / 2016746695238.0,
    -3550918686646.0 / 2091501179385.0,
    -1275806237668.0 / 842570457699.0,
];
const CK_B: [f64; 5] = [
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
            _ => input(format!(
                "unknown integrator `{s}`: use symplectic-euler, verlet or ck2n54"
            )),
        }
    }
    pub fn name(&self) -> &'static str {
        match self {
            Integrator::SymplecticEuler => "symplectic-euler",
            Integrator::VerletKdk => "verlet",
            Integrator::CarpenterKennedy2N54 => "ck2n54",
        }
    }
    /// Right-hand-side evaluations per step (after the first).
    pub fn stages(&self) -> u64 {
        match self {
            Integrator::CarpenterKennedy2N54 => 5,
            _ => 1,
        }
    }
    /// A CFL number that is stable for the scheme with WCSPH.
    pub fn default_cfl(&self) -> f64 {
        match self {
            Integrator::CarpenterKennedy2N54 => 0.9,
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
        match self {
            Integrator::SymplecticEuler => {
                scene.rhs()?;
                for s in &mut scene.slots {
                    s.system.kick(dt_t);
                    s.system.drift(dt_t);
                }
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
                }
                *fresh = false;
            }
        }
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
        let mut dt = self.cfl * h / (self.sound_speed + v);
        if self.gravity > 0.0 {
            dt = dt.min(0.25 * (h / self.gravity).sqrt());
        }
        if self.viscosity > 0.0 {
            dt = dt.min(0.125 * h * h / self.viscosity);
        }
        dt.min(self.max)
    }
}

/// What a run did.
#[derive(Clone, Copy, Debug, Default)]
pub struct RunStats {
    pub time_steps: u64,
    pub rhs_evaluations: u64,
    pub wall_seconds: f64,
    pub min_dt: f64,
    pub max_dt: f64,
    pub t: f64,
}

/// Runs the scene from t = 0 to `t_end`. The watchdog checks every field after every step
/// and stops with the first non-finite value; callbacks see the state after each step.
pub fn run<T: Real, const D: usize, K: Kernel>(
    scene: &mut Scene<T, D, K>,
    integrator: Integrator,
    step: StepSize,
    t_end: f64,
    callbacks: &mut [&mut dyn Callback<T, D, K>],
) -> Result<RunStats> {
    if !(t_end >= 0.0 && t_end.is_finite()) {
        return input(format!(
            "the end time must be a non-negative number of seconds, got {t_end}"
        ));
    }
    scene.prepare()?;
    let start = Instant::now();
    let rhs0 = scene.rhs_evaluations;
    let mut state = RunState {
        t: 0.0,
        step: 0,
        dt: 0.0,
        t_end,
        rhs_evaluations: 0,
        wall_seconds: 0.0,
        particles: scene.particles(),
    };
    let mut stats = RunStats {
        min_dt: f64::INFINITY,
        ..Default::default()
    };
    for c in callbacks.iter_mut() {
        c.start(scene, &state)?;
    }
    let mut fresh = false;
    while state.t < t_end * (1.0 - 1e-12) {
        let mut dt = step.dt(scene);
        // Land on t_end rather than stepping past it.
        if state.t + dt > t_end {
            dt = t_end - state.t;
        } else if state.t + 1.5 * dt > t_end {
            dt = 0.5 * (t_end - state.t);
        }
        if dt.is_nan() || dt <= 0.0 {
            return input(format!("the step size became {dt} at t = {}", state.t));
        }
        integrator.step(scene, dt, &mut fresh)?;
        state.t += dt;
        state.step += 1;
        state.dt = dt;
        state.rhs_evaluations = scene.rhs_evaluations - rhs0;
        state.wall_seconds = start.elapsed().as_secs_f64();
        stats.min_dt = stats.min_dt.min(dt);
        stats.max_dt = stats.max_dt.max(dt);
        scene.check_finite(state.t, state.step)?;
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
