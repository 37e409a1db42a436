#![allow(unused_imports)] // (a macro that fails leaves its imports unused)
extern crate sph_runtime as sph;
use sph::pair;
use sph_methods::dem::DemParticles;

/// A per-contact field's rate is accumulated for the contact with the neighbour: `=`
/// would keep only the last pair's part.
#[pair]
pub fn spring(a: &mut DemParticles, b: &DemParticles, k: &Pair) {
    a.d_spring[b] = k.v_ab;
}

fn main() {}
