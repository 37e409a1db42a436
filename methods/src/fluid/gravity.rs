use crate::dem::DemParticles;
use crate::edac::EdacFluid;
use crate::tlsph::TlsphSolid;
use crate::wcsph::WcsphFluid;
use sph::update;

/// A uniform body force (the grains' too: it is the same formula).
#[update]
pub fn gravity(a: &mut (WcsphFluid, EdacFluid, TlsphSolid, DemParticles)) {
    a.d_v += a.g;
}
