use super::TlsphSolid;
use crate::edac::EdacFluid;
use crate::wcsph::WcsphFluid;
use sph::pair;

/// The reaction of the fluid's pressure force on a structure particle: the fluid particle
/// b feels -m_a^f (p_b / rho_b^2 + p_a / rho_a^2) grad_b W (m_a^f the mass it sees), so the
/// structure particle takes the opposite force, over its own mass rho_s V_a.
#[pair]
pub fn fluid_pressure_on_structure(a: &mut TlsphSolid, b: &(WcsphFluid, EdacFluid), k: &Pair) {
    let pressure = b.m * (a.p / (a.rho * a.rho) + b.p / (b.rho * b.rho));
    a.d_v -= pressure * a.m / (a.rho_s * a.vol) * k.grad_w;
}
