//! The method of characteristics (Lastiwka, Basa & Quinlan 2009). Along the flow direction
//! n, with the zone's references (rho_ref, p_ref, v_ref) and the sound speed c, the
//! characteristic variables
//!   J1 = -c^2 (rho - rho_ref) + (p - p_ref)          (convected with the flow),
//!   J2 =  rho c (v - v_ref).n + (p - p_ref)           (running downstream),
//!   J3 = -rho c (v - v_ref).n + (p - p_ref)           (running upstream)
//! are interpolated from the fluid at each zone particle (Shepard-normalised kernel sums).
//! Those that run into the domain are prescribed (zero: the references hold), those that
//! leave it are taken from the fluid: an inflow keeps J3 only, an outflow J1 and J2. The
//! zone particle then takes
//!   rho = rho_ref + (-J1 + (J2 + J3) / 2) / c^2,  p = p_ref + (J2 + J3) / 2,
//!   v = v_ref + (J2 - J3) / (2 rho c) n.
//! A zone particle beyond the fluid's support gets J = 0 (its references); TrixiParticles
//! averages the zone's last values there instead (Negi 2020, eq. 27).

use crate::edac::EdacFluid;
use crate::wcsph::WcsphFluid;
use sph::{field_group, pair, update};

/// What a zone particle of an open boundary needs: its references (written by the runtime
/// from the zone's functions of position and time) and the fluid's characteristic sums.
/// A fluid system includes it; a fluid that is no zone allocates none of it.
#[field_group]
pub struct Characteristics {
    /// The zone's references at the particle.
    #[aux(or_zero)]
    pub rho_ref: Real,
    #[aux(or_zero)]
    pub p_ref: Real,
    #[aux(or_zero)]
    pub v_ref: Vector,
    /// The kernel sums of J1, J2, J3 over the fluid, and of the kernel.
    #[aux]
    pub j1: Real,
    #[aux]
    pub j2: Real,
    #[aux]
    pub j3: Real,
    #[aux]
    pub j_w: Real,
    /// The flow direction n (a unit vector, downstream).
    #[param(default = 0.0)]
    pub flow_direction: Vector,
}

/// The fluid's characteristic variables, kernel-summed at a zone particle (a = zone
/// particle, b = fluid neighbour), with the zone particle's references.
#[pair]
pub fn characteristic_sums(a: &mut (WcsphFluid, EdacFluid), b: &(WcsphFluid, EdacFluid), k: &Pair) {
    let dp = b.p - a.p_ref;
    let dv = b.rho * a.c0 * dot(b.v - a.v_ref, a.flow_direction);
    a.j1 += (dp - a.c0 * a.c0 * (b.rho - a.rho_ref)) * k.w;
    a.j2 += (dp + dv) * k.w;
    a.j3 += (dp - dv) * k.w;
    a.j_w += k.w;
}

/// An inflow zone particle's state: J1 = J2 = 0 (prescribed), J3 from the fluid.
#[update]
pub fn inflow_characteristics(a: &mut (WcsphFluid, EdacFluid)) {
    let mut j3 = 0.0;
    if a.j_w > 0.0 {
        j3 = a.j3 / a.j_w;
    }
    a.rho = a.rho_ref + 0.5 * j3 / (a.c0 * a.c0);
    a.p = a.p_ref + 0.5 * j3;
    a.v = a.v_ref - j3 / (2.0 * a.c0 * a.rho) * a.flow_direction;
}

/// An outflow zone particle's state: J3 = 0 (prescribed), J1 and J2 from the fluid.
#[update]
pub fn outflow_characteristics(a: &mut (WcsphFluid, EdacFluid)) {
    let mut j1 = 0.0;
    let mut j2 = 0.0;
    if a.j_w > 0.0 {
        j1 = a.j1 / a.j_w;
        j2 = a.j2 / a.j_w;
    }
    a.rho = a.rho_ref + (0.5 * j2 - j1) / (a.c0 * a.c0);
    a.p = a.p_ref + 0.5 * j2;
    a.v = a.v_ref + j2 / (2.0 * a.c0 * a.rho) * a.flow_direction;
}
