//! Coulomb friction at the contact point, bounded by mu times the normal force of the
//! scene's contact law `L`, turning the grains.

use super::{coulomb_friction, spin_rate, tile_overlap, DemParticles, DemWall, NormalForce};
use sph::pair;

/// Friction between grains. The contact point moves at v_a - v_b - (R_a W_a + R_b W_b) n,
/// n from b to a.
#[pair]
pub fn friction<L: NormalForce>(a: &mut DemParticles, b: &DemParticles, k: &Pair) {
    let overlap = a.radius + b.radius - k.r;
    if overlap > 0.0 && k.r > 0.0 {
        let n = k.r_ab / k.r;
        let m_eff = a.m * b.m / (a.m + b.m);
        let r_eff = a.radius * b.radius / (a.radius + b.radius);
        let rate = 0.0 - dot(k.v_ab, n);
        let f_n = L(overlap, rate, m_eff, r_eff, a.stiffness, a.e_star, a.zeta);
        let slip = k.v_ab - (a.radius * a.spin + b.radius * b.spin) * n;
        let f_t = coulomb_friction(slip - dot(slip, n) * n, f_n, m_eff, a.eta_t, a.mu);
        a.d_v += f_t / a.m;
        a.d_spin += spin_rate((0.0 - a.radius) * n, f_t, a.inertia);
    }
}

/// Friction of a grain on a wall tile.
#[pair]
pub fn wall_friction<L: NormalForce>(a: &mut DemParticles, b: &DemWall, k: &Pair) {
    let overlap = tile_overlap(k.r_ab, b.normal, b.t1, b.t2, b.half, a.radius);
    if overlap > 0.0 {
        let n = b.normal;
        let rate = 0.0 - dot(a.v, n);
        let f_n = L(
            overlap,
            rate,
            a.m,
            a.radius,
            a.stiffness,
            2.0 * a.e_star,
            a.zeta,
        );
        let slip = a.v - a.radius * (a.spin * n);
        let f_t = coulomb_friction(slip - dot(slip, n) * n, f_n, a.m, a.eta_t, a.mu);
        a.d_v += f_t / a.m;
        a.d_spin += spin_rate((0.0 - a.radius) * n, f_t, a.inertia);
    }
}
