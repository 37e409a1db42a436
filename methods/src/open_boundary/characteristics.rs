//! The method of characteristics (Lastiwka, Basa & Quinlan 2009). Along the flow direction
//! n, with the zone's references (rho_ref, p_ref, v_ref) and the sound speed c, the
//! characteristic variables
//!   J1 = -c^2 (rho - rho_ref) + (p - p_ref)          (convected with the flow),
//!   J2 =  rho c (v - v_ref).n + (p - p_ref)           (running downstream),
//!   J3 = -rho c (v - v_ref).n + (p - p_ref)           (running upstream)
//! are interpolated from the fluid at each zone particle (Shepard-normalised kernel sums).
//! Those that run into the domain are prescribed (zero: the references hold), those that
//! leave it are taken from the fluid: an inflow keeps J3 only, an outflow J1 and J2. A
//! bidirectional zone's n is its inward normal: J2 runs in and J3 out whichever way the
//! fluid flows, and J1 comes in with it where the fluid's velocity at the particle points
//! into the domain, and goes out where it points out. The zone particle then takes
//!   rho = rho_ref + (-J1 + (J2 + J3) / 2) / c^2,  p = p_ref + (J2 + J3) / 2,
//!   v = v_ref + (J2 - J3) / (2 rho c) n.
//! A reference may be left free: the fluid's Shepard average around the zone particle
//! (an outflow's velocity, an inflow's pressure). A zone particle beyond the fluid's
//! support gets J = 0 (its references); TrixiParticles averages the zone's last values
//! there instead (Negi 2020, eq. 27).

use crate::edac::EdacFluid;
use crate::wcsph::WcsphFluid;
use sph::{field_group, pair, update};

/// What a zone particle of an open boundary needs: its references (written by the runtime
/// from the zone's functions of position and time) and the fluid's kernel sums.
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
    /// The kernel sums of the fluid's density, pressure and velocity (the references a
    /// zone leaves free are their Shepard averages).
    #[aux]
    pub rho_w: Real,
    #[aux]
    pub p_w: Real,
    #[aux]
    pub v_w: Vector,
    /// The flow direction n (a unit vector, downstream; a bidirectional zone's inward
    /// normal).
    #[param(default = 0.0)]
    pub flow_direction: Vector,
    /// 1 for an inflow zone (J1 and J2 prescribed), 0 for an outflow (J3 prescribed).
    #[param(default = 0.0)]
    pub inflow: Real,
    /// 1 for a bidirectional zone (J2 prescribed, J1 too where the fluid flows in).
    #[param(default = 0.0)]
    pub bidirectional: Real,
    /// 1 where a reference is left free, taken from the fluid around the zone particle
    /// instead of the zone's function: the density, the pressure, the velocity.
    #[param(default = 0.0)]
    pub free_rho: Real,
    #[param(default = 0.0)]
    pub free_p: Real,
    #[param(default = 0.0)]
    pub free_v: Real,
}

/// The fluid's characteristic variables, kernel-summed at a zone particle (a = zone
/// particle, b = fluid neighbour), with the zone particle's references; and the fluid's
/// density, pressure and velocity.
#[pair]
pub fn characteristic_sums(a: &mut (WcsphFluid, EdacFluid), b: &(WcsphFluid, EdacFluid), k: &Pair) {
    let dp = b.p - a.p_ref;
    let dv = b.rho * a.c0 * dot(b.v - a.v_ref, a.flow_direction);
    a.j1 += (dp - a.c0 * a.c0 * (b.rho - a.rho_ref)) * k.w;
    a.j2 += (dp + dv) * k.w;
    a.j3 += (dp - dv) * k.w;
    a.j_w += k.w;
    a.rho_w += b.rho * k.w;
    a.p_w += b.p * k.w;
    a.v_w += b.v * k.w;
}

/// A zone particle's state. The sums give the J's against the zone's references; a free
/// reference becomes the fluid's Shepard average, which shifts the J's that hold it (J1
/// by the density's and the pressure's change, J2 and J3 by the pressure's and by
/// -+ c rho (dv . n)). Then the J's that run into the domain are prescribed (zero): an
/// inflow's J1 and J2, an outflow's J3, a bidirectional zone's J2, and its J1 where the
/// fluid flows in (no fluid around: in).
#[update]
pub fn characteristic_state(a: &mut (WcsphFluid, EdacFluid)) {
    let mut rho_ref = a.rho_ref;
    let mut p_ref = a.p_ref;
    let mut v_ref = a.v_ref;
    let mut j1 = 0.0;
    let mut j2 = 0.0;
    let mut j3 = 0.0;
    if a.j_w > 0.0 {
        j1 = a.j1 / a.j_w;
        j2 = a.j2 / a.j_w;
        j3 = a.j3 / a.j_w;
        let rho_avg = a.rho_w / a.j_w;
        if a.free_p > 0.5 {
            let shift = a.p_w / a.j_w - p_ref;
            j1 -= shift;
            j2 -= shift;
            j3 -= shift;
            p_ref += shift;
        }
        if a.free_rho > 0.5 {
            let shift = rho_avg - rho_ref;
            j1 += a.c0 * a.c0 * shift;
            rho_ref += shift;
        }
        if a.free_v > 0.5 {
            let shift = a.v_w / a.j_w - v_ref;
            let along = a.c0 * rho_avg * dot(shift, a.flow_direction);
            j2 -= along;
            j3 += along;
            v_ref += shift;
        }
    }
    if a.bidirectional > 0.5 {
        if dot(a.v_w, a.flow_direction) >= 0.0 {
            j1 = 0.0;
        }
        j2 = 0.0;
    } else {
        if a.inflow > 0.5 {
            j1 = 0.0;
            j2 = 0.0;
        } else {
            j3 = 0.0;
        }
    }
    a.rho = rho_ref + (0.5 * (j2 + j3) - j1) / (a.c0 * a.c0);
    a.p = p_ref + 0.5 * (j2 + j3);
    a.v = v_ref + (j2 - j3) / (2.0 * a.c0 * a.rho) * a.flow_direction;
}
