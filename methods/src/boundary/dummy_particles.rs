//! Dummy wall particles with the pressure extrapolation of Adami, Hu & Adams (2012): each
//! wall particle takes the kernel-weighted fluid pressure plus the hydrostatic part
//! between it and the fluid, and its density from the inverse equation of state. The
//! fluid then sees walls through the same continuity and pressure-gradient terms.
//!
//! No-slip walls (Adami et al. 2012): the velocity the fluid's viscous terms see on a wall
//! particle is 2 v_wall - (the kernel average of the fluid velocity), so the velocity
//! interpolated at the wall surface is the wall's own; `v_wall` is prescribed per
//! particle (zero for fixed walls, the lid's velocity for a driven lid).

use crate::edac::EdacFluid;
use crate::tlsph::TlsphSolid;
use crate::wcsph::WcsphFluid;
use sph::{field_group, function, pair, system, update};

/// What a wall particle needs for Adami's pressure extrapolation from a fluid: the fluid
/// sums, the pressure and density they give, and the fluid's equation of state. Dummy
/// walls and elastic solids (the moving walls a fluid sees) include it.
#[field_group]
pub struct AdamiWallPressure {
    /// Density and pressure of the wall particle, as the fluid sees it.
    #[aux]
    pub rho: Real,
    #[aux]
    pub p: Real,
    /// The fluid sums: of the kernel, of the pressure and of the hydrostatic part.
    #[aux]
    pub sum_w: Real,
    #[aux]
    pub sum_pw: Real,
    #[aux]
    pub sum_rho_r_w: Vector,
    /// The fluid's equation of state, for the wall density.
    #[param]
    pub rho0: Real,
    #[param]
    pub c0: Real,
    #[param]
    pub gamma: Real,
    #[param(default = 0.0)]
    pub p_bg: Real,
}

#[system]
pub struct WallBoundary {
    #[position]
    pub x: Vector,
    #[constant]
    pub m: Real,
    /// Density and pressure, the fluid sums and the fluid's equation of state.
    #[include]
    pub pressure: AdamiWallPressure,
    /// The wall velocity the fluid sees: zero for fixed free-slip walls, the no-slip
    /// velocity where the scene names `NoSlipWallVelocity`.
    #[aux(or_zero)]
    pub v: Vector,
    /// The wall's own (prescribed) velocity, for no-slip walls.
    #[constant]
    pub v_wall: Vector,
    #[aux]
    pub sum_vw: Vector,
    /// Body force per unit mass minus the wall's acceleration.
    #[param(default = 0.0)]
    pub g: Vector,
}

/// The fluid sums of the extrapolation (a = wall particle, b = fluid neighbour).
#[pair]
pub fn adami_pressure_sums(
    a: &mut (WallBoundary, TlsphSolid),
    b: &(WcsphFluid, EdacFluid),
    k: &Pair,
) {
    a.sum_w += k.w;
    a.sum_pw += b.p * k.w;
    a.sum_rho_r_w += b.rho * k.w * k.r_ab;
}

/// p_w = (sum_f p_f W_wf + g . sum_f rho_f r_wf W_wf) / sum_f W_wf; rho_w from the
/// inverse Tait equation. Wall particles without fluid neighbours rest at p = p_bg.
#[update]
pub fn adami_pressure_extrapolation(a: &mut (WallBoundary, TlsphSolid)) {
    if a.sum_w > 0.0 {
        a.p = (a.sum_pw + dot(a.g, a.sum_rho_r_w)) / a.sum_w;
    } else {
        a.p = a.p_bg;
    }
    a.rho = inverse_tait_density(a.p, a.p_bg, a.rho0, a.c0, a.gamma);
}

/// p_w = max(p_w, 0), and the density of that pressure: a wall that pushes and never
/// pulls. A fluid whose surface meets a wall (a sessile drop) has tension beside its free
/// surface; the wall's extrapolated suction would hold it there, an adhesion of its own
/// that the drop's own model (Akinci's) does not name.
#[update]
pub fn clip_negative_wall_pressure(a: &mut WallBoundary) {
    if a.p < 0.0 {
        a.p = 0.0;
        a.rho = inverse_tait_density(a.p, a.p_bg, a.rho0, a.c0, a.gamma);
    }
}

/// The density of the fluid's Tait equation at pressure p (kept above 0.001 rho0, so a
/// wall under strong suction keeps a positive density).
#[function]
pub fn inverse_tait_density(p: Real, p_bg: Real, rho0: Real, c0: Real, gamma: Real) -> Real {
    let ratio = max(1.0 + (p - p_bg) * gamma / (rho0 * c0 * c0), 0.001);
    rho0 * powf(ratio, 1.0 / gamma)
}

/// The kernel sum of the fluid velocity around a wall particle (with `AdamiPressureSums`,
/// which sums the weights).
#[pair]
pub fn adami_velocity_sums(a: &mut WallBoundary, b: &(WcsphFluid, EdacFluid), k: &Pair) {
    a.sum_vw += b.v * k.w;
}

/// v = 2 v_wall - sum_f v_f W_wf / sum_f W_wf: the fluid's velocity mirrored about the
/// wall's, so that viscous terms see no slip.
#[update]
pub fn no_slip_wall_velocity(a: &mut WallBoundary) {
    if a.sum_w > 0.0 {
        a.v = 2.0 * a.v_wall - a.sum_vw / a.sum_w;
    } else {
        a.v = a.v_wall;
    }
}
