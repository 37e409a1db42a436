#![allow(unused_imports)] // (a macro that fails leaves its imports unused)
extern crate sph_runtime as sph;
use sph::pair;
use sph_methods::wcsph::WcsphFluid;

/// A pair term names particle systems, not any type.
#[pair]
pub fn with_a_string(a: &mut WcsphFluid, b: &String, k: &Pair) {
    a.d_rho += k.w;
}

fn main() {}
