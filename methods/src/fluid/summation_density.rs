use crate::boundary::WallBoundary;
use crate::edac::EdacFluid;
use crate::wcsph::WcsphFluid;
use sph::{pair, update};

/// rho_a = sum_b m_b W_ab, over the fluid and the walls.
#[pair]
pub fn summation_density(
    a: &mut (WcsphFluid, EdacFluid),
    b: &(WcsphFluid, EdacFluid, WallBoundary),
    k: &Pair,
) {
    a.rho_sum += b.m * k.w;
}

/// The kernel sum replaces the density (a scene with summation density names no continuity).
#[update]
pub fn use_summation_density(a: &mut (WcsphFluid, EdacFluid)) {
    a.rho = a.rho_sum;
}
