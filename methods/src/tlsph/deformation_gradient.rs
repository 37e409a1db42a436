use super::TlsphSolid;
use sph::pair;

/// F_a = sum_b V_b (x_b - x_a) (L_a grad0 W_ab)^T: exact for any affine motion.
#[pair]
pub fn deformation_gradient(a: &mut TlsphSolid, b: &TlsphSolid, k: &InitialPair) {
    a.f += b.vol * outer(b.x - a.x, a.corr * k.grad_w);
}
