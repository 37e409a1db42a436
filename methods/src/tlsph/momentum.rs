use super::TlsphSolid;
use sph::pair;

/// dv_a/dt = sum_b m_b (P_a L_a / rho_a^2 + P_b L_b / rho_b^2) grad0 W_ab, with m_b =
/// rho_s V_b.
#[pair]
pub fn structure_momentum(a: &mut TlsphSolid, b: &TlsphSolid, k: &InitialPair) {
    a.d_v += b.vol * (a.stress + b.stress) * k.grad_w;
}
