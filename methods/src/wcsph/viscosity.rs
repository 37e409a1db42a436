use super::WcsphFluid;
use sph::pair;

/// Monaghan's artificial viscosity, acting on approaching pairs only:
/// dv_a/dt += sum_b m_b (alpha c0 mu_ab - beta mu_ab^2) / rho_ab grad_a W_ab,
/// mu_ab = h v_ab . r_ab / (|r_ab|^2 + 0.01 h^2).
#[pair]
pub fn monaghan_viscosity(a: &mut WcsphFluid, b: &WcsphFluid, k: &Pair) {
    let vr = dot(k.v_ab, k.r_ab);
    if vr < 0.0 {
        let mu = k.h * vr / (k.r * k.r + 0.01 * k.h * k.h);
        let rho_ab = 0.5 * (a.rho + b.rho);
        a.d_v += b.m * (a.alpha * a.c0 * mu - a.beta * mu * mu) / rho_ab * k.grad_w;
    }
}
