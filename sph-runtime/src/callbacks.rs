//! Callbacks: progress, solution saving, and any closure a scene needs (probes, fronts).

use crate::error::Result;
use crate::scene::Scene;
use crate::{Kernel, Real};
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use std::path::PathBuf;

/// Where a run is, as callbacks see it.
#[derive(Clone, Copy, Debug)]
pub struct RunState {
    pub t: f64,
    pub step: u64,
    pub dt: f64,
    pub t_end: f64,
    pub rhs_evaluations: u64,
    pub wall_seconds: f64,
    pub particles: usize,
    /// The run continues from a checkpoint at `t` (callbacks resume rather than start).
    pub restarted: bool,
}

impl RunState {
    pub fn new(t_end: f64, particles: usize) -> Self {
        RunState {
            t: 0.0,
            step: 0,
            dt: 0.0,
            t_end,
            rhs_evaluations: 0,
            wall_seconds: 0.0,
            particles,
            restarted: false,
        }
    }
}

pub trait Callback<T: Real, const D: usize, K: Kernel> {
    /// The next simulated time at which this callback needs to see the state (an output,
    /// a probe). Steps land on it; the GPU backend brings the state back for it.
    fn next_time(&self) -> Option<f64> {
        None
    }
    /// Whether `step` reads the particles. On the GPU such callbacks are called at their
    /// `next_time` only (and at the end); the others (progress) after every batch of steps.
    fn needs_state(&self) -> bool {
        true
    }
    fn start(&mut self, _scene: &Scene<T, D, K>, _state: &RunState) -> Result<()> {
        Ok(())
    }
    fn step(&mut self, scene: &Scene<T, D, K>, state: &RunState) -> Result<()>;
    fn finish(&mut self, _scene: &Scene<T, D, K>, _state: &RunState) -> Result<()> {
        Ok(())
    }
    /// What the run calls: `start`, `step` and `finish`, unless a callback evaluates terms
    /// on the scene (`probes::WallForce`); it must leave the storage as it found it.
    fn start_mut(&mut self, scene: &mut Scene<T, D, K>, state: &RunState) -> Result<()> {
        self.start(scene, state)
    }
    fn step_mut(&mut self, scene: &mut Scene<T, D, K>, state: &RunState) -> Result<()> {
        self.step(scene, state)
    }
    fn finish_mut(&mut self, scene: &mut Scene<T, D, K>, state: &RunState) -> Result<()> {
        self.finish(scene, state)
    }
}

/// Callbacks as one (a scene file's probes), each seeing every step it would.
impl<T: Real, const D: usize, K: Kernel> Callback<T, D, K> for Vec<Box<dyn Callback<T, D, K>>> {
    fn next_time(&self) -> Option<f64> {
        self.iter().filter_map(|c| c.next_time()).reduce(f64::min)
    }
    fn needs_state(&self) -> bool {
        self.iter().any(|c| c.needs_state())
    }
    fn start(&mut self, scene: &Scene<T, D, K>, state: &RunState) -> Result<()> {
        self.iter_mut().try_for_each(|c| c.start(scene, state))
    }
    fn step(&mut self, scene: &Scene<T, D, K>, state: &RunState) -> Result<()> {
        self.iter_mut().try_for_each(|c| c.step(scene, state))
    }
    fn finish(&mut self, scene: &Scene<T, D, K>, state: &RunState) -> Result<()> {
        self.iter_mut().try_for_each(|c| c.finish(scene, state))
    }
    fn start_mut(&mut self, scene: &mut Scene<T, D, K>, state: &RunState) -> Result<()> {
        self.iter_mut().try_for_each(|c| c.start_mut(scene, state))
    }
    fn step_mut(&mut self, scene: &mut Scene<T, D, K>, state: &RunState) -> Result<()> {
        self.iter_mut().try_for_each(|c| c.step_mut(scene, state))
    }
    fn finish_mut(&mut self, scene: &mut Scene<T, D, K>, state: &RunState) -> Result<()> {
        self.iter_mut().try_for_each(|c| c.finish_mut(scene, state))
    }
}

/// Simulated times at a fixed interval: when the next is, and whether a step reached it.
#[derive(Clone, Copy, Debug)]
pub struct Schedule {
    pub every: f64,
    pub next: f64,
}

impl Schedule {
    pub fn new(every: f64) -> Self {
        Schedule { every, next: 0.0 }
    }
    /// At the start of a run at `t` (0, or a restart's time): the first time after it,
    /// summed as a run from 0 sums it, so that a restarted run stops where it would have.
    pub fn start(&mut self, t: f64) {
        self.next = self.every;
        self.due(t);
    }
    /// Whether `t` reached the next time (then moved past `t`).
    pub fn due(&mut self, t: f64) -> bool {
        let tiny = 1e-9 * self.every.max(1e-300);
        if t + tiny < self.next {
            return false;
        }
        while self.next <= t + tiny {
            self.next += self.every;
        }
        true
    }
    /// At the end of a run at `t`: whether `t` is past the last time it reached (the end
    /// then needs a sample of its own).
    pub fn ends_after_last(&self, t: f64) -> bool {
        self.next - self.every < t - 1e-12 * self.every
    }
}

/// Calls a closure every `every` seconds of simulated time (and at the start and the end).
pub struct Every<F> {
    at: Schedule,
    f: F,
}

impl<F> Every<F> {
    pub fn new(every: f64, f: F) -> Self {
        Every {
            at: Schedule::new(every),
            f,
        }
    }
}

impl<T: Real, const D: usize, K: Kernel, F> Callback<T, D, K> for Every<F>
where
    F: FnMut(&Scene<T, D, K>, &RunState) -> Result<()>,
{
    fn next_time(&self) -> Option<f64> {
        Some(self.at.next)
    }
    fn start(&mut self, scene: &Scene<T, D, K>, state: &RunState) -> Result<()> {
        self.at.start(state.t);
        (self.f)(scene, state)
    }
    fn step(&mut self, scene: &Scene<T, D, K>, state: &RunState) -> Result<()> {
        if self.at.due(state.t) {
            return (self.f)(scene, state);
        }
        Ok(())
    }
    fn finish(&mut self, scene: &Scene<T, D, K>, state: &RunState) -> Result<()> {
        // The last step already landed on an output time, or the end needs its own.
        if self.at.ends_after_last(state.t) {
            return (self.f)(scene, state);
        }
        Ok(())
    }
}

/// A progress bar with simulated time, steps and throughput; plain lines when stderr is
/// not a terminal (logs, CI).
pub struct Progress {
    bar: Option<ProgressBar>,
    quiet: bool,
    next_line: f64,
    last_draw: u64,
}

impl Progress {
    pub fn new(quiet: bool) -> Self {
        Progress {
            bar: None,
            quiet,
            next_line: 0.0,
            last_draw: 0,
        }
    }
    fn message(state: &RunState) -> String {
        let rate = if state.wall_seconds > 0.0 {
            state.particles as f64 * state.step as f64 / state.wall_seconds
        } else {
            0.0
        };
        format!(
            "t = {:.4} / {:.4} s, step {}, dt = {:.2e} s, {:.2} M particle-steps/s",
            state.t,
            state.t_end,
            state.step,
            state.dt,
            rate / 1e6
        )
    }
}

impl<T: Real, const D: usize, K: Kernel> Callback<T, D, K> for Progress {
    fn needs_state(&self) -> bool {
        false
    }
    fn start(&mut self, _scene: &Scene<T, D, K>, state: &RunState) -> Result<()> {
        if self.quiet {
            return Ok(());
        }
        let target = ProgressDrawTarget::stderr();
        if !target.is_hidden() {
            let bar = ProgressBar::with_draw_target(Some(1000), target);
            bar.set_style(
                ProgressStyle::with_template("{bar:30} {percent:>3}% {msg} (eta {eta})")
                    .unwrap_or_else(|_| ProgressStyle::default_bar()),
            );
            self.bar = Some(bar);
        } else {
            eprintln!(
                "running {} particles to t = {} s",
                state.particles, state.t_end
            );
        }
        self.next_line = 0.1;
        Ok(())
    }
    fn step(&mut self, _scene: &Scene<T, D, K>, state: &RunState) -> Result<()> {
        if self.quiet {
            return Ok(());
        }
        let done = if state.t_end > 0.0 {
            state.t / state.t_end
        } else {
            1.0
        };
        match &self.bar {
            Some(bar) => {
                // Every tenth step or so (the GPU reports once per batch of steps).
                if state.step >= self.last_draw + 10 || done >= 1.0 {
                    self.last_draw = state.step;
                    bar.set_position((done * 1000.0) as u64);
                    bar.set_message(Self::message(state));
                }
            }
            None => {
                if done + 1e-12 >= self.next_line {
                    eprintln!("{:3.0}% {}", done * 100.0, Self::message(state));
                    self.next_line += 0.1;
                }
            }
        }
        Ok(())
    }
    fn finish(&mut self, _scene: &Scene<T, D, K>, state: &RunState) -> Result<()> {
        if let Some(bar) = self.bar.take() {
            bar.set_position(1000);
            bar.finish_with_message(Self::message(state));
        }
        Ok(())
    }
}

/// Saves every system as VTK XML (`<out>/<system>_<n>.vtu`) every `every` seconds, and
/// keeps one `.pvd` series per system that ParaView opens with its time steps.
pub struct SaveSolution {
    pub dir: PathBuf,
    /// How the `.vtu` files hold their arrays (compressed unless set).
    pub format: crate::vtk::VtkFormat,
    at: Schedule,
    count: usize,
    series: Vec<Vec<(f64, String)>>,
}

impl SaveSolution {
    pub fn new(dir: impl Into<PathBuf>, every: f64) -> Self {
        SaveSolution {
            dir: dir.into(),
            format: crate::vtk::VtkFormat::default(),
            at: Schedule::new(every),
            count: 0,
            series: Vec::new(),
        }
    }
    /// The same, with the `.vtu` files in `format`.
    pub fn with_format(mut self, format: crate::vtk::VtkFormat) -> Self {
        self.format = format;
        self
    }
    fn save<T: Real, const D: usize, K: Kernel>(
        &mut self,
        scene: &Scene<T, D, K>,
        t: f64,
    ) -> Result<()> {
        self.series.resize(scene.slots.len(), Vec::new());
        for (s, slot) in scene.slots.iter().enumerate() {
            let file = format!("{}_{:04}.vtu", slot.name, self.count);
            crate::vtk::write_vtu(
                &self.dir.join(&file),
                self.format,
                slot.system.as_ref(),
                slot.creation_order(),
                slot.dynamic(),
                t,
            )?;
            self.series[s].push((t, file));
            crate::vtk::write_pvd(
                &self.dir.join(format!("{}.pvd", slot.name)),
                &self.series[s],
            )?;
        }
        self.count += 1;
        Ok(())
    }
}

impl SaveSolution {
    /// A restarted run at `t` continues the series its folder holds: the outputs up to
    /// `t` stay, the next is numbered after them (and replaces what a run past `t` wrote).
    fn resume<T: Real, const D: usize, K: Kernel>(
        &mut self,
        scene: &Scene<T, D, K>,
        t: f64,
    ) -> Result<()> {
        self.series.clear();
        for slot in &scene.slots {
            let mut series = crate::vtk::read_pvd(&self.dir.join(format!("{}.pvd", slot.name)))?;
            series.retain(|(ts, _)| *ts <= t + 1e-12 * t.abs().max(1e-300));
            self.series.push(series);
        }
        self.count = self.series.iter().map(Vec::len).max().unwrap_or(0);
        Ok(())
    }
}

impl<T: Real, const D: usize, K: Kernel> Callback<T, D, K> for SaveSolution {
    fn next_time(&self) -> Option<f64> {
        Some(self.at.next)
    }
    fn start(&mut self, scene: &Scene<T, D, K>, state: &RunState) -> Result<()> {
        std::fs::create_dir_all(&self.dir)
            .map_err(|e| crate::Error::Io(self.dir.display().to_string(), e))?;
        self.at.start(state.t);
        if state.restarted {
            return self.resume(scene, state.t);
        }
        self.save(scene, state.t)
    }
    fn step(&mut self, scene: &Scene<T, D, K>, state: &RunState) -> Result<()> {
        if self.at.due(state.t) {
            self.save(scene, state.t)?;
        }
        Ok(())
    }
    fn finish(&mut self, scene: &Scene<T, D, K>, state: &RunState) -> Result<()> {
        let last = self.series.first().and_then(|s| s.last()).map(|l| l.0);
        if last.is_none_or(|l| l < state.t - 1e-12) {
            self.save(scene, state.t)?;
        }
        Ok(())
    }
}

/// Two callbacks as one (a case's probe and its sensors), each seeing every step it would.
impl<T: Real, const D: usize, K: Kernel, A, B> Callback<T, D, K> for (A, B)
where
    A: Callback<T, D, K>,
    B: Callback<T, D, K>,
{
    fn next_time(&self) -> Option<f64> {
        match (self.0.next_time(), self.1.next_time()) {
            (Some(a), Some(b)) => Some(a.min(b)),
            (a, b) => a.or(b),
        }
    }
    fn needs_state(&self) -> bool {
        self.0.needs_state() || self.1.needs_state()
    }
    fn start(&mut self, scene: &Scene<T, D, K>, state: &RunState) -> Result<()> {
        self.0.start(scene, state)?;
        self.1.start(scene, state)
    }
    fn step(&mut self, scene: &Scene<T, D, K>, state: &RunState) -> Result<()> {
        self.0.step(scene, state)?;
        self.1.step(scene, state)
    }
    fn finish(&mut self, scene: &Scene<T, D, K>, state: &RunState) -> Result<()> {
        self.0.finish(scene, state)?;
        self.1.finish(scene, state)
    }
    fn start_mut(&mut self, scene: &mut Scene<T, D, K>, state: &RunState) -> Result<()> {
        self.0.start_mut(scene, state)?;
        self.1.start_mut(scene, state)
    }
    fn step_mut(&mut self, scene: &mut Scene<T, D, K>, state: &RunState) -> Result<()> {
        self.0.step_mut(scene, state)?;
        self.1.step_mut(scene, state)
    }
    fn finish_mut(&mut self, scene: &mut Scene<T, D, K>, state: &RunState) -> Result<()> {
        self.0.finish_mut(scene, state)?;
        self.1.finish_mut(scene, state)
    }
}
