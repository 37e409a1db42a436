#![allow(unused_imports)] // (a macro that fails leaves its imports unused)
extern crate sph_runtime as sph;
use sph::update;
use sph_methods::wcsph::WcsphFluid;

/// The runtime loops over particles and neighbours, not the formula.
#[update]
pub fn looping(a: &mut WcsphFluid) {
    for _ in 0..3 {
        a.p += 1.0;
    }
}

fn main() {}
