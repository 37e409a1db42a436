//! The average pressure of the neighbours, subtracted in the pressure gradient
//! (Ramachandran & Puri 2019): the gradient of a constant is zero, but its SPH estimate is
//! not on a disordered particle set, so removing the local mean reduces the noise.

use super::EdacFluid;
use crate::boundary::WallBoundary;
use sph::{pair, update};

/// The sum of the neighbours' pressures and their count.
#[pair]
pub fn average_pressure_sums(a: &mut EdacFluid, b: &(EdacFluid, WallBoundary), k: &Pair) {
    a.p_sum += b.p;
    a.neighbors += 1.0;
}

/// p_avg = the neighbours' mean pressure.
#[update]
pub fn average_pressure(a: &mut EdacFluid) {
    a.p_avg = a.p_sum / max(a.neighbors, 1.0);
}

/// dv_a/dt = - sum_b m_b ((p_a - p_avg_a) / rho_a^2 + (p_b - p_avg_a) / rho_b^2) grad_a W_ab.
#[pair]
pub fn pressure_gradient_average(a: &mut EdacFluid, b: &(EdacFluid, WallBoundary), k: &Pair) {
    let pa = a.p - a.p_avg;
    let pb = b.p - a.p_avg;
    a.d_v -= b.m * (pa / (a.rho * a.rho) + pb / (b.rho * b.rho)) * k.grad_w;
}
