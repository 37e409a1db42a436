//! Density diffusion: d rho_a/dt += delta h c0 sum_b psi_ab . grad_a W_ab V_b.

use super::WcsphFluid;
use sph::{pair, update};

/// Molteni & Colagrossi (2009): psi_ab = 2 (rho_a - rho_b) r_ab / (|r_ab|^2 + 0.01 h^2).
#[pair]
pub fn density_diffusion_molteni_colagrossi(a: &mut WcsphFluid, b: &WcsphFluid, k: &Pair) {
    // psi_ab's denominator and V_b's in one division (divisions bound the pair loop).
    let psi = 2.0 * (a.rho - b.rho) * k.r_ab;
    let d = b.rho * (k.r * k.r + 0.01 * k.h * k.h);
    a.d_rho += a.delta * k.h * a.c0 * dot(psi, k.grad_w) * b.m / d;
}

/// The sums behind the renormalised density gradient (a pass before the diffusion).
#[pair]
pub fn density_gradient_sums(a: &mut WcsphFluid, b: &WcsphFluid, k: &Pair) {
    let volume = b.m / b.rho;
    a.grad_rho_raw += (b.rho - a.rho) * volume * k.grad_w;
    a.correction += volume * outer(k.grad_w, -k.r_ab);
}

/// <grad rho>^L_a = L_a sum_b (rho_b - rho_a) V_b grad_a W_ab, L_a the inverse of
/// sum_b V_b grad_a W_ab (x) r_ba (exact for a linear density field).
#[update]
pub fn renormalised_density_gradient(a: &mut WcsphFluid) {
    a.grad_rho = inverse(a.correction) * a.grad_rho_raw;
}

/// Antuono et al. (2010): the density difference minus its linear part, so a hydrostatic
/// column stays at rest: psi_ab = 2 ((rho_a - rho_b) - (<grad rho>_a + <grad rho>_b) . r_ab / 2)
/// r_ab / (|r_ab|^2 + 0.01 h^2).
#[pair]
pub fn density_diffusion_antuono(a: &mut WcsphFluid, b: &WcsphFluid, k: &Pair) {
    let drho = a.rho - b.rho - 0.5 * dot(a.grad_rho + b.grad_rho, k.r_ab);
    let psi = 2.0 * drho * k.r_ab;
    let d = b.rho * (k.r * k.r + 0.01 * k.h * k.h);
    a.d_rho += a.delta * k.h * a.c0 * dot(psi, k.grad_w) * b.m / d;
}
