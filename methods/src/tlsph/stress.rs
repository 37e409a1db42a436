use super::TlsphSolid;
use sph::update;

/// St. Venant-Kirchhoff: E = (F^T F - I) / 2, S = lambda tr(E) I + 2 mu E, P = F S;
/// stored as P L / rho_s for the momentum balance.
#[update]
pub fn st_venant_kirchhoff_stress(a: &mut TlsphSolid) {
    let e = 0.5 * (transpose(a.f) * a.f - identity());
    let s = a.lambda * trace(e) * identity() + 2.0 * a.mu * e;
    a.stress = (1.0 / a.rho_s) * (a.f * s * a.corr);
}
