#![allow(unused_imports)] // (a macro that fails leaves its imports unused)
extern crate sph_runtime as sph;
use sph::update;
use sph_methods::tlsph::TlsphSolid;

/// A matrix entry is `m[(row, column)]`.
#[update]
pub fn shear(a: &mut TlsphSolid) {
    a.p = a.stress[0][1];
}

fn main() {}
