use super::WcsphFluid;
use sph::update;

/// Cole (Tait): p = rho0 c0^2 / gamma ((rho / rho0)^gamma - 1) + p_bg.
#[update]
pub fn tait_equation_of_state(a: &mut WcsphFluid) {
    a.p = a.rho0 * a.c0 * a.c0 / a.gamma * (powf(a.rho / a.rho0, a.gamma) - 1.0) + a.p_bg;
}
