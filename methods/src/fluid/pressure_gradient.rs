use crate::boundary::WallBoundary;
use crate::edac::EdacFluid;
use crate::tlsph::TlsphSolid;
use crate::wcsph::WcsphFluid;
use sph::pair;

/// dv_a / dt = - sum_b m_b (p_a / rho_a^2 + p_b / rho_b^2) grad_a W_ab.
#[pair]
pub fn pressure_gradient(
    a: &mut (WcsphFluid, EdacFluid),
    b: &(WcsphFluid, EdacFluid, WallBoundary, TlsphSolid),
    k: &Pair,
) {
    a.d_v -= b.m * (a.p / (a.rho * a.rho) + b.p / (b.rho * b.rho)) * k.grad_w;
}
