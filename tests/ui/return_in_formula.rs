#![allow(unused_imports)] // (a macro that fails leaves its imports unused)
extern crate sph_runtime as sph;
use sph::update;
use sph_methods::wcsph::WcsphFluid;

/// `return` is not part of a formula.
#[update]
pub fn early(a: &mut WcsphFluid) {
    if a.rho < a.rho0 {
        return;
    }
    a.p = a.rho;
}

fn main() {}
