use super::TlsphSolid;
use sph::update;

/// Clamped particles (free = 0) keep their initial position: their acceleration is
/// removed after every other term (they start at rest).
#[update]
pub fn clamped_particles(a: &mut TlsphSolid) {
    a.d_v = a.free * a.d_v;
}
