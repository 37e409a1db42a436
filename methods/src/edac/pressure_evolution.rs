use super::EdacFluid;
use crate::boundary::WallBoundary;
use crate::tlsph::TlsphSolid;
use sph::pair;

/// dp_a/dt = rho_a c0^2 sum_b V_b v_ab . grad_a W_ab
///         + sum_b (V_a^2 + V_b^2) / m_a eta_ab (p_a - p_b) r_ab . grad_a W_ab / (|r_ab|^2 + 0.01 h^2),
/// eta = rho nu_edac, eta_ab = 2 eta_a eta_b / (eta_a + eta_b). Against walls, v_b is the
/// wall's velocity and p_b its extrapolated pressure.
#[pair]
pub fn edac_pressure_evolution(
    a: &mut EdacFluid,
    b: &(EdacFluid, WallBoundary, TlsphSolid),
    k: &Pair,
) {
    let va = a.m / a.rho;
    let vb = b.m / b.rho;
    a.d_p += a.rho * a.c0 * a.c0 * vb * dot(k.v_ab, k.grad_w);
    let eta_a = a.rho * a.nu_edac;
    let eta_b = b.rho * a.nu_edac;
    let eta = 2.0 * eta_a * eta_b / (eta_a + eta_b);
    let damping = (va * va + vb * vb) / a.m * eta * (a.p - b.p);
    a.d_p += damping * dot(k.r_ab, k.grad_w) / (k.r * k.r + 0.01 * k.h * k.h);
}
