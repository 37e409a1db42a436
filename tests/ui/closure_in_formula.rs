#![allow(unused_imports)] // (a macro that fails leaves its imports unused)
extern crate sph_runtime as sph;
use sph::update;
use sph_methods::wcsph::WcsphFluid;

/// No closures in a formula.
#[update]
pub fn closure(a: &mut WcsphFluid) {
    let f = |x| x * 2.0;
    a.p = f(a.p);
}

fn main() {}
