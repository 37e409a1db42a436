//! A scene: the particle systems, the ordered passes of one right-hand-side evaluation,
//! the kernel and the systems' smoothing lengths. Only the fields the named terms use are
//! allocated, and only the named terms are compiled into the fused pair loops.
//!
//! Here: the builder and the accessors. `terms`: the term tuples a pass fuses; `passes`:
//! the passes as the plan sees them (what they read and write, their WGSL); `plan`: the
//! analysis at `prepare` (allocation, checks, set-up); `smoothing`: the smoothing length
//! of each system and of each pass; `watchdog`: the first non-finite value. The loops
//! that run a pass are the CPU executor's (`crate::cpu`); the GPU's kernels are in
//! `crate::gpu`.

mod cell_order;
mod passes;
mod plan;
pub(crate) mod population;
mod slot;
mod smoothing;
mod step_limits;
mod terms;
mod watchdog;

#[cfg(feature = "gpu")]
pub(crate) use cell_order::sort_due;
pub use cell_order::DEFAULT_CELL_SORT;
pub(crate) use passes::{downcast, mask_of};
pub use passes::{PairPass, Pass, PassUsage, UpdatePass};
pub use population::{by_id, MIN_CAPACITY};
pub use slot::{DynSystem, Handle, Slot};
pub(crate) use smoothing::{pair_kernel, pair_smoothing};
pub(crate) use step_limits::least;
pub use step_limits::{StepLimitOf, StepLimitPass};
pub use terms::{PairTerms, UpdateTerms};

use crate::error::{input, Result};
use crate::kernel::KernelAt;
use crate::neighbors::CellGrid;
use crate::periodic::Periodic;
use crate::system::{FieldData, FieldDataMut, ParticleSystem, Role};
use crate::{Kernel, Real, Vector};
use std::marker::PhantomData;

/// Wall time by phase of the time step, in seconds: the neighbour search, the passes
/// (pair interactions and updates), and the integration (stages, step size, watchdog).
#[derive(Clone, Copy, Debug, Default)]
pub struct PhaseTimes {
    /// Building the cell grids.
    pub neighbor_search: f64,
    /// Zeroing the derivatives and pair sums before each evaluation (CPU).
    pub clearing: f64,
    pub interactions: f64,
    pub integration: f64,
    /// Sorting the storage by cell at step boundaries (CPU, `Scene::set_cell_sort`).
    pub sorting: f64,
    /// The watchdog's look for non-finite values after each step (CPU; part of
    /// `integration`).
    pub watchdog: f64,
}

impl PhaseTimes {
    pub fn total(&self) -> f64 {
        self.neighbor_search + self.clearing + self.interactions + self.integration + self.sorting
    }
    /// The part inside right-hand-side evaluations (what the integrators subtract from
    /// their own time).
    pub fn rhs(&self) -> f64 {
        self.neighbor_search + self.clearing + self.interactions
    }
}

/// A scene: its systems, passes, kernel and run settings. Its storage is reached through
/// methods: systems by typed handle (`get`, `get_mut`) or by index (`system`, `positions`,
/// `field`, `field_mut`), and the scene's own settings (`kernel`, `set_step_floor`).
pub struct Scene<T: Real, const D: usize, K: Kernel> {
    pub(crate) slots: Vec<Slot<T, D>>,
    pub(crate) passes: Vec<Box<dyn Pass<T, D, K>>>,
    /// Passes run once, before the first evaluation (quantities of the initial
    /// configuration, such as TLSPH's kernel correction).
    pub(crate) setup_passes: Vec<Box<dyn Pass<T, D, K>>>,
    /// The bounds on the step size the methods name (`step_limit`).
    pub(crate) step_limits: Vec<Box<dyn StepLimitPass<T, D>>>,
    pub(crate) kernel: KernelAt<K, T>,
    pub(crate) rhs_evaluations: u64,
    /// Where the CPU's time went (the GPU measures its own, see `gpu::DeviceScene::profile`).
    pub(crate) times: PhaseTimes,
    /// The CPU's seconds in each pass of `passes` (same order), since `reset_times`.
    pub(crate) pass_seconds: Vec<f64>,
    /// The periodic axes, if any (`Scene::set_periodic`), their cells at least the largest
    /// support wide.
    pub(crate) periodic: Option<Periodic>,
    /// The periodic box as `set_periodic` was given it (lo, hi, axes): the cells are
    /// recomputed when a smoothing length changes.
    pub(crate) periodic_box: Option<(Vec<f64>, Vec<f64>, Vec<usize>)>,
    /// The crawl guard: a run stops once its step size falls below this fraction of its
    /// first step (0 turns the guard off). See `DEFAULT_STEP_FLOOR`.
    pub(crate) step_floor: f64,
    /// Where the first non-finite value of the current step was born (see `rhs`).
    pub(crate) born: std::sync::Mutex<Option<watchdog::Born>>,
    /// Per pass: (system, fields written, fields read of a, (b, fields read of b)).
    pub(crate) pass_fields: Vec<plan::PassFields>,
    /// The forms of stored energy the methods define (`Scene::add_energy`).
    pub(crate) energy_forms: Vec<crate::energy::EnergyForm<T, D>>,
    /// The CPU sorts the storage by cell every this many steps (0: never); see
    /// `set_cell_sort`. `steps_unsorted` counts the steps since the last sort.
    pub(crate) cell_sort_every: usize,
    pub(crate) steps_unsorted: usize,
    /// The open boundaries' zones (`Scene::add_open_boundary`).
    pub(crate) open_boundaries: Vec<crate::open_boundary::OpenBoundary<D>>,
    /// Where a run writes checkpoints (`set_checkpoints`), and the one it starts from
    /// (`set_restart`, taken by the run).
    pub(crate) checkpoints: Option<crate::checkpoint::CheckpointPlan>,
    pub(crate) restart: Option<Box<crate::checkpoint::Checkpoint>>,
    /// The orders of the sort due at the first step after a restart (`sort_if_due`).
    pub(crate) pending_sort: Option<Vec<Option<Vec<u32>>>>,
    pub(crate) prepared: bool,
}

/// The crawl guard's default floor, as a fraction of the first step. A weakly compressible
/// fluid keeps |v| below c0 / 10 (Monaghan 1994), so its CFL step dt = cfl h / (c0 + |v|)
/// stays within 10 % of the first one (a dam break's impact jets reach 0.15 c0); the fixed
/// limits (gravity, viscosity) bound every step alike, and structures and grains step at a
/// fixed rate. A step ten times smaller than the first means |v| near 9 c0: the run has
/// left its model and would only crawl towards the end (the dam break at CFL 3 does, at
/// 2 % of its first step).
pub const DEFAULT_STEP_FLOOR: f64 = 0.1;

impl<T: Real, const D: usize, K: Kernel> Scene<T, D, K> {
    /// A scene with kernel `K` at smoothing length `h`: every system's, unless
    /// `set_smoothing_length` gives one its own.
    pub fn new(h: f64) -> Result<Self> {
        if !(h > 0.0 && h.is_finite()) {
            return input(format!(
                "the smoothing length must be positive and finite, got {h}"
            ));
        }
        Ok(Scene {
            slots: Vec::new(),
            passes: Vec::new(),
            setup_passes: Vec::new(),
            step_limits: Vec::new(),
            kernel: KernelAt::new(h, D),
            rhs_evaluations: 0,
            times: PhaseTimes::default(),
            pass_seconds: Vec::new(),
            periodic: None,
            periodic_box: None,
            step_floor: DEFAULT_STEP_FLOOR,
            born: std::sync::Mutex::new(None),
            pass_fields: Vec::new(),
            energy_forms: Vec::new(),
            cell_sort_every: cell_order::DEFAULT_CELL_SORT,
            steps_unsorted: 0,
            open_boundaries: Vec::new(),
            checkpoints: None,
            restart: None,
            pending_sort: None,
            prepared: false,
        })
    }

    /// Makes the scene periodic along `axes` of the box `lo`..`hi`: particles leaving
    /// through a face re-enter through the opposite one, and interact across it. Every
    /// particle must start inside the box along those axes.
    pub fn set_periodic(&mut self, lo: [f64; D], hi: [f64; D], axes: &[usize]) -> Result<()> {
        let previous = self
            .periodic_box
            .replace((lo.to_vec(), hi.to_vec(), axes.to_vec()));
        let made = self.make_periodic();
        if made.is_err() {
            self.periodic_box = previous;
        }
        made
    }

    /// Adds a system at the scene's smoothing length (`set_smoothing_length` gives it its
    /// own).
    pub fn add<S: ParticleSystem<T, D>>(&mut self, name: &str, system: S) -> Handle<S> {
        let count = system.len();
        let mut grid = CellGrid::new(self.kernel.radius);
        if let Some(p) = &self.periodic {
            grid.set_periodic(p.clone());
        }
        self.slots.push(Slot {
            name: name.to_string(),
            system: Box::new(system),
            grid,
            h: self.kernel.h.f64(),
            kernel: 0,
            used: 0,
            cleared: 0,
            grid_built: false,
            searched: false,
            initial_neighbors: Vec::new(),
            creation: Vec::new(),
            next_id: count as u32,
            initial_count: count,
            capacity: None,
            allocated: 0,
            dynamic: false,
        });
        self.prepared = false;
        Handle {
            index: self.slots.len() - 1,
            _s: PhantomData,
        }
    }

    /// Appends a fused pair pass: particles of `a` sum the terms `P` over neighbours in `b`.
    pub fn pairs<A, B, P>(&mut self, a: Handle<A>, b: Handle<B>, terms: P)
    where
        A: ParticleSystem<T, D>,
        B: ParticleSystem<T, D>,
        P: PairTerms<T, D, A, B>,
    {
        let pass = Self::pair_pass(a, b, terms);
        self.passes.push(pass);
        self.prepared = false;
    }

    /// Appends a per-particle update of `a`.
    pub fn update<A, U>(&mut self, a: Handle<A>, _terms: U)
    where
        A: ParticleSystem<T, D>,
        U: UpdateTerms<T, D, A>,
    {
        self.passes.push(Box::new(UpdatePass::<A, U> {
            a: a.index,
            _p: PhantomData,
        }));
        self.prepared = false;
    }

    /// Bounds the step size by `limit` at every particle of `a` (`#[sph::step_limit]`):
    /// each step is the least bound over the limits the scene names, and the run's `max`.
    pub fn step_limit<A, L>(&mut self, a: Handle<A>, _limit: L)
    where
        A: ParticleSystem<T, D>,
        L: crate::system::StepLimitTerm<T, D, A> + Send + Sync + 'static,
    {
        self.step_limits.push(Box::new(StepLimitOf::<A, L> {
            a: a.index,
            _p: PhantomData,
        }));
        self.prepared = false;
    }

    /// A pair pass run once before the first evaluation (and again after `get_mut`).
    pub fn setup_pairs<A, B, P>(&mut self, a: Handle<A>, b: Handle<B>, terms: P)
    where
        A: ParticleSystem<T, D>,
        B: ParticleSystem<T, D>,
        P: PairTerms<T, D, A, B>,
    {
        let pass = Self::pair_pass(a, b, terms);
        self.setup_passes.push(pass);
        self.prepared = false;
    }

    /// An update run once before the first evaluation, after the setup pair passes
    /// before it.
    pub fn setup_update<A, U>(&mut self, a: Handle<A>, _terms: U)
    where
        A: ParticleSystem<T, D>,
        U: UpdateTerms<T, D, A>,
    {
        self.setup_passes.push(Box::new(UpdatePass::<A, U> {
            a: a.index,
            _p: PhantomData,
        }));
        self.prepared = false;
    }

    fn pair_pass<A, B, P>(a: Handle<A>, b: Handle<B>, _terms: P) -> Box<dyn Pass<T, D, K>>
    where
        A: ParticleSystem<T, D>,
        B: ParticleSystem<T, D>,
        P: PairTerms<T, D, A, B>,
    {
        assert!(
            P::INITIAL == P::ALL_INITIAL,
            "the terms {:?} mix the initial and the current configuration; name them in two passes",
            P::names()
        );
        assert!(
            P::ats().iter().all(|at| *at == P::AT),
            "the terms {:?} take their geometry at different points ({:?}); name them in separate passes",
            P::names(),
            P::ats()
        );
        Box::new(PairPass::<A, B, P> {
            a: a.index,
            b: b.index,
            _p: PhantomData,
        })
    }

    /// The handle of system `index` if it is of type `S`.
    pub fn handle<S: ParticleSystem<T, D>>(&self, index: usize) -> Option<Handle<S>> {
        self.slots
            .get(index)?
            .system
            .as_any()
            .is::<S>()
            .then_some(Handle {
                index,
                _s: PhantomData,
            })
    }

    pub fn get<S: ParticleSystem<T, D>>(&self, h: Handle<S>) -> &S {
        self.slots[h.index]
            .system
            .as_any()
            .downcast_ref::<S>()
            .unwrap()
    }

    /// Mutable access; the scene re-checks its storage before the next evaluation.
    pub fn get_mut<S: ParticleSystem<T, D>>(&mut self, h: Handle<S>) -> &mut S {
        self.prepared = false;
        downcast::<S, T, D>(&mut self.slots[h.index])
    }

    /// A field of system `slot` by name, if the system has it and it is allocated.
    pub fn field(&self, slot: usize, name: &str) -> Option<FieldData<'_, T, D>> {
        let s = &self.slots[slot].system;
        let i = s.fields().iter().position(|f| f.name == name)?;
        let data = s.field_data(i);
        (!matches!(data, FieldData::Missing)).then_some(data)
    }

    /// A field of system `slot` by name, to write, if the system has it and it is allocated;
    /// the scene re-checks its storage before the next evaluation.
    pub fn field_mut(&mut self, slot: usize, name: &str) -> Option<FieldDataMut<'_, T, D>> {
        self.prepared = false;
        let s = &mut self.slots[slot].system;
        let i = s.fields().iter().position(|f| f.name == name)?;
        let data = s.field_data_mut(i);
        (!matches!(data, FieldDataMut::Missing)).then_some(data)
    }

    /// The number of systems; they are numbered in the order `add` added them.
    pub fn system_count(&self) -> usize {
        self.slots.len()
    }

    /// System `index`, whatever its type: its name, fields and storage.
    pub fn system(&self, index: usize) -> &dyn DynSystem<T, D> {
        self.slots[index].system.as_ref()
    }

    /// The name system `index` was added under.
    pub fn name(&self, index: usize) -> &str {
        &self.slots[index].name
    }

    /// The index of the system added under `name`.
    pub fn index_of(&self, name: &str) -> Option<usize> {
        self.slots.iter().position(|s| s.name == name)
    }

    /// The positions of system `index`.
    pub fn positions(&self, index: usize) -> &[Vector<T, D>] {
        self.slots[index].system.positions()
    }

    /// The `#[reference]` positions of system `index`, if it has them and they are given.
    pub fn reference_positions(&self, index: usize) -> Option<&[Vector<T, D>]> {
        self.slots[index].reference_positions()
    }

    /// Whether the passes accumulate field `name` of system `index` (a derivative or a
    /// pair sum, cleared before every evaluation), as `prepare` planned it.
    pub fn accumulates(&self, index: usize, name: &str) -> bool {
        let s = &self.slots[index];
        s.system
            .fields()
            .iter()
            .position(|f| f.name == name)
            .is_some_and(|i| s.cleared() & (1 << i) != 0)
    }

    /// The kernel at the scene's smoothing length (`h`, `radius`, `w`, `dw`): that of every
    /// system not given its own (`kernel_of`, `set_smoothing_length`, `set_kernel`; of a
    /// `Mixed` kernel type, its first).
    pub fn kernel(&self) -> &KernelAt<K, T> {
        &self.kernel
    }

    /// The periodic box, if the scene has one (`set_periodic`).
    pub fn periodic(&self) -> Option<&Periodic> {
        self.periodic.as_ref()
    }

    /// Right-hand-side evaluations made so far, on either backend.
    pub fn rhs_evaluations(&self) -> u64 {
        self.rhs_evaluations
    }

    /// Where the CPU's time went so far (the GPU measures its own: `DeviceScene::profile`).
    pub fn times(&self) -> PhaseTimes {
        self.times
    }

    /// Starts the CPU's phase times from zero.
    pub fn reset_times(&mut self) {
        self.times = PhaseTimes::default();
        self.pass_seconds.iter_mut().for_each(|t| *t = 0.0);
    }

    /// Where the CPU's interactions went: each pass (as `describe` names it) with its
    /// seconds since `reset_times`, in pass order.
    pub fn pass_times(&self) -> Vec<(String, f64)> {
        self.passes
            .iter()
            .enumerate()
            .map(|(i, p)| {
                let t = self.pass_seconds.get(i).copied().unwrap_or(0.0);
                (p.describe(&self.slots), t)
            })
            .collect()
    }

    /// The crawl guard's floor, as a fraction of the first step (see `DEFAULT_STEP_FLOOR`).
    pub fn step_floor(&self) -> f64 {
        self.step_floor
    }

    /// Sets the crawl guard's floor: a run stops once its step falls below `fraction` of
    /// its first step; 0 turns the guard off.
    pub fn set_step_floor(&mut self, fraction: f64) {
        self.step_floor = fraction;
    }

    pub fn particles(&self) -> usize {
        self.slots.iter().map(|s| s.system.len()).sum()
    }

    /// The names of the terms the scene runs, in pass order, without repetitions.
    pub fn terms(&self) -> Vec<&'static str> {
        let mut out: Vec<&'static str> = Vec::new();
        for p in &self.passes {
            for n in p.term_names() {
                if !out.contains(&n) {
                    out.push(n);
                }
            }
        }
        out
    }

    /// One WGSL module per pass, with the pass's description, then one per step limit.
    pub fn wgsl_modules(&self) -> Vec<(String, String)> {
        let passes = self.passes.iter().map(|p| {
            (
                p.describe(&self.slots),
                p.wgsl_module(&self.slots, self.periodic.as_ref()),
            )
        });
        let limits = self.step_limits.iter().map(|l| {
            (
                format!("step limit {}: {}", self.slots[l.system()].name, l.name()),
                l.wgsl_module(),
            )
        });
        passes.chain(limits).collect()
    }

    /// The passes, setup passes first (marked `once:`).
    pub fn describe(&self) -> Vec<String> {
        let setup = self
            .setup_passes
            .iter()
            .map(|p| format!("once: {}", p.describe(&self.slots)));
        setup
            .chain(self.passes.iter().map(|p| p.describe(&self.slots)))
            .collect()
    }

    /// Bytes of particle data allocated, per system.
    pub fn bytes(&self) -> usize {
        self.slots
            .iter()
            .map(|s| {
                let fields = s.system.fields();
                (0..fields.len())
                    .filter(|&i| fields[i].per_particle() && s.system.is_allocated(i))
                    .map(|i| {
                        s.system.field_data(i).components()
                            * std::mem::size_of::<T>()
                            * s.system.len()
                    })
                    .sum::<usize>()
            })
            .sum()
    }

    /// (system, particle, value) of the fastest particle and of the one with the largest
    /// acceleration (the velocity's derivative as the last evaluation left it), over the
    /// moving systems: what the crawl guard reports.
    #[allow(clippy::type_complexity)]
    pub fn extremes(&self) -> (Option<(String, usize, f64)>, Option<(String, usize, f64)>) {
        let mut best: [Option<(String, usize, f64)>; 2] = [None, None];
        for s in &self.slots {
            let fields = s.system.fields();
            let Some(v) = fields.iter().position(|f| f.role == Role::Velocity) else {
                continue;
            };
            let dv = crate::system::derivative_index(fields, v);
            for (k, field) in [Some(v), dv].into_iter().enumerate() {
                let Some(field) = field.filter(|&f| s.system.is_allocated(f)) else {
                    continue;
                };
                let data = s.system.field_data(field);
                let norm = |i: usize| {
                    (0..data.components())
                        .map(|c| data.get(i, c).f64().powi(2))
                        .sum::<f64>()
                        .sqrt()
                };
                let top = (0..data.len()).map(|i| (i, norm(i))).fold(
                    None,
                    |m: Option<(usize, f64)>, (i, x)| match m {
                        // A NaN never wins (nor does a tie).
                        Some((_, y)) if x.partial_cmp(&y) != Some(std::cmp::Ordering::Greater) => m,
                        _ => Some((i, x)),
                    },
                );
                if let Some((i, x)) = top {
                    if best[k].as_ref().is_none_or(|b| x > b.2) {
                        best[k] = Some((s.name.clone(), s.creation_index(i), x));
                    }
                }
            }
        }
        let [fastest, accelerated] = best;
        (fastest, accelerated)
    }
}
