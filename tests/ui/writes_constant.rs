#![allow(unused_imports)] // (a macro that fails leaves its imports unused)
extern crate sph_runtime as sph;
use sph::update;
use sph_methods::wcsph::WcsphFluid;

/// A constant is given once and never written.
#[update]
pub fn grow(a: &mut WcsphFluid) {
    a.m += 1.0;
}

fn main() {}
