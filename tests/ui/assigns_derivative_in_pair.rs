#![allow(unused_imports)] // (a macro that fails leaves its imports unused)
extern crate sph_runtime as sph;
use sph::pair;
use sph_methods::wcsph::WcsphFluid;

/// A pair term accumulates: `=` on a derivative would keep only the last neighbour.
#[pair]
pub fn continuity(a: &mut WcsphFluid, b: &WcsphFluid, k: &Pair) {
    a.d_rho = b.m * dot(k.v_ab, k.grad_w);
}

fn main() {}
