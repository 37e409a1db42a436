#![allow(unused_imports)] // (a macro that fails leaves its imports unused)
extern crate sph_runtime as sph;
use sph::pair;
use sph_methods::wcsph::WcsphFluid;

/// A derivative is being summed while the pairs run: it cannot be read there.
#[pair]
pub fn feedback(a: &mut WcsphFluid, b: &WcsphFluid, k: &Pair) {
    a.d_rho += b.m * a.d_rho * k.w;
}

fn main() {}
