//! The continuum surface force (Brackbill et al. 1992, in SPH by Morris 2000): a colour c
//! (1 in the liquid, 0 in the fluid around it), its gradient n = grad c (a band a kernel
//! wide about the interface), the curvature kappa = -div(n / |n|) from the trusted normals
//! only, and the force per unit volume sigma kappa n, whose integral across the interface
//! is the Young-Laplace pressure jump sigma kappa.

use crate::edac::EdacFluid;
use crate::wcsph::WcsphFluid;
use sph::{pair, step_limit, update};

/// n_a = sum_b V_b (c_b - c_a) grad_a W_ab: zero away from the interface.
#[pair]
pub fn colour_gradient(a: &mut (WcsphFluid, EdacFluid), b: &(WcsphFluid, EdacFluid), k: &Pair) {
    a.normal += b.m / b.rho * (b.colour - a.colour) * k.grad_w;
}

/// n / |n| where |n| exceeds the threshold (Morris's 0.01 / h), zero where the normal is
/// too short to give a direction.
#[update]
pub fn trusted_unit_normal(a: &mut (WcsphFluid, EdacFluid)) {
    let length = norm(a.normal);
    if length > a.normal_threshold {
        a.unit_normal = a.normal / length;
    } else {
        a.unit_normal = 0.0 * a.normal;
    }
}

/// The divergence of the unit normal over the neighbours whose normals are trusted,
/// renormalised by the same sum's divergence of position (which is the dimension where
/// the support is full): Morris's correction for a band of trusted normals that covers
/// only part of the kernel.
#[pair]
pub fn curvature_sums(a: &mut (WcsphFluid, EdacFluid), b: &(WcsphFluid, EdacFluid), k: &Pair) {
    if dot(b.unit_normal, b.unit_normal) > 0.5 {
        let vb = b.m / b.rho;
        a.curvature_sum += vb * dot(a.unit_normal - b.unit_normal, k.grad_w);
        a.curvature_weight -= vb * dot(k.r_ab, k.grad_w);
    }
}

/// dv_a/dt += sigma kappa n_a / rho_a with kappa = -div(n / |n|), where the particle's own
/// normal is trusted.
#[update]
pub fn continuum_surface_force(a: &mut (WcsphFluid, EdacFluid)) {
    if dot(a.unit_normal, a.unit_normal) > 0.5 && a.curvature_weight > 0.0 {
        let curvature = trace(identity()) * a.curvature_sum / a.curvature_weight;
        a.d_v += a.sigma * curvature / a.rho * a.normal;
    }
}

/// The capillary step, 0.25 sqrt(rho0 h^3 / (2 pi sigma)) (Brackbill et al. 1992): the
/// period of the shortest capillary wave the particles resolve.
#[step_limit]
pub fn capillary_step(a: &(WcsphFluid, EdacFluid), k: &Step) -> Real {
    0.25 * sqrt(a.rho0 * k.h * k.h * k.h / (6.283185307179586 * a.sigma))
}
