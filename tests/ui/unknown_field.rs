#![allow(unused_imports)] // (a macro that fails leaves its imports unused)
extern crate sph_runtime as sph;
use sph::update;
use sph_methods::wcsph::WcsphFluid;

/// A field the system does not have.
#[update]
pub fn temperature(a: &mut WcsphFluid) {
    a.p += a.temperature;
}

fn main() {}
