//! Coulomb friction at the contact point, bounded by mu times the normal force of the
//! scene's contact law `L`, turning the grains.

use super::{coulomb_friction, spin_rate, tile_overlap, DemParticles, DemWall, NormalForce};

grain_contact_term! {
    /// Friction between grains. The contact point moves at v_a - v_b - (R_a W_a + R_b W_b) n,
    /// n from b to a.
    fn friction(a, b, k, n, m_eff, r_eff, f_n) {
        let slip = k.v_ab - (a.radius * a.spin + b.radius * b.spin) * n;
        let f_t = coulomb_friction(slip - dot(slip, n) * n, f_n, m_eff, a.eta_t, a.mu);
        a.d_v += f_t / a.m;
        a.d_spin += spin_rate((0.0 - a.radius) * n, f_t, a.inertia);
    }
}

wall_contact_term! {
    /// Friction of a grain on a wall tile.
    fn wall_friction(a, b, k, n, f_n) {
        let slip = a.v - a.radius * (a.spin * n);
        let f_t = coulomb_friction(slip - dot(slip, n) * n, f_n, a.m, a.eta_t, a.mu);
        a.d_v += f_t / a.m;
        a.d_spin += spin_rate((0.0 - a.radius) * n, f_t, a.inertia);
    }
}
