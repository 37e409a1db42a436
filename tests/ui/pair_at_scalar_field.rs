#![allow(unused_imports)] // (a macro that fails leaves its imports unused)
extern crate sph_runtime as sph;
use sph::pair;
use sph_methods::wcsph::WcsphFluid;

/// A pair geometry taken at a point must name a vector field: `p` is a scalar.
#[pair]
pub fn sums_at(a: &mut WcsphFluid, b: &WcsphFluid, k: &PairAt<p>) {
    a.j_w += k.w;
}

fn main() {}
