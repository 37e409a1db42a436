use super::DemParticles;
use sph::update;

/// Background damping of the grains' velocities, -c v (c = `damping`, 1/s): it takes the
/// energy out of a pile that the contacts' own damping leaves (slow collective motion).
#[update]
pub fn velocity_damping(a: &mut DemParticles) {
    a.d_v -= a.damping * a.v;
}

/// The same for their spin.
#[update]
pub fn spin_damping(a: &mut DemParticles) {
    a.d_spin -= a.damping * a.spin;
}
