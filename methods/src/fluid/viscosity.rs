//! Viscosity: Monaghan's artificial viscosity (numerical, on approaching pairs) and two
//! discretisations of the physical (laminar) viscous term nu lap v. Against a wall the
//! neighbour's velocity is the wall's no-slip velocity (`boundary::NoSlipWallVelocity`),
//! or zero for fixed walls, and its viscosity is the fluid's.

use crate::boundary::WallBoundary;
use crate::edac::EdacFluid;
use crate::wcsph::WcsphFluid;
use sph::pair;

/// Monaghan's artificial viscosity, acting on approaching pairs only:
/// dv_a/dt += sum_b m_b (alpha c0 mu_ab - beta mu_ab^2) / rho_ab grad_a W_ab,
/// mu_ab = h v_ab . r_ab / (|r_ab|^2 + 0.01 h^2).
#[pair]
pub fn monaghan_viscosity(a: &mut (WcsphFluid, EdacFluid), b: &(WcsphFluid, EdacFluid), k: &Pair) {
    let vr = dot(k.v_ab, k.r_ab);
    if vr < 0.0 {
        let mu = k.h * vr / (k.r * k.r + 0.01 * k.h * k.h);
        let rho_ab = 0.5 * (a.rho + b.rho);
        a.d_v += b.m * (a.alpha * a.c0 * mu - a.beta * mu * mu) / rho_ab * k.grad_w;
    }
}

/// Morris, Fox & Zhu (1997): dv_a/dt += sum_b m_b (mu_a + mu_b) r_ab . grad_a W_ab
/// / (rho_a rho_b (|r_ab|^2 + 0.01 h^2)) v_ab, mu = rho nu.
#[pair]
pub fn morris_viscosity(
    a: &mut (WcsphFluid, EdacFluid),
    b: &(WcsphFluid, EdacFluid, WallBoundary),
    k: &Pair,
) {
    let mu = (a.rho + b.rho) * a.nu;
    let f = b.m * mu * dot(k.r_ab, k.grad_w) / (a.rho * b.rho * (k.r * k.r + 0.01 * k.h * k.h));
    a.d_v += f * k.v_ab;
}

/// Adami, Hu & Adams (2012): dv_a/dt += 1/m_a sum_b (V_a^2 + V_b^2) eta_ab v_ab / |r_ab| dW/dr,
/// eta = rho nu, eta_ab = 2 eta_a eta_b / (eta_a + eta_b) (dW/dr / r written as
/// r_ab . grad W / (r^2 + 0.01 h^2), which is zero for the particle itself).
#[pair]
pub fn adami_viscosity(
    a: &mut (WcsphFluid, EdacFluid),
    b: &(WcsphFluid, EdacFluid, WallBoundary),
    k: &Pair,
) {
    let va = a.m / a.rho;
    let vb = b.m / b.rho;
    let eta_a = a.rho * a.nu;
    let eta_b = b.rho * a.nu;
    let eta = 2.0 * eta_a * eta_b / (eta_a + eta_b);
    let f = (va * va + vb * vb) * eta * dot(k.r_ab, k.grad_w) / (k.r * k.r + 0.01 * k.h * k.h);
    a.d_v += f / a.m * k.v_ab;
}
