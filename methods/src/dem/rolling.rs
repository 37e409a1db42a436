//! Rolling resistance: a torque against the grains' relative spin, bounded by mu_r R* F_n
//! with the normal force of the scene's contact law (one term per law, as friction). It
//! stands for the contact's finite size, which a sphere's point contact lacks: without it
//! spheres on a slope roll away and a heap spreads flat.

use super::{
    hertz_normal_force, linear_normal_force, rolling_rate, tile_overlap, DemParticles, DemWall,
};
use sph::pair;

#[pair]
pub fn linear_rolling_resistance(a: &mut DemParticles, b: &DemParticles, k: &Pair) {
    let overlap = a.radius + b.radius - k.r;
    if overlap > 0.0 && k.r > 0.0 {
        let rate = 0.0 - dot(k.v_ab, k.r_ab / k.r);
        let m_eff = a.m * b.m / (a.m + b.m);
        let r_eff = a.radius * b.radius / (a.radius + b.radius);
        let f_n = linear_normal_force(overlap, rate, m_eff, a.stiffness, a.zeta);
        a.d_spin += rolling_rate(a.spin - b.spin, f_n, r_eff, a.inertia, a.eta_t, a.mu_r);
    }
}

#[pair]
pub fn linear_wall_rolling_resistance(a: &mut DemParticles, b: &DemWall, k: &Pair) {
    let overlap = tile_overlap(k.r_ab, b.normal, b.t1, b.t2, b.half, a.radius);
    if overlap > 0.0 {
        let rate = 0.0 - dot(a.v, b.normal);
        let f_n = linear_normal_force(overlap, rate, a.m, a.stiffness, a.zeta);
        a.d_spin += rolling_rate(a.spin, f_n, a.radius, a.inertia, a.eta_t, a.mu_r);
    }
}

#[pair]
pub fn hertz_rolling_resistance(a: &mut DemParticles, b: &DemParticles, k: &Pair) {
    let overlap = a.radius + b.radius - k.r;
    if overlap > 0.0 && k.r > 0.0 {
        let rate = 0.0 - dot(k.v_ab, k.r_ab / k.r);
        let m_eff = a.m * b.m / (a.m + b.m);
        let r_eff = a.radius * b.radius / (a.radius + b.radius);
        let f_n = hertz_normal_force(overlap, rate, m_eff, r_eff, a.e_star, a.zeta);
        a.d_spin += rolling_rate(a.spin - b.spin, f_n, r_eff, a.inertia, a.eta_t, a.mu_r);
    }
}

#[pair]
pub fn hertz_wall_rolling_resistance(a: &mut DemParticles, b: &DemWall, k: &Pair) {
    let overlap = tile_overlap(k.r_ab, b.normal, b.t1, b.t2, b.half, a.radius);
    if overlap > 0.0 {
        let rate = 0.0 - dot(a.v, b.normal);
        let f_n = hertz_normal_force(overlap, rate, a.m, a.radius, 2.0 * a.e_star, a.zeta);
        a.d_spin += rolling_rate(a.spin, f_n, a.radius, a.inertia, a.eta_t, a.mu_r);
    }
}
