use super::TlsphSolid;
use sph::{pair, update};

/// The sum whose inverse is the kernel correction: sum_b V_b grad0 W_ab (X_b - X_a)^T
/// (a setup pass: the initial configuration never changes).
#[pair]
pub fn kernel_correction_sums(a: &mut TlsphSolid, b: &TlsphSolid, k: &InitialPair) {
    a.corr -= b.vol * outer(k.grad_w, k.r_ab);
}

/// L = the inverse of the sums, so that a linear field's gradient is exact.
#[update]
pub fn kernel_correction(a: &mut TlsphSolid) {
    a.corr = inverse(a.corr);
}
