//! Akinci, Akinci & Teschner (2013): cohesion between liquid particles through a spline
//! C(r) that repels closer than h_c / 2 and attracts beyond, and a curvature force from
//! the differences of surface normals, both scaled by K_ab = 2 rho0 / (rho_a + rho_b),
//! which corrects for the missing neighbours of surface particles. The coefficient gamma
//! is not a physical surface tension: the droplet example measures the one it gives.

use crate::edac::EdacFluid;
use crate::wcsph::WcsphFluid;
use sph::{function, pair};

/// Akinci's surface normal n_a = h_c sum_b V_b grad_a W_ab (into the liquid, of length
/// about 1 at the surface and 0 inside).
#[pair]
pub fn akinci_normal(a: &mut (WcsphFluid, EdacFluid), b: &(WcsphFluid, EdacFluid), k: &Pair) {
    a.normal += a.cohesion_radius * b.m / b.rho * k.grad_w;
}

/// dv_a/dt += -gamma K_ab (m_b C(r) r_ab / r + n_a - n_b): cohesion and curvature.
#[pair]
pub fn akinci_surface_tension(
    a: &mut (WcsphFluid, EdacFluid),
    b: &(WcsphFluid, EdacFluid),
    k: &Pair,
) {
    let correction = 2.0 * a.rho0 / (a.rho + b.rho);
    let mut force = a.normal - b.normal;
    if k.r > 0.0 && k.r < a.cohesion_radius {
        force += b.m * cohesion_spline(k.r, a.cohesion_radius, trace(identity())) / k.r * k.r_ab;
    }
    a.d_v -= a.cohesion * correction * force;
}

/// Akinci's spline C(r) for support h_c: (h_c - r)^3 r^3 beyond h_c / 2, 2 (h_c - r)^3 r^3
/// - h_c^6 / 64 within, times 32 / (pi h_c^9) in 3D. In 2D the factor is the one that gives
/// the spline the same integral over its support, 25280 / (627 pi h_c^8) (the paper gives
/// only the 3D one).
#[function]
pub fn cohesion_spline(r: Real, hc: Real, dimensions: Real) -> Real {
    let s = (hc - r) * (hc - r) * (hc - r) * r * r * r;
    let hc3 = hc * hc * hc;
    let shape = if 2.0 * r > hc {
        s
    } else {
        2.0 * s - hc3 * hc3 / 64.0
    };
    let factor = if dimensions > 2.5 {
        32.0 / (3.141592653589793 * hc3 * hc3 * hc3)
    } else {
        25280.0 / (627.0 * 3.141592653589793 * hc3 * hc3 * hc * hc)
    };
    factor * shape
}
