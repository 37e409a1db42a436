//! Rolling resistance: a torque against the grains' relative spin, bounded by mu_r R* F_n
//! with the normal force of the scene's contact law `L`. It stands for the contact's
//! finite size, which a sphere's point contact lacks: without it spheres on a slope roll
//! away and a heap spreads flat.

use super::{rolling_rate, tile_overlap, DemParticles, DemWall, NormalForce};

grain_contact_term! {
    /// Rolling resistance between grains.
    fn rolling_resistance(a, b, k, n, m_eff, r_eff, f_n) {
        a.d_spin += rolling_rate(a.spin - b.spin, f_n, r_eff, a.inertia, a.eta_t, a.mu_r);
    }
}

wall_contact_term! {
    /// Rolling resistance of a grain on a wall tile.
    fn wall_rolling_resistance(a, b, k, n, f_n) {
        a.d_spin += rolling_rate(a.spin, f_n, a.radius, a.inertia, a.eta_t, a.mu_r);
    }
}
