use crate::edac::EdacFluid;
use crate::tlsph::TlsphSolid;
use crate::wcsph::WcsphFluid;
use sph::update;

/// A uniform body force.
#[update]
pub fn gravity(a: &mut (WcsphFluid, EdacFluid, TlsphSolid)) {
    a.d_v += a.g;
}
