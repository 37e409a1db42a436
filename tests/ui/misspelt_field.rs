#![allow(unused_imports)] // (a macro that fails leaves its imports unused)
extern crate sph_runtime as sph;
use sph::update;
use sph_methods::wcsph::WcsphFluid;

/// A misspelt field: the compiler suggests the right one.
#[update]
pub fn eos(a: &mut WcsphFluid) {
    a.p = a.c0 * a.c0 * (a.rhoo - a.rho0);
}

fn main() {}
