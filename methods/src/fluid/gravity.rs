use crate::edac::EdacFluid;
use crate::wcsph::WcsphFluid;
use sph::update;

/// A uniform body force.
#[update]
pub fn gravity(a: &mut (WcsphFluid, EdacFluid)) {
    a.d_v += a.g;
}
