//! Morris's continuum surface force on a free surface (a drop in vacuum): no particles
//! stand for the fluid outside, so the colour gradient is the liquid's side of Morris's
//! band only, and the curvature comes from a band one-sided and a layer or two thick.
//!
//! - The force: where the liquid has no neighbours, the symmetric pressure gradient acts
//!   as if the missing ones held -p_a (which makes p = 0 at the surface). Holding p =
//!   sigma kappa there instead adds (p_a + 2 sigma kappa - p_a) / rho_a times the
//!   liquid's colour gradient: 2 sigma kappa n / rho, twice Morris's force on the
//!   liquid's half of his band.
//! - The curvature: Morris's renormalisation divides by the divergence of position over the
//!   trusted neighbours, which is isotropic only in a band as wide as the kernel. A free
//!   surface trusts a thin band along the surface, whose divergence of position is nearly
//!   all tangential, and the curvature came out 1.75 times too large. Only the tangential
//!   parts count here (the unit normal's derivative along its own normal is zero).
//! - The curvature each particle uses is the Shepard mean of its trusted neighbours', so
//!   that the layers under the surface, whose normals are too short to trust, carry their
//!   part of the force.

use crate::edac::EdacFluid;
use crate::wcsph::WcsphFluid;
use sph::{pair, update};

/// n_a = sum_b V_b grad_a W_ab, the gradient of the liquid's kernel sum: zero inside,
/// pointing into the liquid at its surface.
#[pair]
pub fn free_surface_colour_gradient(
    a: &mut (WcsphFluid, EdacFluid),
    b: &(WcsphFluid, EdacFluid),
    k: &Pair,
) {
    a.normal += b.m / b.rho * k.grad_w;
}

/// The curvature sums over the trusted neighbours, in the surface's tangent plane only:
/// sum_b V_b P (n_a - n_b) . grad W and sum_b V_b P (r_b - r_a) . grad W, with P = I - n_a
/// n_a^T. Their ratio times D - 1 is the curvature.
#[pair]
pub fn surface_curvature_sums(
    a: &mut (WcsphFluid, EdacFluid),
    b: &(WcsphFluid, EdacFluid),
    k: &Pair,
) {
    if dot(b.unit_normal, b.unit_normal) > 0.5 {
        let vb = b.m / b.rho;
        let dn = a.unit_normal - b.unit_normal;
        let along_normal = dot(a.unit_normal, k.grad_w);
        a.curvature_sum += vb * (dot(dn, k.grad_w) - dot(a.unit_normal, dn) * along_normal);
        a.curvature_weight -=
            vb * (dot(k.r_ab, k.grad_w) - dot(a.unit_normal, k.r_ab) * along_normal);
    }
}

/// The Shepard sums of the trusted neighbours' curvatures (the particle's own included):
/// sum_b V_b W_ab kappa_b and sum_b V_b W_ab.
#[pair]
pub fn mean_curvature_sums(a: &mut (WcsphFluid, EdacFluid), b: &(WcsphFluid, EdacFluid), k: &Pair) {
    if dot(b.unit_normal, b.unit_normal) > 0.5 && b.curvature_weight > 0.0 {
        let vb = b.m / b.rho * k.w;
        let curvature = (trace(identity()) - 1.0) * b.curvature_sum / b.curvature_weight;
        a.mean_curvature_sum += vb * curvature;
        a.mean_curvature_weight += vb;
    }
}

/// dv_a/dt += 2 sigma kappa n_a / rho_a, kappa the mean of the trusted neighbours'.
#[update]
pub fn free_surface_force(a: &mut (WcsphFluid, EdacFluid)) {
    if a.mean_curvature_weight > 0.0 {
        let curvature = a.mean_curvature_sum / a.mean_curvature_weight;
        a.d_v += 2.0 * a.sigma * curvature / a.rho * a.normal;
    }
}
