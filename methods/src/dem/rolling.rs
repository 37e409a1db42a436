//! Rolling resistance: a torque against the grains' relative spin, bounded by mu_r R* F_n
//! with the normal force of the scene's contact law `L`. It stands for the contact's
//! finite size, which a sphere's point contact lacks: without it spheres on a slope roll
//! away and a heap spreads flat.

use super::{rolling_rate, tile_overlap, DemParticles, DemWall, NormalForce};
use sph::pair;

/// Rolling resistance between grains.
#[pair]
pub fn rolling_resistance<L: NormalForce>(a: &mut DemParticles, b: &DemParticles, k: &Pair) {
    let overlap = a.radius + b.radius - k.r;
    if overlap > 0.0 && k.r > 0.0 {
        let rate = 0.0 - dot(k.v_ab, k.r_ab / k.r);
        let m_eff = a.m * b.m / (a.m + b.m);
        let r_eff = a.radius * b.radius / (a.radius + b.radius);
        let f_n = L(overlap, rate, m_eff, r_eff, a.stiffness, a.e_star, a.zeta);
        a.d_spin += rolling_rate(a.spin - b.spin, f_n, r_eff, a.inertia, a.eta_t, a.mu_r);
    }
}

/// Rolling resistance of a grain on a wall tile.
#[pair]
pub fn wall_rolling_resistance<L: NormalForce>(a: &mut DemParticles, b: &DemWall, k: &Pair) {
    let overlap = tile_overlap(k.r_ab, b.normal, b.t1, b.t2, b.half, a.radius);
    if overlap > 0.0 {
        let rate = 0.0 - dot(a.v, b.normal);
        let f_n = L(
            overlap,
            rate,
            a.m,
            a.radius,
            a.stiffness,
            2.0 * a.e_star,
            a.zeta,
        );
        a.d_spin += rolling_rate(a.spin, f_n, a.radius, a.inertia, a.eta_t, a.mu_r);
    }
}
