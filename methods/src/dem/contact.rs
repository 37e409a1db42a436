//! The normal contact of the scene's law `L`: between grains, R* = R_a R_b / (R_a + R_b)
//! and m* = m_a m_b / (m_a + m_b); against a rigid wall, m* = m, R* = R and twice the
//! grains' E* (E / (1 - nu^2)).

use super::{tile_overlap, DemParticles, DemWall, NormalForce};
use sph::pair;

/// The normal force between grains.
#[pair]
pub fn contact<L: NormalForce>(a: &mut DemParticles, b: &DemParticles, k: &Pair) {
    let overlap = a.radius + b.radius - k.r;
    if overlap > 0.0 && k.r > 0.0 {
        let n = k.r_ab / k.r;
        let m_eff = a.m * b.m / (a.m + b.m);
        let r_eff = a.radius * b.radius / (a.radius + b.radius);
        let rate = 0.0 - dot(k.v_ab, n);
        let f = L(overlap, rate, m_eff, r_eff, a.stiffness, a.e_star, a.zeta);
        a.d_v += (f / a.m) * n;
    }
}

/// The normal force of a grain on a wall tile.
#[pair]
pub fn wall_contact<L: NormalForce>(a: &mut DemParticles, b: &DemWall, k: &Pair) {
    let overlap = tile_overlap(k.r_ab, b.normal, b.t1, b.t2, b.half, a.radius);
    if overlap > 0.0 {
        let rate = 0.0 - dot(a.v, b.normal);
        let f = L(
            overlap,
            rate,
            a.m,
            a.radius,
            a.stiffness,
            2.0 * a.e_star,
            a.zeta,
        );
        a.d_v += (f / a.m) * b.normal;
    }
}
