//! Checkpoint and restart: every system's per-particle storage as the run holds it (the
//! integrated fields, their derivatives, the low-storage registers, the auxiliary fields),
//! in its storage order with each particle's id, and what the time loop carries from step
//! to step: time, step, step size, the first step (the crawl guard's reference), whether
//! the derivatives belong to the state (Verlet reuses them), the cell sort's rhythm and the
//! order a sort due next would take, the open boundaries' fluxes. A run restarted from it
//! on the CPU takes the same steps in the same order as the run that wrote it, so it ends
//! bitwise identical; on the GPU to rounding (the device evaluates the derivatives again).
//!
//! The file also holds the scene's description (`Scene::description`): its systems, their
//! parameters and fields, its terms, kernel, smoothing lengths and precision, and the
//! integrator; a restart refuses a checkpoint of another scene before it writes anything.

mod format;

use crate::callbacks::Schedule;
use crate::error::{input, Result};
use crate::open_boundary::Flux;
use crate::scene::Scene;
use crate::storage::NEW;
use crate::system::FieldData;
use crate::{Kernel, Real};
use std::path::{Path, PathBuf};

/// The file a run writes into its checkpoint folder.
pub const FILE: &str = "checkpoint.sph";

/// A run's state between two steps, as written to and read from a checkpoint file.
#[derive(Clone, Debug)]
pub struct Checkpoint {
    /// The scene's description (`Scene::description`), line by line.
    pub scene: Vec<String>,
    pub integrator: String,
    pub t: f64,
    pub step: u64,
    pub dt: f64,
    pub first_dt: f64,
    pub rhs_evaluations: u64,
    /// The derivatives in storage belong to the state (Verlet reuses them).
    pub fresh: bool,
    pub steps_unsorted: usize,
    pub systems: Vec<SystemState>,
    pub fluxes: Vec<Flux>,
}

/// One system's storage in a checkpoint.
#[derive(Clone, Debug)]
pub struct SystemState {
    pub name: String,
    pub len: usize,
    pub next_id: u32,
    pub dynamic: bool,
    /// The id of the particle in each storage slot (empty: creation order).
    pub creation: Vec<u32>,
    /// The order the cell sort due at the next step gives the storage (it sorts by the
    /// cells of the last evaluation's grid, which a restart does not rebuild).
    pub pending_sort: Option<Vec<u32>>,
    /// (name, every real of the field, particle after particle) per allocated field.
    pub fields: Vec<(String, Vec<f64>)>,
}

/// What of an executor's state a checkpoint keeps beyond the scene's storage.
#[derive(Clone, Copy, Debug)]
pub struct Registers {
    pub integrator: &'static str,
    /// The derivatives in storage belong to the current state.
    pub fresh: bool,
}

/// Where and how often a run writes checkpoints (`Scene::set_checkpoints`).
#[derive(Clone, Debug)]
pub struct CheckpointPlan {
    pub dir: PathBuf,
    /// Simulated seconds between checkpoints.
    pub every: f64,
}

impl Checkpoint {
    /// Reads a checkpoint: the file, or `checkpoint.sph` in the folder `path` names.
    pub fn read(path: &Path) -> Result<Checkpoint> {
        let file = if path.is_dir() {
            path.join(FILE)
        } else {
            path.to_path_buf()
        };
        let bytes = std::fs::read(&file).map_err(|e| {
            crate::Error::Io(
                format!(
                    "{} (a run writes its checkpoint `{FILE}` into its output folder with \
                     --checkpoint-interval)",
                    file.display()
                ),
                e,
            )
        })?;
        format::decode(&bytes, &file)
    }

    /// Writes the checkpoint into `dir` as `checkpoint.sph`: through a temporary file,
    /// renamed over the previous checkpoint only once complete.
    pub fn write(&self, dir: &Path) -> Result<PathBuf> {
        let file = dir.join(FILE);
        crate::vtk::write_atomic(&file, &format::encode(self))?;
        Ok(file)
    }
}

/// The driver's side of checkpointing: the schedule, how the run steps (fixed for the
/// run), and the time of the last written.
pub(crate) struct CheckpointWriter {
    pub plan: CheckpointPlan,
    pub at: Schedule,
    stepping: String,
    last: f64,
}

impl CheckpointWriter {
    pub fn new(plan: CheckpointPlan, t: f64, stepping: String) -> Self {
        let mut at = Schedule::new(plan.every);
        at.start(t);
        CheckpointWriter {
            plan,
            at,
            stepping,
            last: f64::NAN,
        }
    }
    /// Writes the scene's state at `t` unless the last checkpoint was at that time.
    pub fn write<T: Real, const D: usize, K: Kernel>(
        &mut self,
        scene: &Scene<T, D, K>,
        loop_state: LoopState,
        registers: Registers,
        on_host: bool,
    ) -> Result<()> {
        if self.last == loop_state.t {
            return Ok(());
        }
        let checkpoint = scene.capture(loop_state, registers, &self.stepping, on_host);
        checkpoint.write(&self.plan.dir)?;
        self.last = loop_state.t;
        Ok(())
    }
}

/// What the time loop carries from step to step.
#[derive(Clone, Copy, Debug)]
pub(crate) struct LoopState {
    pub t: f64,
    pub step: u64,
    pub dt: f64,
    pub first_dt: f64,
    pub rhs_evaluations: u64,
}

impl<T: Real, const D: usize, K: Kernel> Scene<T, D, K> {
    /// Writes a checkpoint into `dir` every `every` seconds of simulated time and at the
    /// end of the run (`checkpoint` describes what it holds; `--checkpoint-interval`).
    /// On the CPU a checkpoint is taken at the first step that reaches its time, so the
    /// steps are those of a run without checkpoints; on the GPU steps land on it.
    pub fn set_checkpoints(&mut self, dir: impl Into<PathBuf>, every: f64) -> Result<()> {
        if !(every > 0.0 && every.is_finite()) {
            return input(format!(
                "the checkpoint interval must be a positive number of simulated seconds, got {every}"
            ));
        }
        self.checkpoints = Some(CheckpointPlan {
            dir: dir.into(),
            every,
        });
        Ok(())
    }

    /// Starts the next run from `checkpoint` (`Checkpoint::read`) instead of t = 0; the
    /// run refuses a checkpoint of another scene (see `description`) or at or past its
    /// end time, before any callback starts.
    pub fn set_restart(&mut self, checkpoint: Checkpoint) {
        self.restart = Some(Box::new(checkpoint));
    }

    /// What a checkpoint must agree with to be restarted here, line by line: dimension,
    /// precision and kernel; per system its name, type, particles at the start, smoothing
    /// length, parameters and allocated fields; the terms; the periodic box.
    pub fn description(&self) -> Vec<String> {
        let mut lines = vec![format!(
            "{D}D, {}, kernel {}, {} open boundaries",
            T::NAME,
            K::NAME,
            self.open_boundaries.len()
        )];
        for s in &self.slots {
            lines.push(format!(
                "system `{}`: {}, {} particles at the start, h = {:?}",
                s.name,
                s.system.type_name(),
                s.initial_count,
                s.h
            ));
            let fields = s.system.fields();
            let mut allocated = Vec::new();
            for (i, f) in fields.iter().enumerate() {
                match s.system.field_data(i) {
                    FieldData::ParamScalar(v) => {
                        lines.push(format!("  `{}`.{} = {:?}", s.name, f.name, v.f64()))
                    }
                    FieldData::ParamVector(v) => lines.push(format!(
                        "  `{}`.{} = {:?}",
                        s.name,
                        f.name,
                        v.iter().map(|c| c.f64()).collect::<Vec<_>>()
                    )),
                    _ if s.system.is_allocated(i) => allocated.push(f.name),
                    _ => {}
                }
            }
            lines.push(format!("  `{}` fields: {}", s.name, allocated.join(" ")));
        }
        lines.push(format!("terms: {}", self.terms().join(", ")));
        lines.push(format!(
            "cell sort every {} steps, crawl guard at {} of the first step",
            self.cell_sort_every, self.step_floor
        ));
        if let Some((lo, hi, axes)) = &self.periodic_box {
            lines.push(format!("periodic along {axes:?} in {lo:?}..{hi:?}"));
        }
        lines
    }

    /// The state a checkpoint holds, as it is now (after a step, on the host), written by
    /// a run that steps as `stepping` says.
    pub(crate) fn capture(
        &self,
        at: LoopState,
        registers: Registers,
        stepping: &str,
        on_host: bool,
    ) -> Checkpoint {
        // The host's cell sort runs only on the CPU; a sort due next is taken as the
        // last grid gives it.
        let sort_next = on_host && self.cell_sort_every > 0 && self.steps_unsorted == 0;
        let pending = if sort_next {
            self.sort_orders()
        } else {
            vec![None; self.slots.len()]
        };
        let systems = self
            .slots
            .iter()
            .zip(pending)
            .map(|(s, pending_sort)| {
                let fields = s.system.fields();
                let fields = (0..fields.len())
                    .filter(|&i| fields[i].per_particle() && s.system.is_allocated(i))
                    .map(|i| {
                        let reals = s.system.field_data(i);
                        let values = reals.as_reals().iter().map(|v| v.f64()).collect();
                        (fields[i].name.to_string(), values)
                    })
                    .collect();
                SystemState {
                    name: s.name.clone(),
                    len: s.system.len(),
                    next_id: s.next_id,
                    dynamic: s.dynamic,
                    creation: s.creation.clone(),
                    pending_sort,
                    fields,
                }
            })
            .collect();
        Checkpoint {
            scene: self.description(),
            integrator: stepping.to_string(),
            t: at.t,
            step: at.step,
            dt: at.dt,
            first_dt: at.first_dt,
            rhs_evaluations: at.rhs_evaluations,
            fresh: registers.fresh,
            steps_unsorted: if on_host { self.steps_unsorted } else { 0 },
            systems,
            fluxes: self.open_boundaries.iter().map(|b| b.flux).collect(),
        }
    }

    /// An error naming the first line where the checkpoint's scene and this one differ.
    pub(crate) fn check_checkpoint(&self, c: &Checkpoint) -> Result<()> {
        let here = self.description();
        let differs = (0..here.len().max(c.scene.len()))
            .find(|&i| here.get(i) != c.scene.get(i))
            .map(|i| {
                let line = |l: Option<&String>| {
                    l.map_or("nothing".to_string(), |l| format!("`{}`", l.trim()))
                };
                (line(c.scene.get(i)), line(here.get(i)))
            });
        if let Some((theirs, ours)) = differs {
            return input(format!(
                "the checkpoint is of another scene: it has {theirs} where this scene has {ours}; \
                 restart with the case, flags or scene file of the run that wrote it"
            ));
        }
        Ok(())
    }

    /// What `restore` relies on, checked before it changes anything: the systems and
    /// fluxes match the scene's, the counts fit, the ids and a pending sort's order are of
    /// the counts, the time and the steps are finite numbers.
    fn check_contents(&self, c: &Checkpoint) -> std::result::Result<(), String> {
        if c.systems.len() != self.slots.len() || c.fluxes.len() != self.open_boundaries.len() {
            return Err("its systems or open boundaries are not the scene's".into());
        }
        if ![c.t, c.dt, c.first_dt]
            .iter()
            .all(|v| v.is_finite() && *v >= 0.0)
        {
            return Err(format!("its time {} or step {} is not a number", c.t, c.dt));
        }
        if c.steps_unsorted >= self.cell_sort_every.max(1) {
            return Err("its cell sort's rhythm is past the scene's interval".into());
        }
        for (i, (s, saved)) in self.slots.iter().zip(&c.systems).enumerate() {
            let room = if saved.dynamic {
                self.capacity(i)
            } else {
                s.initial_count
            };
            if saved.name != s.name || saved.len > room || (!saved.dynamic && saved.len != room) {
                return Err(format!(
                    "system `{}` holds {} particles where the scene's `{}` has room for {room}",
                    saved.name, saved.len, s.name
                ));
            }
            if !saved.creation.is_empty() && saved.creation.len() != saved.len {
                return Err(format!("the ids of `{}` do not match its count", s.name));
            }
            if let Some(order) = &saved.pending_sort {
                let mut seen = vec![false; saved.len];
                let permutation = order.len() == saved.len
                    && order.iter().all(|&k| {
                        (k as usize) < saved.len && !std::mem::replace(&mut seen[k as usize], true)
                    });
                if !permutation {
                    return Err(format!(
                        "the sort order of `{}` is not of its particles",
                        s.name
                    ));
                }
            }
        }
        Ok(())
    }

    /// Puts a checkpoint's storage, ids, fluxes and sort rhythm into the scene (of the
    /// same description, `check_checkpoint`).
    pub(crate) fn restore(&mut self, c: &Checkpoint) -> Result<()> {
        let damaged = |what: String| input(format!("the checkpoint is damaged: {what}"));
        if let Err(what) = self.check_contents(c) {
            return damaged(what);
        }
        for (s, saved) in self.slots.iter_mut().zip(&c.systems) {
            if saved.len != s.system.len() {
                s.system.gather(&vec![NEW; saved.len], s.allocated);
            }
            let fields = s.system.fields();
            for (name, values) in &saved.fields {
                let Some(i) = fields.iter().position(|f| f.name == name) else {
                    return damaged(format!("system `{}` has no field `{name}`", s.name));
                };
                let reals = s.system.field_data_mut(i).into_reals();
                if reals.len() != values.len() {
                    return damaged(format!(
                        "field `{name}` of `{}` holds {} numbers, the system needs {}",
                        s.name,
                        values.len(),
                        reals.len()
                    ));
                }
                reals
                    .iter_mut()
                    .zip(values)
                    .for_each(|(r, &v)| *r = T::of(v));
            }
            s.creation = saved.creation.clone();
            s.next_id = saved.next_id;
            s.dynamic = saved.dynamic;
            s.grid_built = false;
        }
        let pending: Vec<Option<Vec<u32>>> =
            c.systems.iter().map(|s| s.pending_sort.clone()).collect();
        self.pending_sort = pending.iter().any(Option::is_some).then_some(pending);
        self.steps_unsorted = c.steps_unsorted;
        for (b, f) in self.open_boundaries.iter_mut().zip(&c.fluxes) {
            b.flux = *f;
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sample() -> Checkpoint {
        Checkpoint {
            scene: vec!["2D, f64".into(), "system `fluid`".into()],
            integrator: "ck2n54".into(),
            t: 0.125,
            step: 42,
            dt: 1.5e-4,
            first_dt: 2e-4,
            rhs_evaluations: 210,
            fresh: true,
            steps_unsorted: 3,
            systems: vec![SystemState {
                name: "fluid".into(),
                len: 2,
                next_id: 2,
                dynamic: false,
                creation: vec![1, 0],
                pending_sort: Some(vec![0, 1]),
                fields: vec![("x".into(), vec![0.1, -0.0, f64::MIN_POSITIVE, 1e300])],
            }],
            fluxes: vec![Flux {
                particles_in: 7,
                mass_in: 0.5,
                ..Default::default()
            }],
        }
    }

    #[test]
    fn a_checkpoint_reads_back_as_written_and_a_damaged_one_is_refused() {
        let path = Path::new("test.sph");
        let bytes = format::encode(&sample());
        let back = format::decode(&bytes, path).unwrap();
        assert_eq!(format!("{back:?}"), format!("{:?}", sample()));
        let bits: Vec<u64> = back.systems[0].fields[0]
            .1
            .iter()
            .map(|v| v.to_bits())
            .collect();
        let want: Vec<u64> = sample().systems[0].fields[0]
            .1
            .iter()
            .map(|v| v.to_bits())
            .collect();
        assert_eq!(bits, want);
        for at in [20, bytes.len() / 2, bytes.len() - 1] {
            let mut changed = bytes.clone();
            changed[at] ^= 1;
            let e = format::decode(&changed, path).unwrap_err().to_string();
            assert!(e.contains("checksum"), "byte {at}: {e}");
        }
        let e = format::decode(&bytes[..bytes.len() - 9], path)
            .unwrap_err()
            .to_string();
        assert!(e.contains("checksum"), "{e}");
        let e = format::decode(b"<?xml", path).unwrap_err().to_string();
        assert!(e.contains("not a checkpoint"), "{e}");
    }
}
