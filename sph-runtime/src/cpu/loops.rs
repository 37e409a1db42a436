//! The CPU's loops: a pair pass sums its terms over each particle's neighbours in
//! parallel (rayon), each particle writing only its own slots, so the result does not
//! depend on the thread count; an update pass maps over the particles.

use crate::kernel::{KernelAt, KernelVisitor};
use crate::neighbors::NeighborSearch;
use crate::scene::{
    downcast, pair_smoothing, PairPass, PairTerms, Scene, Slot, StepLimitOf, UpdatePass,
    UpdateTerms,
};
use crate::system::{FieldData, FieldDataMut, Pair, ParticleSystem, Role, Step, StepLimitTerm};
use crate::{Kernel, Real, Result, Vector};
use rayon::prelude::*;
use std::any::Any;
use std::mem::MaybeUninit;

/// How the CPU runs a pass over the scene's systems.
pub trait CpuPass<T: Real, const D: usize, K: Kernel> {
    fn run(&self, slots: &mut [Slot<T, D>]);
}

impl<T, const D: usize, K, A, B, P> CpuPass<T, D, K> for PairPass<A, B, P>
where
    T: Real,
    K: Kernel,
    A: ParticleSystem<T, D>,
    B: ParticleSystem<T, D>,
    P: PairTerms<T, D, A, B>,
{
    fn run(&self, slots: &mut [Slot<T, D>]) {
        // With the kernel and h of the system with the larger support (`scene::smoothing`),
        // the loop monomorphised for that kernel.
        struct Loop<'a, P, T: Real, const D: usize>(&'a P, &'a mut [Slot<T, D>], f64);
        impl<A, B, P, T, const D: usize> KernelVisitor for Loop<'_, PairPass<A, B, P>, T, D>
        where
            T: Real,
            A: ParticleSystem<T, D>,
            B: ParticleSystem<T, D>,
            P: PairTerms<T, D, A, B>,
        {
            type Output = ();
            fn visit<M: Kernel>(self) {
                pair_loop(self.0, self.1, KernelAt::<M, T>::new(self.2, D));
            }
        }
        let (member, h) = pair_smoothing::<K, T, D>(slots, self.a, self.b);
        K::visit(member, Loop(self, slots, h));
    }
}

/// The neighbours a pair loop gathers before it evaluates their terms.
const BATCH: usize = crate::system::PAIR_BATCH;

/// The storage of a `Batch`, as locals of the caller.
macro_rules! batch {
    ($b:ident) => {
        let mut js = [const { MaybeUninit::uninit() }; BATCH];
        let mut rs = [[const { MaybeUninit::uninit() }; BATCH]; D];
        let mut contrib = MaybeUninit::uninit();
        let mut stage = MaybeUninit::uninit();
        let mut $b = Batch::<T, D, A, B> {
            js: &mut js,
            rs: &mut rs,
            contrib: &mut contrib,
            stage: &mut stage,
        };
    };
}

/// What one particle's sum over its neighbours reads: the pass, its kernel and views.
struct PairLoop<'a, T: Real, const D: usize, M, A: ParticleSystem<T, D>, B: ParticleSystem<T, D>> {
    kernel: KernelAt<M, T>,
    tiny: T,
    radius2: T,
    pa: A::Ptrs,
    pb: B::Ptrs,
    grid: &'a crate::neighbors::CellGrid<T, D>,
    list: Option<&'a crate::neighbors::NeighborList>,
    rows: bool,
    /// The particles' points where the terms take them elsewhere (`k: &PairAt<field>`).
    at: Option<&'a [Vector<T, D>]>,
}

impl<T: Real, const D: usize, M, A: ParticleSystem<T, D>, B: ParticleSystem<T, D>>
    PairLoop<'_, T, D, M, A, B>
{
    /// Where particle `i`'s neighbours are sought and its geometry taken from.
    #[inline(always)]
    unsafe fn point(&self, i: usize) -> Vector<T, D> {
        match self.at {
            Some(x) => *x.get_unchecked(i),
            None => A::position(&self.pa, i),
        }
    }
}

/// A pair pass's loop with kernel `kernel`.
fn pair_loop<T, const D: usize, M, A, B, P>(
    pass: &PairPass<A, B, P>,
    slots: &mut [Slot<T, D>],
    kernel: KernelAt<M, T>,
) where
    T: Real,
    M: Kernel,
    A: ParticleSystem<T, D>,
    B: ParticleSystem<T, D>,
    P: PairTerms<T, D, A, B>,
{
    let pa = downcast::<A, T, D>(&mut slots[pass.a]).ptrs();
    let pb: B::Ptrs = if pass.a == pass.b {
        *(&pa as &dyn Any)
            .downcast_ref::<B::Ptrs>()
            .expect("same system, same type")
    } else {
        downcast::<B, T, D>(&mut slots[pass.b]).ptrs()
    };
    let n = slots[pass.a].system.len();
    let at = P::AT.map(|name| {
        let s = &slots[pass.a].system;
        let f = A::FIELDS.iter().position(|f| f.name == name);
        match f.map(|f| s.field_data(f)) {
            Some(FieldData::Vector(x)) => x,
            _ => panic!("`{name}`, where a pair term takes its geometry, is no allocated vector field of `{}`", A::TYPE_NAME),
        }
    });
    let grid = &slots[pass.b].grid;
    let list = P::INITIAL.then(|| {
        slots[pass.a]
            .initial_neighbors(pass.b)
            .expect("Scene::prepare builds the neighbours of every initial pass")
    });
    let c = PairLoop::<T, D, M, A, B> {
        radius2: kernel.radius * kernel.radius,
        tiny: kernel.h * T::of(1e-9),
        kernel,
        pa,
        pb,
        grid,
        list,
        rows: grid.has_rows(),
        at,
    };
    let wide = wide_lanes();
    (0..n)
        .into_par_iter()
        .with_min_len(128)
        .for_each(|i| unsafe {
            #[cfg(target_arch = "x86_64")]
            if wide {
                return particle_avx2::<T, D, M, A, B, P>(&c, i);
            }
            let _ = wide;
            particle::<T, D, M, A, B, P>(&c, i)
        });
}

/// Whether the pair loop runs its AVX2 compilation: where the CPU has AVX2 and FMA (the
/// build targets the baseline x86-64, so the wider code is chosen at run time), unless
/// `SPH_PAIR_LANES=narrow` asks for the baseline one. Both
/// compilations do the same arithmetic in the same order (no contraction into fused
/// multiply-adds), so the choice does not change a result, only the speed.
fn wide_lanes() -> bool {
    static WIDE: std::sync::OnceLock<bool> = std::sync::OnceLock::new();
    *WIDE.get_or_init(|| {
        let has = {
            #[cfg(target_arch = "x86_64")]
            {
                std::arch::is_x86_feature_detected!("avx2")
                    && std::arch::is_x86_feature_detected!("fma")
            }
            #[cfg(not(target_arch = "x86_64"))]
            {
                false
            }
        };
        match std::env::var("SPH_PAIR_LANES").as_deref() {
            Ok("narrow") => false,
            _ => has,
        }
    })
}

/// `particle` compiled for AVX2: in f32 the batch loop's pairs run eight at a time.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,fma")]
unsafe fn particle_avx2<T, const D: usize, M, A, B, P>(c: &PairLoop<'_, T, D, M, A, B>, i: usize)
where
    T: Real,
    M: Kernel,
    A: ParticleSystem<T, D>,
    B: ParticleSystem<T, D>,
    P: PairTerms<T, D, A, B>,
{
    particle::<T, D, M, A, B, P>(c, i)
}

/// Particle `i`'s sums over its neighbours: the neighbours within the support gathered
/// into a batch without a branch (whether a candidate is in is a coin toss the predictor
/// loses), then each batch's pairs evaluated in a loop of their own, every pair's
/// contributions into a slot of its own, so that the compiler runs several pairs in the
/// lanes of one instruction; the contributions are then summed in the pairs' order, so
/// the result does not depend on the lanes' width.
#[inline(always)]
unsafe fn particle<T, const D: usize, M, A, B, P>(c: &PairLoop<'_, T, D, M, A, B>, i: usize)
where
    T: Real,
    M: Kernel,
    A: ParticleSystem<T, D>,
    B: ParticleSystem<T, D>,
    P: PairTerms<T, D, A, B>,
{
    let mut acc = A::acc_zero();
    batch!(b);
    let mut m = 0usize;
    match c.list {
        Some(list) => {
            let xi = A::reference(&c.pa, i);
            for &j in list.neighbors(i) {
                b.set(m, j, xi - B::reference(&c.pb, j as usize));
                m += 1;
                if m == BATCH {
                    b.eval::<M, P>(c, i, m, &mut acc);
                    m = 0;
                }
            }
        }
        // The candidates' runs of cells, in the grid's order: the same pairs in the same
        // order as the grid's own loop.
        None if c.rows => {
            let xi = c.point(i);
            let (xs, order) = (c.grid.sorted_positions(), c.grid.order());
            for &(start, end) in c.grid.rows(&xi).runs() {
                for s in start as usize..end as usize {
                    let r_ab = xi - *xs.get_unchecked(s);
                    b.set(m, *order.get_unchecked(s), r_ab);
                    m += (r_ab.norm_squared() < c.radius2) as usize;
                    if m == BATCH {
                        b.eval::<M, P>(c, i, m, &mut acc);
                        m = 0;
                    }
                }
            }
        }
        // (A batch of its own: the closure takes its address, and a batch whose address
        // escapes could alias the fields the terms read, which stops the vectoriser.)
        None => {
            batch!(b);
            let mut m = 0usize;
            c.grid
                .for_each_neighbor_within(&c.point(i), c.radius2, |j, r_ab, _| {
                    b.set(m, j as u32, r_ab);
                    m += 1;
                    if m == BATCH {
                        b.eval::<M, P>(c, i, m, &mut acc);
                        m = 0;
                    }
                });
            b.eval::<M, P>(c, i, m, &mut acc);
        }
    }
    if m > 0 {
        b.eval::<M, P>(c, i, m, &mut acc);
    }
    A::acc_add(&c.pa, i, &acc, P::WRITES_MASK);
}

/// A batch of one particle's neighbours: each one's index and `x_a - x_b`, and the slots
/// of their contributions. Left uninitialised: a slot is read only after it is written.
/// Three arrays of their own (not one struct): accesses to one object at different
/// strides keep the vectoriser's dependence analysis from proving the loop safe.
struct Batch<'x, T: Real, const D: usize, A: ParticleSystem<T, D>, B: ParticleSystem<T, D>> {
    js: &'x mut [MaybeUninit<u32>; BATCH],
    /// `x_a - x_b` a component per array: the loop over pairs loads reals, never small
    /// vectors (a vector-typed load in a loop keeps the vectoriser out).
    rs: &'x mut [[MaybeUninit<T>; BATCH]; D],
    contrib: &'x mut MaybeUninit<A::AccBatch>,
    /// The neighbours' fields the terms read, copied in the pairs' order.
    stage: &'x mut MaybeUninit<B::Stage>,
}

impl<T: Real, const D: usize, A: ParticleSystem<T, D>, B: ParticleSystem<T, D>>
    Batch<'_, T, D, A, B>
{
    /// Writes slot `m` (`m < BATCH`).
    #[inline(always)]
    unsafe fn set(&mut self, m: usize, j: u32, r_ab: Vector<T, D>) {
        self.js.get_unchecked_mut(m).write(j);
        for d in 0..D {
            self.rs
                .get_unchecked_mut(d)
                .get_unchecked_mut(m)
                .write(r_ab[d]);
        }
    }

    /// The first `m` slots' pairs into `acc` (`eval_batch`).
    #[inline(always)]
    unsafe fn eval<M, P>(
        &mut self,
        c: &PairLoop<'_, T, D, M, A, B>,
        i: usize,
        m: usize,
        acc: &mut A::Acc,
    ) where
        M: Kernel,
        P: PairTerms<T, D, A, B>,
    {
        eval_batch::<T, D, M, A, B, P>(c, i, m, self.js, self.rs, self.contrib, self.stage, acc);
    }
}

/// A batch's pairs, each into its own contribution slot (a loop without a dependence from
/// one pair to the next, which the compiler vectorises once the neighbours' fields are
/// staged), then their sum into `acc` in the pairs' order.
#[inline(always)]
#[allow(clippy::too_many_arguments)]
unsafe fn eval_batch<T, const D: usize, M, A, B, P>(
    c: &PairLoop<'_, T, D, M, A, B>,
    i: usize,
    m: usize,
    js: &[MaybeUninit<u32>; BATCH],
    rs: &[[MaybeUninit<T>; BATCH]; D],
    contrib: &mut MaybeUninit<A::AccBatch>,
    stage: &mut MaybeUninit<B::Stage>,
    acc: &mut A::Acc,
) where
    T: Real,
    M: Kernel,
    A: ParticleSystem<T, D>,
    B: ParticleSystem<T, D>,
    P: PairTerms<T, D, A, B>,
{
    let out = contrib.as_mut_ptr();
    // The views and the kernel as locals: loop-invariant values, not loads from `c`
    // inside the loop, so the vectoriser sees each field's base pointer as fixed.
    let (kernel, tiny, pa) = (c.kernel, c.tiny, c.pa);
    // The neighbours' fields copied to consecutive slots (`ParticleSystem::stage`): with
    // them the loop vectorises, and in f32 (eight lanes) that pays for the copy twice
    // over; in f64 (four lanes, slow vector divisions and roots) it did not, measured, so
    // f64 reads the fields where they are.
    let staged = std::mem::size_of::<T>() == 4;
    let pb = if staged {
        let stage = stage.as_mut_ptr();
        B::stage(&c.pb, stage, js.as_ptr().cast(), m, P::READS_B_MASK);
        B::staged(&c.pb, stage)
    } else {
        c.pb
    };
    for k in 0..m {
        let r_ab =
            Vector::<T, D>::from_fn(|d, _| rs.get_unchecked(d).get_unchecked(k).assume_init());
        let j = if staged {
            k
        } else {
            js.get_unchecked(k).assume_init() as usize
        };
        let mut one = A::acc_zero();
        eval_pair::<T, D, M, A, B, P>(
            &kernel,
            tiny,
            &pa,
            i,
            &pb,
            j,
            r_ab,
            r_ab.norm_squared(),
            &mut one,
        );
        A::acc_store(out, k, &one, P::WRITES_MASK);
    }
    A::acc_merge(acc, out, m, P::WRITES_MASK);
}

/// One pair of a pass: the kernel at its distance, then the fused terms. Always inlined,
/// so that the terms' loads and arithmetic of particle a move out of the neighbour loop.
#[inline(always)]
#[allow(clippy::too_many_arguments)]
unsafe fn eval_pair<T, const D: usize, M, A, B, P>(
    kernel: &KernelAt<M, T>,
    tiny: T,
    pa: &A::Ptrs,
    i: usize,
    pb: &B::Ptrs,
    j: usize,
    r_ab: Vector<T, D>,
    r2: T,
    acc: &mut A::Acc,
) where
    T: Real,
    M: Kernel,
    A: ParticleSystem<T, D>,
    B: ParticleSystem<T, D>,
    P: PairTerms<T, D, A, B>,
{
    let r = r2.sqrt();
    let w = if P::USES_W { kernel.w(r) } else { T::zero() };
    let (dw, grad_w) = if P::USES_DW {
        let dw = kernel.dw(r);
        let g = if r > tiny {
            r_ab * kernel.dw_over_r(r)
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
        h: kernel.h,
    };
    P::eval(pa, i, pb, j, &k, acc);
}

impl<T, const D: usize, K, A, U> CpuPass<T, D, K> for UpdatePass<A, U>
where
    T: Real,
    K: Kernel,
    A: ParticleSystem<T, D>,
    U: UpdateTerms<T, D, A>,
{
    fn run(&self, slots: &mut [Slot<T, D>]) {
        let pa = downcast::<A, T, D>(&mut slots[self.a]).ptrs();
        let n = slots[self.a].system.len();
        (0..n)
            .into_par_iter()
            .with_min_len(crate::storage::MIN_CHUNK)
            .for_each(|i| unsafe { U::eval(&pa, i) });
    }
}

/// How the CPU reduces a step limit over its system's particles.
pub trait CpuStepLimit<T: Real, const D: usize> {
    fn least(&self, slots: &mut [Slot<T, D>], k: &Step<T>) -> T;
}

impl<T, const D: usize, A, L> CpuStepLimit<T, D> for StepLimitOf<A, L>
where
    T: Real,
    A: ParticleSystem<T, D>,
    L: StepLimitTerm<T, D, A>,
{
    /// The least is exact, so it does not depend on how rayon splits the particles.
    fn least(&self, slots: &mut [Slot<T, D>], k: &Step<T>) -> T {
        let pa = downcast::<A, T, D>(&mut slots[self.a]).ptrs();
        let n = slots[self.a].system.len();
        (0..n)
            .into_par_iter()
            .with_min_len(crate::storage::MIN_CHUNK)
            .map(|i| unsafe { L::eval(&pa, i, k) })
            .reduce(|| T::of(f64::INFINITY), crate::scene::least)
    }
}

impl<T: Real, const D: usize, K: Kernel> Scene<T, D, K> {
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
        let searched = std::time::Instant::now();
        for s in &mut self.slots {
            let fields = s.system.fields().len();
            for i in 0..fields {
                if s.cleared & (1 << i) != 0 {
                    s.system.zero_field(i);
                }
            }
        }
        let cleared = std::time::Instant::now();
        self.pass_seconds.resize(self.passes.len(), 0.0);
        let mut pass_start = cleared;
        for (i, p) in self.passes.iter().enumerate() {
            p.run(&mut self.slots);
            self.note_non_finite(i);
            let now = std::time::Instant::now();
            self.pass_seconds[i] += (now - pass_start).as_secs_f64();
            pass_start = now;
        }
        self.times.neighbor_search += (searched - start).as_secs_f64();
        self.times.clearing += (cleared - searched).as_secs_f64();
        self.times.interactions += (pass_start - cleared).as_secs_f64();
        self.rhs_evaluations += 1;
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
}
