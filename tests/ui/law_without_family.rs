#![allow(unused_imports)] // (a macro that fails leaves its imports unused)
extern crate sph_runtime as sph;
use sph::pair;
use sph_methods::dem::DemParticles;

/// A pair term's generics are laws, each bound by the family it calls.
#[pair]
pub fn spring<L>(a: &mut DemParticles, b: &DemParticles, k: &Pair) {
    a.d_v += L(k.r) * k.r_ab;
}

fn main() {}
