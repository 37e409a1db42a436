#![allow(unused_imports)] // (a macro that fails leaves its imports unused)
extern crate sph_runtime as sph;
use sph::pair;
use sph_methods::wcsph::WcsphFluid;

/// A pair term may not write the neighbour b.
#[pair]
pub fn push_back(a: &mut WcsphFluid, b: &WcsphFluid, k: &Pair) {
    b.d_rho += a.m * dot(k.v_ab, k.grad_w);
}

fn main() {}
