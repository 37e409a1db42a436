#![allow(unused_imports)] // (a macro that fails leaves its imports unused)
extern crate sph_runtime as sph;
use sph::update;
use sph_methods::wcsph::WcsphFluid;

/// No references in a formula.
#[update]
pub fn reference(a: &mut WcsphFluid) {
    let r = &a.rho;
    a.p = 2.0 * r;
}

fn main() {}
