#![allow(unused_imports)] // (a macro that fails leaves its imports unused)
extern crate sph_runtime as sph;
use sph::update;
use sph_methods::wcsph::WcsphFluid;

/// A vector where a real is expected.
#[update]
pub fn pressure_is_a_vector(a: &mut WcsphFluid) {
    a.p = a.v;
}

fn main() {}
