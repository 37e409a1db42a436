#![allow(unused_imports)] // (a macro that fails leaves its imports unused)
extern crate sph_runtime as sph;
use sph::update;
use sph_methods::wcsph::WcsphFluid;

/// Only the maths library and #[sph::function]s can be called.
#[update]
pub fn eos(a: &mut WcsphFluid) {
    a.p = cbrt(a.rho);
}

fn main() {}
