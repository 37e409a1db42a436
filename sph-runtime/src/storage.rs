//! Struct-of-arrays helpers the generated systems call: allocation on demand and the
//! element-wise loops of the integrators, parallel over particles.

use crate::dsl::Zero;
use crate::Real;
use rayon::prelude::*;
use std::ops::{AddAssign, Mul};

/// Minimum particles per rayon task: below this the loops are memory bound and splitting
/// costs more than it gains.
pub const MIN_CHUNK: usize = 1024;

/// Gives a field its storage, zeroed, if it has none yet.
pub fn allocate<X: Zero + Clone>(v: &mut Vec<X>, n: usize) {
    if v.len() != n {
        v.clear();
        v.resize(n, X::zero());
    }
}

pub fn fill_zero<X: Zero + Clone + Send>(v: &mut [X]) {
    v.par_iter_mut()
        .with_min_len(MIN_CHUNK)
        .for_each(|x| *x = X::zero());
}

/// The index that stands for a new particle in `gather`'s order: its values start at zero.
pub const NEW: u32 = u32::MAX;

/// Slot `s` of `v` takes what slot `order[s]` held (zero where `order[s]` is `NEW`), so `v`
/// gets `order.len()` slots: a permutation reorders, a shorter list removes, `NEW` adds. A
/// field of another length than the system's `n` particles (unallocated) is left as it
/// is, and so is every field of an empty system unless `keep` (the plan allocates it).
pub fn gather<X: Zero + Copy + Send + Sync>(v: &mut Vec<X>, order: &[u32], n: usize, keep: bool) {
    if v.len() != n || (n == 0 && !keep) {
        return;
    }
    let from: &[X] = v;
    let gathered: Vec<X> = order
        .par_iter()
        .with_min_len(MIN_CHUNK)
        .map(|&i| {
            if i == NEW {
                X::zero()
            } else {
                from[i as usize]
            }
        })
        .collect();
    *v = gathered;
}

/// The inverse of a permutation: `inverse(order)[order[s]] == s`.
pub fn inverse(order: &[u32]) -> Vec<u32> {
    let mut out = vec![0u32; order.len()];
    for (s, &i) in order.iter().enumerate() {
        out[i as usize] = s as u32;
    }
    out
}

/// `y += dt * dy`.
pub fn axpy<T: Real, X>(y: &mut [X], dy: &[X], dt: T)
where
    X: Copy + Send + Sync + AddAssign + Mul<T, Output = X>,
{
    if dy.len() != y.len() {
        return; // a field no term of the scene writes: its derivative is unallocated
    }
    y.par_iter_mut()
        .zip(dy.par_iter())
        .with_min_len(MIN_CHUNK)
        .for_each(|(y, &d)| *y += d * dt);
}

/// One stage of a low-storage (2N) Runge-Kutta scheme: `k = a k + dt f; y += b k`.
pub fn lsrk_stage<T: Real, X>(y: &mut [X], k: &mut Vec<X>, f: &[X], a: T, b: T, dt: T)
where
    X: Copy + Send + Sync + Zero + AddAssign + Mul<T, Output = X>,
{
    if f.len() != y.len() {
        return;
    }
    allocate(k, y.len());
    y.par_iter_mut()
        .zip(k.par_iter_mut())
        .zip(f.par_iter())
        .with_min_len(MIN_CHUNK)
        .for_each(|((y, k), &f)| {
            let mut kn = *k * a;
            kn += f * dt;
            *k = kn;
            *y += kn * b;
        });
}

/// The largest Euclidean norm (for the CFL condition).
pub fn max_norm<T: Real, const D: usize>(v: &[crate::Vector<T, D>]) -> T {
    v.par_iter()
        .with_min_len(MIN_CHUNK)
        .map(|x| x.norm())
        .reduce(|| T::zero(), |a, b| if b > a { b } else { a })
}
