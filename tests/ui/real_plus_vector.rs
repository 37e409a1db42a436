#![allow(unused_imports)] // (a macro that fails leaves its imports unused)
extern crate sph_runtime as sph;
use sph::update;
use sph_methods::wcsph::WcsphFluid;

/// A real and a vector cannot be added.
#[update]
pub fn mixed(a: &mut WcsphFluid) {
    a.d_v += a.p + a.g;
}

fn main() {}
