use super::TlsphSolid;
use sph::pair;

/// The hourglass penalty of Ganzenmueller (2015): each particle's F predicts where its
/// neighbour should be (x_a - x_b = F X_ab); the error along the pair, from both ends,
/// pulls the pair back with a spring of stiffness alpha E V_a V_b W0 / |X_ab|^2.
#[pair]
pub fn hourglass_penalty(a: &mut TlsphSolid, b: &TlsphSolid, k: &InitialPair) {
    if k.r > 0.0 {
        let x_ab = a.x - b.x;
        let d = norm(x_ab);
        let n = x_ab / d;
        let err_a = dot(a.f * k.r_ab - x_ab, n);
        let err_b = dot(b.f * k.r_ab - x_ab, n);
        let s = 0.5 * a.alpha_hg * a.young * b.vol * k.w / (k.r * k.r * a.rho_s);
        a.d_v += s * (err_a + err_b) * n;
    }
}
