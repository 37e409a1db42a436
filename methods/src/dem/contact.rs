//! The normal contact of the scene's law `L`: between grains, R* = R_a R_b / (R_a + R_b)
//! and m* = m_a m_b / (m_a + m_b); against a rigid wall, m* = m, R* = R and twice the
//! grains' E* (E / (1 - nu^2)).

use super::{tile_overlap, DemParticles, DemWall, NormalForce};

grain_contact_term! {
    /// The normal force between grains.
    fn contact(a, b, k, n, m_eff, r_eff, f_n) {
        a.d_v += (f_n / a.m) * n;
    }
}

wall_contact_term! {
    /// The normal force of a grain on a wall tile.
    fn wall_contact(a, b, k, n, f_n) {
        a.d_v += (f_n / a.m) * n;
    }
}
