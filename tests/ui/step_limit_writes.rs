#![allow(unused_imports)] // (a macro that fails leaves its imports unused)
extern crate sph_runtime as sph;
use sph::step_limit;
use sph_methods::wcsph::WcsphFluid;

/// A step limit reads its particle and gives the bound; it writes nothing.
#[step_limit]
pub fn capped(a: &WcsphFluid, k: &Step) -> Real {
    a.p = 0.0;
    k.cfl * k.h / a.c0
}

fn main() {}
