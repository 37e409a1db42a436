use super::WcsphFluid;
use crate::boundary::WallBoundary;
use crate::tlsph::TlsphSolid;
use sph::pair;

/// d rho_a / dt = sum_b m_b v_ab . grad_a W_ab.
#[pair]
pub fn continuity(a: &mut WcsphFluid, b: &(WcsphFluid, WallBoundary, TlsphSolid), k: &Pair) {
    a.d_rho += b.m * dot(k.v_ab, k.grad_w);
}
