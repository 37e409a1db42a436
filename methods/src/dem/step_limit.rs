use super::DemParticles;
use sph::step_limit;

/// No grain travels more than cfl h in one step. It binds only for very fast grains: the
/// contact time bounds the step otherwise (`dem::step_size`).
#[step_limit]
pub fn grain_travel(a: &DemParticles, k: &Step) -> Real {
    k.cfl * k.h / norm(a.v)
}
