//! The variant, in the sph DSL: the only code here that the CPU and the GPU both run.
//! Its continuity, pressure gradient and Morris viscosity are the built-in terms
//! (`sph::methods`), which serve this system because it has the fields they read.
use sph::{pair, step_limit, system, update};

/// The fluid, and (the same type, never moved) its walls: DualSPHysics' dynamic boundary.
/// XSPH: particles move with u = v + eps sum_b 2 m_b / (rho_a + rho_b) (v_b - v_a) W_ab.
#[rustfmt::skip]
#[system]
pub struct Fluid {
    #[position] pub x: Vector,
    #[velocity] pub v: Vector,
    #[advection] pub u: Vector,
    #[state] pub rho: Real,
    #[aux] pub p: Real,
    #[constant] pub m: Real,
    #[param] pub rho0: Real,
    #[param] pub c0: Real,
    #[param] pub nu: Real,
    #[param] pub eps: Real,
    #[param] pub g: Vector,
}

/// A linear (stiffened-gas) equation of state instead of Tait's.
#[update]
pub fn linear_eos(a: &mut Fluid) {
    a.p = a.c0 * a.c0 * (a.rho - a.rho0);
}

#[pair]
pub fn xsph(a: &mut Fluid, b: &Fluid, k: &Pair) {
    a.u -= a.eps * 2.0 * b.m / (a.rho + b.rho) * k.w * k.v_ab;
}

#[update]
pub fn advect_and_fall(a: &mut Fluid) {
    a.u += a.v;
    a.d_v += a.g;
}

/// The step: the CFL condition on the sound speed, and the viscous and body-force bounds.
#[step_limit]
pub fn step_bound(a: &Fluid, k: &Step) -> Real {
    let acoustic = k.cfl * k.h / (a.c0 + norm(a.v));
    let viscous = 0.125 * k.h * k.h / a.nu;
    let body = 0.25 * sqrt(k.h / norm(a.g));
    min(acoustic, min(viscous, body))
}
