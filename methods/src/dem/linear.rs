use super::{linear_normal_force, tile_overlap, DemParticles, DemWall};
use sph::pair;

/// Linear spring-dashpot contact between grains (normal force only).
#[pair]
pub fn linear_contact(a: &mut DemParticles, b: &DemParticles, k: &Pair) {
    let overlap = a.radius + b.radius - k.r;
    if overlap > 0.0 && k.r > 0.0 {
        let n = k.r_ab / k.r;
        let m_eff = a.m * b.m / (a.m + b.m);
        let f = linear_normal_force(overlap, 0.0 - dot(k.v_ab, n), m_eff, a.stiffness, a.zeta);
        a.d_v += (f / a.m) * n;
    }
}

/// Linear spring-dashpot contact of a grain with a wall (of infinite mass).
#[pair]
pub fn linear_wall_contact(a: &mut DemParticles, b: &DemWall, k: &Pair) {
    let overlap = tile_overlap(k.r_ab, b.normal, b.t1, b.t2, b.half, a.radius);
    if overlap > 0.0 {
        let f = linear_normal_force(overlap, 0.0 - dot(a.v, b.normal), a.m, a.stiffness, a.zeta);
        a.d_v += (f / a.m) * b.normal;
    }
}
