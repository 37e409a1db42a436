use super::TlsphSolid;
use crate::boundary::inverse_tait_density;
use crate::edac::EdacFluid;
use crate::wcsph::WcsphFluid;
use sph::{pair, update};

/// The reaction of the fluid's pressure force on a structure particle: the fluid particle
/// b feels -m_a^f (p_b / rho_b^2 + p_a / rho_a^2) grad_b W (m_a^f the mass it sees), so the
/// structure particle takes the opposite force, over its own mass rho_s V_a.
#[pair]
pub fn fluid_pressure_on_structure(a: &mut TlsphSolid, b: &(WcsphFluid, EdacFluid), k: &Pair) {
    let pressure = b.m * (a.p / (a.rho * a.rho) + b.p / (b.rho * b.rho));
    a.d_v -= pressure * a.m / (a.rho_s * a.vol) * k.grad_w;
}

/// Adami's extrapolation on a structure that moves (Adami, Hu & Adams 2012, eq. 27): the
/// hydrostatic part takes the body force minus the structure particle's own acceleration,
/// that of the previous evaluation (`acc`, kept by `RecordAcceleration`: this one's is not
/// known until the fluid has pushed back).
#[update]
pub fn moving_wall_pressure_extrapolation(a: &mut TlsphSolid) {
    if a.sum_w > 0.0 {
        a.p = (a.sum_pw + dot(a.g - a.acc, a.sum_rho_r_w)) / a.sum_w;
    } else {
        a.p = a.p_bg;
    }
    a.rho = inverse_tait_density(a.p, a.p_bg, a.rho0, a.c0, a.gamma);
}

/// Keeps this evaluation's acceleration, every term included, for the next evaluation's
/// moving-wall extrapolation.
#[update]
pub fn record_acceleration(a: &mut TlsphSolid) {
    a.acc = a.d_v;
}

/// Velocity-proportional damping -c v (c = `damping`, 1/s): brings a structure to rest
/// without changing where it rests.
#[update]
pub fn structure_damping(a: &mut TlsphSolid) {
    a.d_v -= a.damping * a.v;
}
