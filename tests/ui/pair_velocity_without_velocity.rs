#![allow(unused_imports)] // (a macro that fails leaves its imports unused)
extern crate sph_runtime as sph;
use sph::pair;
use sph_methods::dem::{DemParticles, DemWall};

/// `k.v_ab` needs a field `v` on both sides; a DEM wall has none.
#[pair]
pub fn sliding(a: &mut DemParticles, b: &DemWall, k: &Pair) {
    a.d_v += b.half * k.v_ab;
}

fn main() {}
