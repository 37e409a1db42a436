//! The CPU's loops: a pair pass sums its terms over each particle's neighbours in
//! parallel (rayon), each particle writing only its own slots, so the result does not
//! depend on the thread count; an update pass maps over the particles.

use crate::kernel::{KernelAt, KernelVisitor};
use crate::neighbors::NeighborSearch;
use crate::scene::{
    downcast, pair_smoothing, PairPass, PairTerms, Scene, Slot, StepLimitOf, UpdatePass,
    UpdateTerms,
};
use crate::system::{FieldDataMut, Pair, ParticleSystem, Role, Step, StepLimitTerm};
use crate::{Kernel, Real, Result, Vector};
use rayon::prelude::*;
use std::any::Any;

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
const BATCH: usize = 64;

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
    let radius2 = kernel.radius * kernel.radius;
    let pa = downcast::<A, T, D>(&mut slots[pass.a]).ptrs();
    let pb: B::Ptrs = if pass.a == pass.b {
        *(&pa as &dyn Any)
            .downcast_ref::<B::Ptrs>()
            .expect("same system, same type")
    } else {
        downcast::<B, T, D>(&mut slots[pass.b]).ptrs()
    };
    let n = slots[pass.a].system.len();
    let grid = &slots[pass.b].grid;
    let list = P::INITIAL.then(|| {
        slots[pass.a]
            .initial_neighbors(pass.b)
            .expect("Scene::prepare builds the neighbours of every initial pass")
    });
    let mask = pass.mask;
    let rows = grid.has_rows();
    let tiny = kernel.h * T::of(1e-9);
    (0..n)
        .into_par_iter()
        .with_min_len(128)
        .for_each(|i| unsafe {
            let mut acc = A::acc_zero();
            let pair = |j: usize, r_ab: Vector<T, D>, r2: T, acc: &mut A::Acc| {
                eval_pair::<T, D, M, A, B, P>(&kernel, tiny, &pa, i, &pb, j, r_ab, r2, acc)
            };
            match list {
                Some(list) => {
                    let xi = A::reference(&pa, i);
                    for &j in list.neighbors(i) {
                        let r_ab = xi - B::reference(&pb, j as usize);
                        pair(j as usize, r_ab, r_ab.norm_squared(), &mut acc);
                    }
                }
                // The candidates' runs of cells in this loop, so that the terms inline
                // into it; those within the support gathered without a branch (whether a
                // candidate is in is a coin toss the predictor loses), then the terms over
                // them: the same pairs in the same order as the grid's own loop.
                None if rows => {
                    let xi = A::position(&pa, i);
                    let (xs, order) = (grid.sorted_positions(), grid.order());
                    let mut slots = [0u32; BATCH];
                    let mut m = 0usize;
                    let eval = |slots: &[u32], acc: &mut A::Acc| {
                        for &s in slots {
                            let r_ab = xi - *xs.get_unchecked(s as usize);
                            let j = *order.get_unchecked(s as usize) as usize;
                            pair(j, r_ab, r_ab.norm_squared(), acc);
                        }
                    };
                    for &(start, end) in grid.rows(&xi).runs() {
                        for s in start..end {
                            let r_ab = xi - *xs.get_unchecked(s as usize);
                            *slots.get_unchecked_mut(m) = s;
                            m += (r_ab.norm_squared() < radius2) as usize;
                            if m == BATCH {
                                eval(&slots, &mut acc);
                                m = 0;
                            }
                        }
                    }
                    eval(&slots[..m], &mut acc);
                }
                None => grid.for_each_neighbor_within(&A::position(&pa, i), radius2, |j, r, r2| {
                    pair(j, r, r2, &mut acc)
                }),
            }
            A::acc_add(&pa, i, &acc, mask);
        });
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
