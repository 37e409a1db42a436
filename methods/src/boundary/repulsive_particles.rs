//! Repulsive boundary particles (Monaghan & Kajtar 2009): a wall a single particle layer
//! thick, whose particles push fluid particles away with a force that grows as they come
//! close. The wall particles sit closer together than the fluid's (the spacing ratio beta
//! = fluid spacing / wall spacing, typically 3), so the force along a wall is nearly
//! uniform and no particle slips between two of them. The walls carry no pressure or
//! density: the fluid's own terms do not see them, and they are free-slip. The same force
//! keeps an elastic structure off a wall (contact): a structure particle is pushed as a
//! fluid particle of the mass the structure's coupling gives it (rho0 V) would be.

use crate::edac::EdacFluid;
use crate::tlsph::TlsphSolid;
use crate::wcsph::WcsphFluid;
use sph::{function, pair, step_limit, system};

#[system]
pub struct RepulsiveWall {
    #[position]
    pub x: Vector,
    /// The wall particle's mass m_k, which weights the force by 2 m_k / (m_a + m_k).
    #[constant]
    pub m: Real,
    /// The force's strength K, a squared speed: Monaghan & Kajtar take g D for a tank of
    /// depth D (the fluid's hydrostatic head).
    #[param]
    pub strength: Real,
    /// beta = fluid spacing / wall spacing.
    #[param]
    pub spacing_ratio: Real,
    /// The wall particles' spacing d.
    #[param]
    pub spacing: Real,
}

/// dv_a/dt += K / beta r_ak / (|r_ak| (|r_ak| - d)) Gamma(|r_ak| / h) 2 m_k / (m_a + m_k)
/// (Monaghan & Kajtar 2009, their Eq. 3.1, with the wall spacing d), with Gamma(q) = 2/3
/// (1 + 3q/2) (1 - q/2)^4 for q < 2 (zero beyond). The force grows as a particle comes
/// within reach of d of a wall particle, and the discs of radius d around a wall's
/// particles, d apart, cover the wall. (The form with |r_ak|^2 bounds the force at about
/// 2 K / dp near a wall, less than a dam break's pressure there with K = g D: particles
/// crossed the floor in the Martin & Moyce column.) Closer than d + hold the force is held
/// at its value there, K / beta Gamma / hold: a step that overshoots is pushed
/// back instead of pulled in, and the force stays one an explicit step resolves
/// (`repulsive_wall_step`). That hold is the barrier's height: held at 1.1 d it was about
/// twice the dam break's surge load, and one or two leading particles crossed the far
/// wall at 10 and 40 particles per height.
#[pair]
pub fn repulsive_wall_force(
    a: &mut (WcsphFluid, EdacFluid, TlsphSolid),
    b: &RepulsiveWall,
    k: &Pair,
) {
    let q = k.r / k.h;
    if q < 2.0 {
        let s = 1.0 - 0.5 * q;
        let shape = 2.0 / 3.0 * (1.0 + 1.5 * q) * s * s * s * s;
        let weight = 2.0 * b.m / (a.m + b.m);
        let gap = max(k.r - b.spacing, repulsive_hold(b.spacing));
        a.d_v += b.strength / b.spacing_ratio * shape * weight / (k.r * gap) * k.r_ab;
    }
}

/// The step the wall's force allows: cfl / sqrt(s), with s = 2 K / beta Gamma(0) / hold^2
/// the largest stiffness of the force (its slope over distance, at the hold, for the
/// heaviest wall particle): an explicit step beyond it would kick a particle off the wall.
#[step_limit]
pub fn repulsive_wall_step(a: &RepulsiveWall, k: &Step) -> Real {
    let hold = repulsive_hold(a.spacing);
    k.cfl * hold / sqrt(2.0 * a.strength / a.spacing_ratio * (2.0 / 3.0))
}

/// How far beyond d the force stops growing: 0.05 d, which holds it at about 3 times the
/// dam break's surge load at the far wall, for a step about half the acoustic one.
#[function]
pub fn repulsive_hold(spacing: Real) -> Real {
    0.05 * spacing
}
