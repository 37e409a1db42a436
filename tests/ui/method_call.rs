#![allow(unused_imports)] // (a macro that fails leaves its imports unused)
extern crate sph_runtime as sph;
use sph::update;
use sph_methods::wcsph::WcsphFluid;

/// Method calls are not part of the DSL: the maths library is written as functions.
#[update]
pub fn method(a: &mut WcsphFluid) {
    a.p = a.rho.sqrt();
}

fn main() {}
