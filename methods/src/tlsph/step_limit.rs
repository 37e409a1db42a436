use super::TlsphSolid;
use sph::step_limit;

/// A solid's step: the CFL condition on its P-wave, c = sqrt((lambda + 2 mu) / rho_s),
/// cfl h / (c + |v|), and the body force's 0.25 sqrt(h / |g|).
#[step_limit]
pub fn solid_step(a: &TlsphSolid, k: &Step) -> Real {
    let c = sqrt((a.lambda + 2.0 * a.mu) / a.rho_s);
    let acoustic = k.cfl * k.h / (c + norm(a.v));
    let g = norm(a.g);
    let body = if g > 0.0 {
        0.25 * sqrt(k.h / g)
    } else {
        acoustic
    };
    min(acoustic, body)
}
