#![allow(unused_imports)] // (a macro that fails leaves its imports unused)
extern crate sph_runtime as sph;
use sph::update;
use sph_methods::wcsph::WcsphFluid;

/// A parameter is one value for the whole system, set by the scene.
#[update]
pub fn stiffen(a: &mut WcsphFluid) {
    a.c0 = 2.0 * a.c0;
}

fn main() {}
