#![allow(unused_imports)] // (a macro that fails leaves its imports unused)
extern crate sph_runtime as sph;
use sph::pair;
use sph_methods::wcsph::WcsphFluid;

/// The pair has r_ab, r, v_ab, w, dw, grad_w and h.
#[pair]
pub fn distance(a: &mut WcsphFluid, b: &WcsphFluid, k: &Pair) {
    a.p += b.m * k.distance;
}

fn main() {}
