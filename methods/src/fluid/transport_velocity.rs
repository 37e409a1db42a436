//! The transport-velocity formulation (Adami, Hu & Adams 2013): particles move with an
//! advection velocity v~ = v + dt a_bg, where a_bg is the acceleration a constant
//! background pressure p_tv would cause, which is zero for a uniform particle distribution
//! and pushes particles apart where they cluster; the momentum equation gains the
//! divergence of the extra stress A = rho v (v~ - v)^T.
//!
//! The step in v~ = v + dt a_bg is the fixed time `tv_time` (the scenes set it to the step
//! of the CFL condition at CFL 0.25, as PySPH's predictor-corrector applies it), so the
//! formulation is the same with every integrator, also the multi-stage ones, whose stages
//! have no single step size.

use crate::boundary::WallBoundary;
use crate::edac::EdacFluid;
use crate::wcsph::WcsphFluid;
use sph::{pair, update};

/// a_bg = - p_tv / m_a sum_b (V_a^2 + V_b^2) grad_a W_ab, over the fluid and the walls.
#[pair]
pub fn background_pressure(
    a: &mut (WcsphFluid, EdacFluid),
    b: &(WcsphFluid, EdacFluid, WallBoundary),
    k: &Pair,
) {
    let va = a.m / a.rho;
    let vb = b.m / b.rho;
    a.a_tv -= a.p_tv / a.m * (va * va + vb * vb) * k.grad_w;
}

/// v~ = v + tv_time a_bg: the velocity the particle moves with.
#[update]
pub fn transport_velocity(a: &mut (WcsphFluid, EdacFluid)) {
    a.v_adv = a.v + a.tv_time * a.a_tv;
}

/// dv_a/dt += 1/m_a sum_b (V_a^2 + V_b^2) (A_a + A_b)/2 . grad_a W_ab, A = rho v (v~ - v)^T.
#[pair]
pub fn transport_velocity_stress(
    a: &mut (WcsphFluid, EdacFluid),
    b: &(WcsphFluid, EdacFluid),
    k: &Pair,
) {
    let va = a.m / a.rho;
    let vb = b.m / b.rho;
    let stress_a = a.rho * dot(a.v_adv - a.v, k.grad_w) * a.v;
    let stress_b = b.rho * dot(b.v_adv - b.v, k.grad_w) * b.v;
    a.d_v += (va * va + vb * vb) / a.m * 0.5 * (stress_a + stress_b);
}

/// The transport velocity's parameters `(p_tv, tv_time)` for a fluid of rest density
/// `rho0`, sound speed `c0` and smoothing length `h` whose speeds reach `u_max`: Adami et
/// al. (2013)'s background pressure rho0 c0^2, and the step of CFL 0.25, the time over
/// which it shifts the particles (as PySPH's predictor-corrector applies it).
pub fn transport_velocity_parameters(rho0: f64, c0: f64, h: f64, u_max: f64) -> (f64, f64) {
    (rho0 * c0 * c0, 0.25 * h / (c0 + u_max))
}
