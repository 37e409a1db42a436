use super::WcsphFluid;
use sph::update;

/// A uniform body force.
#[update]
pub fn gravity(a: &mut WcsphFluid) {
    a.d_v += a.g;
}
