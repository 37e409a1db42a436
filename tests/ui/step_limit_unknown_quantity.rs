#![allow(unused_imports)] // (a macro that fails leaves its imports unused)
extern crate sph_runtime as sph;
use sph::step_limit;
use sph_methods::wcsph::WcsphFluid;

/// The step knows `h` and `cfl`, not the pair's quantities.
#[step_limit]
pub fn acoustic(a: &WcsphFluid, k: &Step) -> Real {
    k.cfl * k.r / a.c0
}

fn main() {}
