//! The one time loop both backends run: the callbacks, the landing on the times they ask
//! for, the watchdog, the crawl guard and the run's statistics. How a backend advances
//! the state is its `Executor` (`cpu::CpuExecutor`, `gpu::GpuExecutor`).

use crate::callbacks::{Callback, RunState};
use crate::checkpoint::{CheckpointWriter, LoopState, Registers};
use crate::error::{input, Result};
use crate::integrators::{Backend, Integrator, StepSize};
use crate::scene::Scene;
use crate::{Kernel, Real};
use std::time::Instant;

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

/// What the driver asks of one advance.
#[derive(Clone, Copy, Debug)]
pub struct Leg {
    /// Seconds to the next stop (an output, the end): the steps land on it.
    pub remaining: f64,
    /// The crawl guard's floor in seconds (0: off). A step the rule makes shorter is
    /// reported, not taken where the executor can tell before taking it.
    pub floor: f64,
}

/// What one advance did.
#[derive(Clone, Debug, Default)]
pub struct Advance {
    /// The sizes of the steps taken, in order.
    pub dts: Vec<f64>,
    /// The last step landed on the stop.
    pub landed: bool,
    /// A step size the rule chose that is not a positive number (the step was not taken).
    pub failed_dt: Option<f64>,
    /// (steps taken before it, its size): the first step the rule made shorter than the
    /// crawl guard's floor.
    pub crawl: Option<(usize, f64)>,
}

/// A backend's way of advancing a prepared scene. The driver calls `advance` until the
/// end, `watchdog` after each, `sync` before callbacks that read particles. Each counts
/// the evaluations it makes in `Scene::rhs_evaluations`.
pub trait Executor<T: Real, const D: usize, K: Kernel> {
    /// Some steps towards a stop: one on the CPU (callbacks see every step), a batch on
    /// the GPU (as many as reach the stop if the step size holds).
    fn advance(
        &mut self,
        scene: &mut Scene<T, D, K>,
        rule: &StepSize,
        leg: Leg,
        t: f64,
    ) -> Result<Advance>;
    /// The first non-finite value the last advance made, as an error naming the field,
    /// particle and where it was born; `before` and `after` are (time, step) at the
    /// advance's start and end.
    fn watchdog(
        &mut self,
        scene: &mut Scene<T, D, K>,
        advance: &Advance,
        before: (f64, u64),
        after: (f64, u64),
    ) -> Result<()>;
    /// Brings the current state into the scene's storage (a no-op where it lives there).
    fn sync(&mut self, scene: &mut Scene<T, D, K>) -> Result<()>;
    /// Whether the scene's storage holds the current state after every advance.
    fn on_host(&self) -> bool;
    /// What a checkpoint keeps of the executor beyond the scene's storage; an error where
    /// its state cannot be kept (`checkpoint`).
    fn registers(&self) -> Result<Registers>;
    /// Takes up a checkpoint's registers (those `registers` gave) at a restart.
    fn restore_registers(&mut self, registers: Registers);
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
        Backend::Gpu => {
            check_gpu::<T>()?;
            #[cfg(feature = "gpu")]
            return drive(scene, step, t_end, callbacks, |scene| {
                crate::gpu::GpuExecutor::new(scene, integrator)
            });
            #[cfg(not(feature = "gpu"))]
            unreachable!("check_gpu refuses a build without the GPU backend")
        }
    }
}

/// Refuses the GPU for a scene it cannot run: one in f64 (the GPU computes in f32, and
/// does not round a scene silently), or any, in a build without the GPU backend.
fn check_gpu<T: Real>() -> Result<()> {
    if cfg!(not(feature = "gpu")) {
        return input("this build of sph-runtime has no GPU backend: enable its `gpu` feature");
    }
    if T::NAME != "f32" {
        return input(format!(
            "the GPU computes in f32, but the scene is {}: use --precision f32 (the default on the GPU) or --backend cpu",
            T::NAME
        ));
    }
    Ok(())
}

/// Times `steps` steps on a backend for a throughput benchmark: after one untimed step
/// (caches, the GPU's pipelines), with no callbacks and no landing, each step of the
/// size `rule` gives, as a run's would. The watchdog checks the end state. Returns the
/// seconds the steps took; on the CPU, `Scene::times` has their breakdown.
pub fn time_steps<T: Real, const D: usize, K: Kernel>(
    backend: Backend,
    scene: &mut Scene<T, D, K>,
    integrator: Integrator,
    rule: &StepSize,
    steps: usize,
) -> Result<f64> {
    scene.prepare()?;
    match backend {
        Backend::Cpu => {
            let mut fresh = false;
            let mut step = |scene: &mut Scene<T, D, K>| {
                scene.sort_if_due();
                if scene.exchange_particles(0.0)? {
                    fresh = false;
                }
                let dt = rule.dt(scene);
                integrator.step(scene, dt, &mut fresh)
            };
            let mut timed = || -> Result<f64> {
                step(scene)?;
                scene.reset_times();
                let start = Instant::now();
                for _ in 0..steps {
                    step(scene)?;
                }
                let seconds = start.elapsed().as_secs_f64();
                scene.check_finite(0.0, steps as u64)?;
                Ok(seconds)
            };
            let seconds = timed();
            // In creation order whatever the outcome, as `drive` leaves it.
            scene.restore_creation_order();
            seconds
        }
        Backend::Gpu => {
            check_gpu::<T>()?;
            #[cfg(feature = "gpu")]
            {
                if scene.open_boundary_count() > 0 {
                    return input(
                        "a benchmark's steps on the GPU run without the host's particle exchange: \
                         time a scene with open boundaries through a run (`run_on`)",
                    );
                }
                let mut dev = crate::gpu::DeviceScene::new(crate::gpu::gpu()?, scene, integrator)?;
                dev.run_steps(rule, 1)?;
                let start = Instant::now();
                dev.run_steps(rule, steps)?;
                Ok(start.elapsed().as_secs_f64())
            }
            #[cfg(not(feature = "gpu"))]
            unreachable!("check_gpu refuses a build without the GPU backend")
        }
    }
}

/// Runs the scene from t = 0 to `t_end` on the CPU (see `drive`).
pub fn run<T: Real, const D: usize, K: Kernel>(
    scene: &mut Scene<T, D, K>,
    integrator: Integrator,
    step: StepSize,
    t_end: f64,
    callbacks: &mut [&mut dyn Callback<T, D, K>],
) -> Result<RunStats> {
    drive(scene, step, t_end, callbacks, |scene| {
        Ok(crate::cpu::CpuExecutor::new(scene, integrator, &step))
    })
}

/// The time loop: from t = 0 to `t_end`, the executor `start` makes advancing the scene.
/// After every advance the watchdog looks for a non-finite value, the crawl guard for a
/// collapsing step; callbacks see the state after each advance (on the GPU, those that
/// read particles only when it landed on a time they asked for: `Callback::next_time`).
/// The scene's storage is in creation order when it returns, whatever the outcome (see
/// `Scene::set_cell_sort`).
pub fn drive<T, const D: usize, K, E>(
    scene: &mut Scene<T, D, K>,
    rule: StepSize,
    t_end: f64,
    callbacks: &mut [&mut dyn Callback<T, D, K>],
    start_executor: impl FnOnce(&mut Scene<T, D, K>) -> Result<E>,
) -> Result<RunStats>
where
    T: Real,
    K: Kernel,
    E: Executor<T, D, K>,
{
    let driven = drive_in_order(scene, rule, t_end, callbacks, start_executor);
    scene.restore_creation_order();
    driven
}

fn drive_in_order<T, const D: usize, K, E>(
    scene: &mut Scene<T, D, K>,
    rule: StepSize,
    t_end: f64,
    callbacks: &mut [&mut dyn Callback<T, D, K>],
    start_executor: impl FnOnce(&mut Scene<T, D, K>) -> Result<E>,
) -> Result<RunStats>
where
    T: Real,
    K: Kernel,
    E: Executor<T, D, K>,
{
    check_end_time(t_end)?;
    let restart = scene.restart.take();
    scene.prepare()?;
    if let Some(c) = &restart {
        scene.check_checkpoint(c)?;
        if c.t >= t_end * (1.0 - 1e-12) {
            return input(format!(
                "the checkpoint is at t = {} s, at or past the end time {t_end} s: give a later end time",
                c.t
            ));
        }
        scene.restore(c)?;
    }
    let start = Instant::now();
    initial_evaluation(scene)?;
    let ruled_dt = rule.dt(scene);
    if let Some(c) = &restart {
        // The derivatives and auxiliary fields as the step before left them, bit for bit.
        scene.restore(c)?;
    }
    // The evaluations counted before the checkpoint count in this run's too.
    let rhs0 = scene.rhs_evaluations;
    scene.rhs_evaluations += restart.as_ref().map_or(0, |c| c.rhs_evaluations);
    let first_dt = restart.as_ref().map_or(ruled_dt, |c| c.first_dt);
    let mut executor = start_executor(scene)?;
    let mut state = RunState::new(t_end, scene.particles());
    // How the run steps, which a checkpoint records and a restart must match (an
    // executor whose state cannot be kept refuses here).
    let steps_as = match restart.is_some() || scene.checkpoints.is_some() {
        true => stepping(executor.registers()?, &rule),
        false => String::new(),
    };
    if let Some(c) = &restart {
        let registers = executor.registers()?;
        if steps_as != c.integrator {
            return input(format!(
                "the checkpoint was written by a run stepping with {}, this one steps with {}: \
                 restart with the integrator and CFL number of the run that wrote it",
                c.integrator, steps_as
            ));
        }
        executor.restore_registers(Registers {
            fresh: c.fresh,
            ..registers
        });
        (state.t, state.step, state.dt, state.restarted) = (c.t, c.step, c.dt, true);
    }
    let mut checkpoints = scene
        .checkpoints
        .clone()
        .map(|p| CheckpointWriter::new(p, state.t, steps_as));
    let loop_state = |state: &RunState| LoopState {
        t: state.t,
        step: state.step,
        dt: state.dt,
        first_dt,
        rhs_evaluations: state.rhs_evaluations,
    };
    let mut stats = RunStats {
        min_dt: f64::INFINITY,
        ..Default::default()
    };
    for c in callbacks.iter_mut() {
        c.start_mut(scene, &state)?;
    }
    let floor = crawl_floor(scene, first_dt);
    while state.t < t_end * (1.0 - 1e-12) {
        let mut t_stop = next_stop(callbacks, state.t, t_end);
        if let Some(w) = checkpoints.as_ref().filter(|_| !executor.on_host()) {
            // The device's state reaches the host where steps land.
            t_stop = t_stop.min(w.at.next);
        }
        let leg = Leg {
            remaining: t_stop - state.t,
            floor,
        };
        let before = (state.t, state.step);
        let advance = executor.advance(scene, &rule, leg, state.t)?;
        for &dt in &advance.dts {
            state.t += dt;
            state.step += 1;
            state.dt = dt;
            stats.min_dt = stats.min_dt.min(dt);
            stats.max_dt = stats.max_dt.max(dt);
        }
        if advance.landed {
            state.t = t_stop;
        }
        state.rhs_evaluations = scene.rhs_evaluations - rhs0;
        executor.watchdog(scene, &advance, before, (state.t, state.step))?;
        if let Some(dt) = advance.failed_dt {
            return input(format!(
                "the step size became {dt} at t = {}: the least of the step limits ({}) and \
                 the run's bound is not a positive number; check the parameters the limits \
                 read (a sound speed, a viscosity, a stiffness)",
                state.t,
                scene.step_limit_names().join(", ")
            ));
        }
        if let Some((k, dt)) = advance.crawl {
            // The state is the advance's last; the time and step are the crawling step's.
            executor.sync(scene)?;
            let t = before.0 + advance.dts[..k].iter().sum::<f64>();
            check_crawl(scene, first_dt, dt, t, before.1 + k as u64)?;
        }
        if state.t <= before.0 && !advance.landed {
            return input(format!("the run made no progress at t = {}", state.t));
        }
        state.wall_seconds = start.elapsed().as_secs_f64();
        let synced = executor.on_host() || advance.landed;
        if synced {
            executor.sync(scene)?;
        }
        for c in callbacks.iter_mut() {
            if synced || !c.needs_state() {
                c.step_mut(scene, &state)?;
            }
        }
        if let Some(w) = checkpoints.as_mut() {
            if w.at.due(state.t) {
                if !synced {
                    executor.sync(scene)?;
                }
                w.write(
                    scene,
                    loop_state(&state),
                    executor.registers()?,
                    executor.on_host(),
                )?;
            }
        }
    }
    executor.sync(scene)?;
    if let Some(w) = checkpoints.as_mut() {
        w.write(
            scene,
            loop_state(&state),
            executor.registers()?,
            executor.on_host(),
        )?;
    }
    scene.restore_creation_order();
    for c in callbacks.iter_mut() {
        c.finish_mut(scene, &state)?;
    }
    // This run's own steps and evaluations (a restart's state counts on from the
    // checkpoint's), as its wall time is.
    stats.time_steps = state.step - restart.as_ref().map_or(0, |c| c.step);
    stats.rhs_evaluations =
        scene.rhs_evaluations - rhs0 - restart.as_ref().map_or(0, |c| c.rhs_evaluations);
    stats.wall_seconds = start.elapsed().as_secs_f64();
    stats.t = state.t;
    if stats.time_steps == 0 {
        stats.min_dt = 0.0;
    }
    Ok(stats)
}

/// How a run steps, as a checkpoint records it: the integrator and the step-size rule.
fn stepping(registers: Registers, rule: &StepSize) -> String {
    format!(
        "{}, CFL {}, steps at most {} s{}",
        registers.integrator,
        rule.cfl,
        rule.max,
        if rule.limits { "" } else { ", fixed" }
    )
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

/// The crawl guard's floor in seconds: `Scene::step_floor` times the first step, or 0
/// (no guard).
pub fn crawl_floor<T: Real, const D: usize, K: Kernel>(
    scene: &Scene<T, D, K>,
    first_dt: f64,
) -> f64 {
    if scene.step_floor > 0.0 {
        scene.step_floor * first_dt
    } else {
        0.0
    }
}

/// Whether a step of `dt` is below the crawl guard's floor (`crawl_floor`).
pub fn crawling<T: Real, const D: usize, K: Kernel>(
    scene: &Scene<T, D, K>,
    first_dt: f64,
    dt: f64,
) -> bool {
    dt < crawl_floor(scene, first_dt)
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
