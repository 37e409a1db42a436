//! A scene: the particle systems, the ordered passes of one right-hand-side evaluation,
//! the kernel and its smoothing length. Only the fields the named terms use are allocated,
//! and only the named terms are compiled into the fused pair loops.

use crate::error::{input, Error, Result};
use crate::kernel::KernelAt;
use crate::neighbors::{CellGrid, NeighborList, NeighborSearch};
use crate::periodic::Periodic;
use crate::system::{
    FieldData, FieldDataMut, FieldInfo, Pair, PairTerm, ParticleSystem, Role, UpdateTerm,
};
use crate::{Kernel, Real, Vector};
use rayon::prelude::*;
use std::any::Any;
use std::marker::PhantomData;

/// Object-safe view of a particle system, implemented for every `ParticleSystem`.
pub trait DynSystem<T: Real, const D: usize>: Send + Sync {
    fn as_any(&self) -> &dyn Any;
    fn as_any_mut(&mut self) -> &mut dyn Any;
    fn type_name(&self) -> &'static str;
    fn fields(&self) -> &'static [FieldInfo];
    fn len(&self) -> usize;
    fn is_empty(&self) -> bool {
        self.len() == 0
    }
    fn positions(&self) -> &[Vector<T, D>];
    fn allocate(&mut self, field: usize);
    fn is_allocated(&self, field: usize) -> bool;
    fn zero_field(&mut self, field: usize);
    fn field_data(&self, field: usize) -> FieldData<'_, T, D>;
    fn field_data_mut(&mut self, field: usize) -> FieldDataMut<'_, T, D>;
    fn kick(&mut self, dt: T);
    fn drift(&mut self, dt: T);
    fn lsrk_stage(&mut self, a: T, b: T, dt: T);
    fn max_speed(&self) -> T;
}

impl<T: Real, const D: usize, S: ParticleSystem<T, D>> DynSystem<T, D> for S {
    fn as_any(&self) -> &dyn Any {
        self
    }
    fn as_any_mut(&mut self) -> &mut dyn Any {
        self
    }
    fn type_name(&self) -> &'static str {
        S::TYPE_NAME
    }
    fn fields(&self) -> &'static [FieldInfo] {
        S::FIELDS
    }
    fn len(&self) -> usize {
        ParticleSystem::len(self)
    }
    fn positions(&self) -> &[Vector<T, D>] {
        ParticleSystem::positions(self)
    }
    fn allocate(&mut self, field: usize) {
        ParticleSystem::allocate(self, field)
    }
    fn is_allocated(&self, field: usize) -> bool {
        ParticleSystem::is_allocated(self, field)
    }
    fn zero_field(&mut self, field: usize) {
        ParticleSystem::zero_field(self, field)
    }
    fn field_data(&self, field: usize) -> FieldData<'_, T, D> {
        ParticleSystem::field_data(self, field)
    }
    fn field_data_mut(&mut self, field: usize) -> FieldDataMut<'_, T, D> {
        ParticleSystem::field_data_mut(self, field)
    }
    fn kick(&mut self, dt: T) {
        ParticleSystem::kick(self, dt)
    }
    fn drift(&mut self, dt: T) {
        ParticleSystem::drift(self, dt)
    }
    fn lsrk_stage(&mut self, a: T, b: T, dt: T) {
        ParticleSystem::lsrk_stage(self, a, b, dt)
    }
    fn max_speed(&self) -> T {
        ParticleSystem::max_speed(self)
    }
}

/// A typed reference to a system of a scene.
pub struct Handle<S> {
    pub index: usize,
    _s: PhantomData<fn() -> S>,
}
impl<S> Clone for Handle<S> {
    fn clone(&self) -> Self {
        *self
    }
}
impl<S> Copy for Handle<S> {}

pub struct Slot<T: Real, const D: usize> {
    pub name: String,
    pub system: Box<dyn DynSystem<T, D>>,
    pub grid: CellGrid<T, D>,
    /// Fields some term reads or writes.
    used: u64,
    /// Fields cleared before every right-hand side: derivatives and pair accumulators.
    cleared: u64,
    grid_built: bool,
    /// Some pass in the current configuration searches this system's neighbours.
    searched: bool,
    /// (b, the neighbours in system b of the initial configuration), one per system that
    /// initial-configuration passes of this one visit, shared by all of them.
    initial_neighbors: Vec<(usize, NeighborList)>,
}

impl<T: Real, const D: usize> Slot<T, D> {
    /// Fields cleared before every right-hand side, as a bit mask over `fields()`.
    pub fn cleared(&self) -> u64 {
        self.cleared
    }
    /// Whether a pass in the current configuration looks for neighbours in this system.
    pub fn searched(&self) -> bool {
        self.searched
    }
    /// The fixed neighbours in system `b` of the initial configuration (built by
    /// `Scene::prepare` for every initial-configuration pass).
    pub fn initial_neighbors(&self, b: usize) -> Option<&NeighborList> {
        self.initial_neighbors
            .iter()
            .find(|(s, _)| *s == b)
            .map(|(_, l)| l)
    }
    /// The `#[reference]` positions, if the system has them and they are given.
    pub fn reference_positions(&self) -> Option<&[Vector<T, D>]> {
        let i = self
            .system
            .fields()
            .iter()
            .position(|f| f.role == Role::Reference)?;
        match self.system.field_data(i) {
            FieldData::Vector(x) if x.len() == self.system.len() => Some(x),
            _ => None,
        }
    }
    pub fn moves(&self) -> bool {
        self.system
            .fields()
            .iter()
            .any(|f| f.role == Role::Velocity)
    }
}

/// Multiple sets of terms applied in one fused loop over the neighbours.
pub trait PairTerms<T: Real, const D: usize, A: ParticleSystem<T, D>, B: ParticleSystem<T, D>>:
    Send + Sync + 'static
{
    const USES_W: bool;
    const USES_DW: bool;
    /// Some term works in the initial configuration; `ALL_INITIAL`: every term does (a
    /// fused pass has one geometry).
    const INITIAL: bool;
    const ALL_INITIAL: bool;
    fn names() -> Vec<&'static str>;
    fn reads_a() -> Vec<&'static str>;
    fn reads_b() -> Vec<&'static str>;
    fn writes() -> Vec<&'static str>;
    fn wgsl(out: &mut Vec<&'static str>, functions: &mut Vec<&'static str>);
    /// # Safety
    /// As `PairTerm::eval`.
    unsafe fn eval(a: &A::Ptrs, i: usize, b: &B::Ptrs, j: usize, k: &Pair<T, D>, acc: &mut A::Acc);
}

/// Several updates applied one after the other to each particle.
pub trait UpdateTerms<T: Real, const D: usize, A: ParticleSystem<T, D>>:
    Send + Sync + 'static
{
    fn names() -> Vec<&'static str>;
    fn reads() -> Vec<&'static str>;
    fn writes() -> Vec<&'static str>;
    fn wgsl(out: &mut Vec<&'static str>, functions: &mut Vec<&'static str>);
    /// # Safety
    /// As `UpdateTerm::eval`.
    unsafe fn eval(a: &A::Ptrs, i: usize);
}

macro_rules! tuples {
    ($($t:ident),+) => {
        impl<T: Real, const D: usize, A: ParticleSystem<T, D>, B: ParticleSystem<T, D>, $($t),+>
            PairTerms<T, D, A, B> for ($($t,)+)
        where $($t: PairTerm<T, D, A, B> + Send + Sync + 'static),+
        {
            const USES_W: bool = false $(|| $t::USES_W)+;
            const USES_DW: bool = false $(|| $t::USES_DW)+;
            const INITIAL: bool = false $(|| $t::INITIAL)+;
            const ALL_INITIAL: bool = true $(&& $t::INITIAL)+;
            fn names() -> Vec<&'static str> { vec![$($t::NAME),+] }
            fn reads_a() -> Vec<&'static str> { [$($t::READS_A),+].concat() }
            fn reads_b() -> Vec<&'static str> { [$($t::READS_B),+].concat() }
            fn writes() -> Vec<&'static str> { [$($t::WRITES),+].concat() }
            fn wgsl(out: &mut Vec<&'static str>, functions: &mut Vec<&'static str>) {
                $( out.push($t::WGSL); $t::wgsl_functions(functions); )+
            }
            #[inline(always)]
            unsafe fn eval(a: &A::Ptrs, i: usize, b: &B::Ptrs, j: usize, k: &Pair<T, D>, acc: &mut A::Acc) {
                $( $t::eval(a, i, b, j, k, acc); )+
            }
        }
        impl<T: Real, const D: usize, A: ParticleSystem<T, D>, $($t),+> UpdateTerms<T, D, A> for ($($t,)+)
        where $($t: UpdateTerm<T, D, A> + Send + Sync + 'static),+
        {
            fn names() -> Vec<&'static str> { vec![$($t::NAME),+] }
            fn reads() -> Vec<&'static str> { [$($t::READS),+].concat() }
            fn writes() -> Vec<&'static str> { [$($t::WRITES),+].concat() }
            fn wgsl(out: &mut Vec<&'static str>, functions: &mut Vec<&'static str>) {
                $( out.push($t::WGSL); $t::wgsl_functions(functions); )+
            }
            #[inline(always)]
            unsafe fn eval(a: &A::Ptrs, i: usize) { $( $t::eval(a, i); )+ }
        }
    };
}
tuples!(T1);
tuples!(T1, T2);
tuples!(T1, T2, T3);
tuples!(T1, T2, T3, T4);
tuples!(T1, T2, T3, T4, T5);
tuples!(T1, T2, T3, T4, T5, T6);
tuples!(T1, T2, T3, T4, T5, T6, T7);
tuples!(T1, T2, T3, T4, T5, T6, T7, T8);

/// One step of a right-hand-side evaluation.
pub trait Pass<T: Real, const D: usize, K: Kernel>: Send + Sync {
    fn run(&self, slots: &mut [Slot<T, D>], kernel: &KernelAt<K, T>);
    /// Human-readable: `pair fluid <- wall: continuity, momentum`.
    fn describe(&self, slots: &[Slot<T, D>]) -> String;
    fn term_names(&self) -> Vec<&'static str>;
    /// The WGSL compute module of this pass: only its terms, the functions they call and
    /// the layout of the systems they touch (and the periodic box of a periodic scene).
    fn wgsl_module(&self, periodic: Option<&Periodic>) -> String;
    /// (system, fields) pairs this pass reads and writes.
    fn usage(&self) -> PassUsage;
    fn as_any(&self) -> &dyn Any;
}

pub struct PassUsage {
    pub a: usize,
    pub b: Option<usize>,
    pub reads_a: Vec<&'static str>,
    pub reads_b: Vec<&'static str>,
    pub writes: Vec<&'static str>,
    pub is_pair: bool,
    /// A pair pass in the initial configuration (reference positions, fixed neighbours).
    pub initial: bool,
    /// A pair pass whose terms read the kernel (W or its gradient): an SPH sum, which
    /// needs enough neighbours (`Scene::prepare` checks them).
    pub uses_kernel: bool,
}

/// The types a pair pass is monomorphised over: particle system, neighbour system, terms.
type PairTypes<A, B, P> = PhantomData<fn() -> (A, B, P)>;

pub struct PairPass<A, B, P> {
    pub a: usize,
    pub b: usize,
    mask: u64,
    _p: PairTypes<A, B, P>,
}

pub struct UpdatePass<A, U> {
    pub a: usize,
    _p: PhantomData<fn() -> (A, U)>,
}

fn mask_of(fields: &[FieldInfo], names: &[&str]) -> u64 {
    names
        .iter()
        .filter_map(|n| fields.iter().position(|f| f.name == *n))
        .fold(0, |m, i| m | (1u64 << i))
}

fn downcast<S: 'static, T: Real, const D: usize>(slot: &mut Slot<T, D>) -> &mut S {
    slot.system
        .as_any_mut()
        .downcast_mut::<S>()
        .expect("a handle points to a system of its own type")
}

impl<T, const D: usize, K, A, B, P> Pass<T, D, K> for PairPass<A, B, P>
where
    T: Real,
    K: Kernel,
    A: ParticleSystem<T, D>,
    B: ParticleSystem<T, D>,
    P: PairTerms<T, D, A, B>,
{
    fn run(&self, slots: &mut [Slot<T, D>], kernel: &KernelAt<K, T>) {
        let pa = downcast::<A, T, D>(&mut slots[self.a]).ptrs();
        let pb: B::Ptrs = if self.a == self.b {
            *(&pa as &dyn Any)
                .downcast_ref::<B::Ptrs>()
                .expect("same system, same type")
        } else {
            downcast::<B, T, D>(&mut slots[self.b]).ptrs()
        };
        let n = slots[self.a].system.len();
        let grid = &slots[self.b].grid;
        let list = P::INITIAL.then(|| {
            slots[self.a]
                .initial_neighbors(self.b)
                .expect("Scene::prepare builds the neighbours of every initial pass")
        });
        let mask = self.mask;
        let h = kernel.h;
        let tiny = kernel.h * T::of(1e-9);
        (0..n)
            .into_par_iter()
            .with_min_len(128)
            .for_each(|i| unsafe {
                let mut acc = A::acc_zero();
                let mut pair = |j: usize, r_ab: Vector<T, D>, r2: T| {
                    let r = r2.sqrt();
                    let w = if P::USES_W { kernel.w(r) } else { T::zero() };
                    let (dw, grad_w) = if P::USES_DW {
                        let dw = kernel.dw(r);
                        let g = if r > tiny {
                            r_ab * (dw / r)
                        } else {
                            Vector::zeros()
                        };
                        (dw, g)
                    } else {
                        (T::zero(), Vector::zeros())
                    };
                    let k = Pair {
                        r_ab,
                        r,
                        w,
                        dw,
                        grad_w,
                        h,
                    };
                    P::eval(&pa, i, &pb, j, &k, &mut acc);
                };
                match list {
                    Some(list) => {
                        let xi = A::reference(&pa, i);
                        for &j in list.neighbors(i) {
                            let r_ab = xi - B::reference(&pb, j as usize);
                            pair(j as usize, r_ab, r_ab.norm_squared());
                        }
                    }
                    None => grid.for_each_neighbor(&A::position(&pa, i), pair),
                }
                A::acc_add(&pa, i, &acc, mask);
            });
    }
    fn describe(&self, slots: &[Slot<T, D>]) -> String {
        format!(
            "pair {} <- {}: {}",
            slots[self.a].name,
            slots[self.b].name,
            P::names().join(", ")
        )
    }
    fn term_names(&self) -> Vec<&'static str> {
        P::names()
    }
    fn wgsl_module(&self, periodic: Option<&Periodic>) -> String {
        let (mut terms, mut functions) = (Vec::new(), Vec::new());
        P::wgsl(&mut terms, &mut functions);
        crate::wgsl::pair_module::<K>(
            D,
            A::FIELDS,
            B::FIELDS,
            self.a == self.b,
            P::INITIAL,
            &P::names(),
            &terms,
            &functions,
            &P::writes(),
            periodic,
        )
    }
    fn usage(&self) -> PassUsage {
        PassUsage {
            a: self.a,
            b: Some(self.b),
            reads_a: P::reads_a(),
            reads_b: P::reads_b(),
            writes: P::writes(),
            is_pair: true,
            initial: P::INITIAL,
            uses_kernel: P::USES_W || P::USES_DW,
        }
    }
    fn as_any(&self) -> &dyn Any {
        self
    }
}

impl<T, const D: usize, K, A, U> Pass<T, D, K> for UpdatePass<A, U>
where
    T: Real,
    K: Kernel,
    A: ParticleSystem<T, D>,
    U: UpdateTerms<T, D, A>,
{
    fn run(&self, slots: &mut [Slot<T, D>], _kernel: &KernelAt<K, T>) {
        let pa = downcast::<A, T, D>(&mut slots[self.a]).ptrs();
        let n = slots[self.a].system.len();
        (0..n)
            .into_par_iter()
            .with_min_len(crate::storage::MIN_CHUNK)
            .for_each(|i| unsafe { U::eval(&pa, i) });
    }
    fn describe(&self, slots: &[Slot<T, D>]) -> String {
        format!("update {}: {}", slots[self.a].name, U::names().join(", "))
    }
    fn term_names(&self) -> Vec<&'static str> {
        U::names()
    }
    fn wgsl_module(&self, _periodic: Option<&Periodic>) -> String {
        let (mut terms, mut functions) = (Vec::new(), Vec::new());
        U::wgsl(&mut terms, &mut functions);
        crate::wgsl::update_module(D, A::FIELDS, &U::names(), &terms, &functions)
    }
    fn usage(&self) -> PassUsage {
        PassUsage {
            a: self.a,
            b: None,
            reads_a: U::reads(),
            reads_b: vec![],
            writes: U::writes(),
            is_pair: false,
            initial: false,
            uses_kernel: false,
        }
    }
    fn as_any(&self) -> &dyn Any {
        self
    }
}

/// Wall time by phase of the time step, in seconds: the neighbour search, the passes
/// (pair interactions and updates), and the integration (stages, step size, watchdog).
#[derive(Clone, Copy, Debug, Default)]
pub struct PhaseTimes {
    pub neighbor_search: f64,
    pub interactions: f64,
    pub integration: f64,
}

impl PhaseTimes {
    pub fn total(&self) -> f64 {
        self.neighbor_search + self.interactions + self.integration
    }
}

pub struct Scene<T: Real, const D: usize, K: Kernel> {
    pub slots: Vec<Slot<T, D>>,
    pub passes: Vec<Box<dyn Pass<T, D, K>>>,
    /// Passes run once, before the first evaluation (quantities of the initial
    /// configuration, such as TLSPH's kernel correction).
    pub setup_passes: Vec<Box<dyn Pass<T, D, K>>>,
    pub kernel: KernelAt<K, T>,
    pub rhs_evaluations: u64,
    /// Where the CPU's time went (the GPU measures its own, see `gpu::DeviceScene::profile`).
    pub times: PhaseTimes,
    /// The periodic axes, if any (`Scene::set_periodic`).
    pub periodic: Option<Periodic>,
    /// The crawl guard: a run stops once its step size falls below this fraction of its
    /// first step (0 turns the guard off). See `DEFAULT_STEP_FLOOR`.
    pub step_floor: f64,
    /// Where the first non-finite value of the current step was born (see `rhs`).
    born: std::sync::Mutex<Option<Born>>,
    /// Per pass: (system, fields written, fields read of a, (b, fields read of b)).
    pass_fields: Vec<PassFields>,
    /// The forms of stored energy the methods define (`Scene::add_energy`).
    pub(crate) energy_forms: Vec<crate::energy::EnergyForm<T, D>>,
    prepared: bool,
}

/// The crawl guard's default floor, as a fraction of the first step. A weakly compressible
/// fluid keeps |v| below c0 / 10 (Monaghan 1994), so its CFL step dt = cfl h / (c0 + |v|)
/// stays within 10 % of the first one (a dam break's impact jets reach 0.15 c0); the fixed
/// limits (gravity, viscosity) bound every step alike, and structures and grains step at a
/// fixed rate. A step ten times smaller than the first means |v| near 9 c0: the run has
/// left its model and would only crawl towards the end (the dam break at CFL 3 does, at
/// 2 % of its first step).
pub const DEFAULT_STEP_FLOOR: f64 = 0.1;

struct PassFields {
    a: usize,
    writes: u64,
    reads_a: u64,
    b: Option<(usize, u64)>,
}

/// The first non-finite value of a step: system, field, particle and what wrote it.
#[derive(Clone, Debug)]
struct Born {
    system: usize,
    field: usize,
    particle: usize,
    origin: String,
}

impl<T: Real, const D: usize, K: Kernel> Scene<T, D, K> {
    /// A scene with kernel `K` at smoothing length `h`.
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
            kernel: KernelAt::new(h, D),
            rhs_evaluations: 0,
            times: PhaseTimes::default(),
            periodic: None,
            step_floor: DEFAULT_STEP_FLOOR,
            born: std::sync::Mutex::new(None),
            pass_fields: Vec::new(),
            energy_forms: Vec::new(),
            prepared: false,
        })
    }

    /// Makes the scene periodic along `axes` of the box `lo`..`hi`: particles leaving
    /// through a face re-enter through the opposite one, and interact across it. Every
    /// particle must start inside the box along those axes.
    pub fn set_periodic(&mut self, lo: [f64; D], hi: [f64; D], axes: &[usize]) -> Result<()> {
        let p = Periodic::new(&lo, &hi, axes, self.kernel.radius.f64())?;
        for s in &mut self.slots {
            s.grid.set_periodic(p.clone());
            s.grid_built = false;
        }
        self.periodic = Some(p).filter(|p| !p.is_empty());
        self.prepared = false;
        Ok(())
    }

    /// Wraps the moving systems' positions back into the periodic box (after a move).
    pub fn wrap_positions(&mut self) {
        let Some(p) = &self.periodic else { return };
        for s in &mut self.slots {
            if !s.moves() {
                continue;
            }
            let x = s
                .system
                .fields()
                .iter()
                .position(|f| f.role == Role::Position)
                .expect("a system has a position");
            if let FieldDataMut::Vector(x) = s.system.field_data_mut(x) {
                x.par_iter_mut()
                    .with_min_len(crate::storage::MIN_CHUNK)
                    .for_each(|x| p.wrap(x));
            }
        }
    }

    pub fn add<S: ParticleSystem<T, D>>(&mut self, name: &str, system: S) -> Handle<S> {
        let mut grid = CellGrid::new(self.kernel.radius);
        if let Some(p) = &self.periodic {
            grid.set_periodic(p.clone());
        }
        self.slots.push(Slot {
            name: name.to_string(),
            system: Box::new(system),
            grid,
            used: 0,
            cleared: 0,
            grid_built: false,
            searched: false,
            initial_neighbors: Vec::new(),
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
        Box::new(PairPass::<A, B, P> {
            a: a.index,
            b: b.index,
            mask: mask_of(A::FIELDS, &P::writes()),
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

    /// One WGSL module per pass, with the pass's description.
    pub fn wgsl_modules(&self) -> Vec<(String, String)> {
        self.passes
            .iter()
            .map(|p| {
                (
                    p.describe(&self.slots),
                    p.wgsl_module(self.periodic.as_ref()),
                )
            })
            .collect()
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

    /// Allocates what the terms use, checks that every pass reads only what it does not
    /// write, that initial data is given and finite. Called before the first evaluation.
    pub fn prepare(&mut self) -> Result<()> {
        if self.prepared {
            return Ok(());
        }
        for s in &mut self.slots {
            s.used = 0;
            s.cleared = 0;
            s.searched = false;
        }
        let setup = self.setup_passes.len();
        for (index, p) in self.setup_passes.iter().chain(&self.passes).enumerate() {
            let u = p.usage();
            let name_a = self.slots[u.a].name.clone();
            let fa = self.slots[u.a].system.fields();
            for f in u.writes.iter() {
                let i = fa.iter().position(|x| x.name == *f).unwrap();
                if index >= setup && (u.is_pair || fa[i].role == Role::Derivative) {
                    self.slots[u.a].cleared |= 1 << i;
                }
            }
            let reference = |fields: &[FieldInfo]| {
                fields
                    .iter()
                    .position(|f| f.role == Role::Reference)
                    .map_or(0, |i| 1u64 << i)
            };
            self.slots[u.a].used |= mask_of(fa, &u.reads_a) | mask_of(fa, &u.writes);
            if u.initial {
                self.slots[u.a].used |= reference(fa);
            }
            if let Some(b) = u.b {
                let fb = self.slots[b].system.fields();
                self.slots[b].used |= mask_of(fb, &u.reads_b);
                if u.initial {
                    self.slots[b].used |= reference(fb);
                } else {
                    self.slots[b].searched = true;
                }
                if u.is_pair {
                    let read_back: Vec<&str> = u
                        .writes
                        .iter()
                        .filter(|w| u.reads_a.contains(w) || (b == u.a && u.reads_b.contains(w)))
                        .copied()
                        .collect();
                    if !read_back.is_empty() {
                        return input(format!(
                            "{}: it reads {:?} of `{name_a}`, which the same pass accumulates; \
                             split the terms into two passes, or read the value in an update",
                            p.describe(&self.slots),
                            read_back
                        ));
                    }
                }
            }
        }
        for s in &mut self.slots {
            let fields = s.system.fields();
            let n = s.system.len();
            for (i, f) in fields.iter().enumerate() {
                // Position and velocity always move; a state field (and its derivative)
                // only where a term reads or writes one of them, so a grain's spin costs
                // nothing in a scene without friction.
                let moves = matches!(f.role, Role::Position | Role::Velocity);
                let state_used = f.role == Role::State
                    && crate::system::derivative_index(fields, i)
                        .is_some_and(|d| s.used & (1 << d) != 0);
                if !f.per_particle() || !(moves || state_used || s.used & (1 << i) != 0) {
                    continue;
                }
                if s.system.is_allocated(i) {
                    continue;
                }
                let given = s.system.field_data(i).len();
                if given != 0 {
                    return input(format!(
                        "field `{}` of system `{}` has {given} values for {n} particles",
                        f.name, s.name
                    ));
                }
                if (f.role == Role::State || f.is_given()) && s.used & (1 << i) != 0 {
                    return input(format!(
                        "field `{}` of system `{}` is used by the scene's terms but was not given: \
                         set it (one value per particle) before running",
                        f.name, s.name
                    ));
                }
                s.system.allocate(i);
            }
        }
        self.pass_fields = self
            .passes
            .iter()
            .map(|p| {
                let u = p.usage();
                let fa = self.slots[u.a].system.fields();
                PassFields {
                    a: u.a,
                    writes: mask_of(fa, &u.writes),
                    reads_a: mask_of(fa, &u.reads_a),
                    b: u.b
                        .map(|b| (b, mask_of(self.slots[b].system.fields(), &u.reads_b))),
                }
            })
            .collect();
        *self.born.lock().unwrap() = None;
        self.check_finite(0.0, 0)?;
        self.find_initial_neighbors();
        self.run_setup();
        self.check_finite(0.0, 0)?;
        self.check_neighbor_counts()?;
        if let Some(p) = &self.periodic {
            for s in &self.slots {
                for (i, x) in s.system.positions().iter().enumerate() {
                    let xs: Vec<f64> = x.iter().map(|v| v.f64()).collect();
                    if let Some(axis) = p.axis_outside(&xs) {
                        return input(format!(
                            "particle {i} of system `{}` at {xs:?} is outside the periodic box \
                             along axis {axis}: place every particle inside the box",
                            s.name
                        ));
                    }
                }
            }
        }
        self.prepared = true;
        Ok(())
    }

    /// Refuses a scene whose kernel support holds too few neighbours for an SPH sum: per
    /// moving system with a kernel pass over itself, the best-surrounded particle must see at least the
    /// count a square lattice gives at the kernel's smallest working h / dp
    /// (`kernel::lattice_requirement`). The best one, because surface particles see fewer.
    fn check_neighbor_counts(&self) -> Result<()> {
        let (need_h, need) = crate::kernel::lattice_requirement::<K>(D);
        for (a, slot) in self.slots.iter().enumerate() {
            if !slot.moves() || slot.system.is_empty() {
                continue;
            }
            let mut current: Vec<usize> = Vec::new();
            let mut initial: Vec<usize> = Vec::new();
            for p in self.passes.iter().chain(&self.setup_passes) {
                let u = p.usage();
                if let (true, true, Some(b)) = (u.a == a, u.uses_kernel, u.b) {
                    let list = if u.initial {
                        &mut initial
                    } else {
                        &mut current
                    };
                    if !list.contains(&b) {
                        list.push(b);
                    }
                }
            }
            // Only a system that sums over its own kind (a fluid, a solid): a wall that
            // sums over the fluid beside it sees half a neighbourhood at best.
            if !current.contains(&a) && !initial.contains(&a) {
                continue;
            }
            let x = slot.system.positions();
            let reference = slot.reference_positions();
            let best = (0..slot.system.len())
                .into_par_iter()
                .map(|i| {
                    let mut n = 0;
                    for &b in &current {
                        self.slots[b]
                            .grid
                            .for_each_neighbor(&x[i], |_, _, _| n += 1);
                    }
                    if reference.is_some() {
                        for &b in &initial {
                            n += slot
                                .initial_neighbors(b)
                                .map_or(0, |l| l.neighbors(i).len());
                        }
                    }
                    n
                })
                .max()
                .unwrap_or(0);
            if best < need {
                let kernel = K::NAME;
                return input(format!(
                    "system `{}`: the particle with the most neighbours has {best} within the kernel's support \
                     (radius {:.4e} = {} h, h = {:.4e}), but an SPH sum with {kernel} in {D}D needs at least {need} \
                     (a square lattice has them from h / dp = {need_h}): raise the smoothing length to at least \
                     {need_h} times the particle spacing",
                    slot.name,
                    self.kernel.radius.f64(),
                    K::SUPPORT,
                    self.kernel.h.f64()
                ));
            }
        }
        Ok(())
    }

    /// The fixed neighbours of every (a, b) that an initial-configuration pass visits, once
    /// per pair of systems (their reference positions are given: `prepare` checked them).
    fn find_initial_neighbors(&mut self) {
        for s in &mut self.slots {
            s.initial_neighbors.clear();
        }
        for p in self.setup_passes.iter().chain(&self.passes) {
            let u = p.usage();
            let Some(b) = u.b.filter(|_| u.initial) else {
                continue;
            };
            if self.slots[u.a].initial_neighbors(b).is_some() {
                continue;
            }
            fn reference<T: Real, const D: usize>(s: &Slot<T, D>) -> &[Vector<T, D>] {
                s.reference_positions()
                    .expect("a system of an initial pass has given reference positions")
            }
            let list = NeighborList::build(
                reference(&self.slots[u.a]),
                reference(&self.slots[b]),
                self.kernel.radius,
            );
            self.slots[u.a].initial_neighbors.push((b, list));
        }
    }

    /// Runs the setup passes, from zero in the fields their pair passes accumulate.
    fn run_setup(&mut self) {
        for p in &self.setup_passes {
            let u = p.usage();
            if u.is_pair {
                let fields = self.slots[u.a].system.fields();
                for w in &u.writes {
                    let i = fields.iter().position(|f| f.name == *w).unwrap();
                    self.slots[u.a].system.zero_field(i);
                }
            }
        }
        for s in &mut self.slots {
            if s.searched {
                s.grid.update(s.system.positions());
                s.grid_built = true;
            }
        }
        for p in &self.setup_passes {
            p.run(&mut self.slots, &self.kernel);
        }
    }

    /// One right-hand-side evaluation: neighbour search, then the passes in order.
    pub fn rhs(&mut self) -> Result<()> {
        self.prepare()?;
        let start = std::time::Instant::now();
        for s in self.slots.iter_mut().filter(|s| s.searched) {
            if s.moves() || !s.grid_built {
                let pos = s.system.positions();
                s.grid.update(pos);
                s.grid_built = true;
            }
        }
        for s in &mut self.slots {
            let fields = s.system.fields().len();
            for i in 0..fields {
                if s.cleared & (1 << i) != 0 {
                    s.system.zero_field(i);
                }
            }
        }
        let searched = std::time::Instant::now();
        for (i, p) in self.passes.iter().enumerate() {
            p.run(&mut self.slots, &self.kernel);
            self.note_non_finite(i);
        }
        self.times.neighbor_search += (searched - start).as_secs_f64();
        self.times.interactions += searched.elapsed().as_secs_f64();
        self.rhs_evaluations += 1;
        Ok(())
    }

    /// After pass `pass` of `rhs`: the first non-finite value it wrote, if it is the
    /// step's first. A value read already non-finite was born where the integrator wrote
    /// the state (every pass before was checked). Costs a scan of what the pass wrote.
    fn note_non_finite(&self, pass: usize) {
        let mut born = self.born.lock().unwrap();
        if born.is_some() {
            return;
        }
        let f = &self.pass_fields[pass];
        let first_bad = |slot: usize, mask: u64| {
            let s = &self.slots[slot].system;
            (0..s.fields().len())
                .filter(|&i| mask & (1 << i) != 0 && s.is_allocated(i))
                .find_map(|i| {
                    s.field_data(i)
                        .first_non_finite()
                        .map(|(p, _)| (slot, i, p))
                })
        };
        let Some((system, field, particle)) = first_bad(f.a, f.writes) else {
            return;
        };
        let read = first_bad(f.a, f.reads_a & !f.writes)
            .or_else(|| f.b.and_then(|(b, mask)| first_bad(b, mask)));
        *born = Some(match read {
            Some((system, field, particle)) => Born {
                system,
                field,
                particle,
                origin: "the time integration (finite at the step's start)".into(),
            },
            None => Born {
                system,
                field,
                particle,
                origin: format!("the pass `{}`", self.passes[pass].describe(&self.slots)),
            },
        });
    }

    /// The watchdog: the first non-finite value. Where a pass of the last step wrote one,
    /// the field, particle and pass it was born in; otherwise (the initial data, or a value
    /// the integrator made) the first by system, field in declaration order and particle.
    pub fn check_finite(&self, time: f64, step: u64) -> Result<()> {
        if let Some(b) = self.born.lock().unwrap().take() {
            let s = &self.slots[b.system];
            let data = s.system.field_data(b.field);
            let value = (0..data.components())
                .map(|c| data.get(b.particle, c).f64())
                .find(|v| !v.is_finite())
                .unwrap_or(f64::NAN);
            return Err(Error::NonFinite {
                system: s.name.clone(),
                field: s.system.fields()[b.field].name.to_string(),
                particle: b.particle,
                value,
                time,
                step,
                origin: Some(b.origin),
            });
        }
        for s in &self.slots {
            let fields = s.system.fields();
            let bad = (0..fields.len())
                .into_par_iter()
                .filter(|&i| fields[i].per_particle() && s.system.is_allocated(i))
                .find_first(|&i| s.system.field_data(i).first_non_finite().is_some());
            if let Some(i) = bad {
                let (particle, value) = s.system.field_data(i).first_non_finite().unwrap();
                return Err(Error::NonFinite {
                    system: s.name.clone(),
                    field: fields[i].name.to_string(),
                    particle,
                    value: value.f64(),
                    time,
                    step,
                    origin: Some(
                        if step == 0 {
                            "the initial data (or a set-up pass)"
                        } else {
                            "the time integration"
                        }
                        .into(),
                    ),
                });
            }
        }
        Ok(())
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
                        best[k] = Some((s.name.clone(), i, x));
                    }
                }
            }
        }
        let [fastest, accelerated] = best;
        (fastest, accelerated)
    }

    pub fn max_speed(&self) -> T {
        self.slots
            .iter()
            .map(|s| s.system.max_speed())
            .fold(T::zero(), |a, b| if b > a { b } else { a })
    }
}
