use super::TlsphSolid;
use crate::fluid::body_force_step;
use sph::step_limit;

/// A solid's step: the CFL condition on its P-wave, c = sqrt((lambda + 2 mu) / rho_s),
/// cfl h / (c + |v|), and the body force's bound.
#[step_limit]
pub fn solid_step(a: &TlsphSolid, k: &Step) -> Real {
    let c = sqrt((a.lambda + 2.0 * a.mu) / a.rho_s);
    let acoustic = k.cfl * k.h / (c + norm(a.v));
    min(acoustic, body_force_step(k.h, a.g, acoustic))
}
