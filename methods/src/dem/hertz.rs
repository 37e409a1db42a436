use super::{hertz_normal_force, tile_overlap, DemParticles, DemWall};
use sph::pair;

/// Hertz contact between grains (normal force only), R* = R_a R_b / (R_a + R_b).
#[pair]
pub fn hertz_contact(a: &mut DemParticles, b: &DemParticles, k: &Pair) {
    let overlap = a.radius + b.radius - k.r;
    if overlap > 0.0 && k.r > 0.0 {
        let n = k.r_ab / k.r;
        let m_eff = a.m * b.m / (a.m + b.m);
        let r_eff = a.radius * b.radius / (a.radius + b.radius);
        let rate = 0.0 - dot(k.v_ab, n);
        let f = hertz_normal_force(overlap, rate, m_eff, r_eff, a.e_star, a.zeta);
        a.d_v += (f / a.m) * n;
    }
}

/// Hertz contact of a grain with a rigid wall: m* = m, R* = R, and E* = E / (1 - nu^2),
/// twice the grains' own.
#[pair]
pub fn hertz_wall_contact(a: &mut DemParticles, b: &DemWall, k: &Pair) {
    let overlap = tile_overlap(k.r_ab, b.normal, b.t1, b.t2, b.half, a.radius);
    if overlap > 0.0 {
        let rate = 0.0 - dot(a.v, b.normal);
        let f = hertz_normal_force(overlap, rate, a.m, a.radius, 2.0 * a.e_star, a.zeta);
        a.d_v += (f / a.m) * b.normal;
    }
}
