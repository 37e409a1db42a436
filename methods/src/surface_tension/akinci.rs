//! Akinci, Akinci & Teschner (2013): cohesion between liquid particles through a spline
//! C(r) that repels closer than h_c / 2 and attracts beyond, and a curvature force from
//! the differences of surface normals, both scaled by K_ab = 2 rho0 / (rho_a + rho_b),
//! which corrects for the missing neighbours of surface particles. The coefficient gamma
//! is not a physical surface tension: the droplet example measures the one it gives.
//! Their adhesion pulls liquid particles towards wall particles through a second spline
//! A(r), with its own coefficient beta: with the cohesion it sets the contact angle.

use crate::boundary::WallBoundary;
use crate::edac::EdacFluid;
use crate::wcsph::WcsphFluid;
use sph::{function, pair};

/// Akinci's surface normal n_a = h_c sum_b V_b grad_a W_ab (into the liquid, of length
/// about 1 at the surface and 0 inside).
#[pair]
pub fn akinci_normal(a: &mut (WcsphFluid, EdacFluid), b: &(WcsphFluid, EdacFluid), k: &Pair) {
    a.normal += a.cohesion_radius * b.m / b.rho * k.grad_w;
}

/// The wall's part of Akinci's normal, h_c sum_k V_k grad_a W_ak over the dummy wall
/// particles: a wall counts as liquid for the normal, so the liquid along it is no free
/// surface (whose curvature force would push it into the wall), and only the contact
/// line and the free surface have normals.
#[pair]
pub fn akinci_wall_normal(a: &mut (WcsphFluid, EdacFluid), b: &WallBoundary, k: &Pair) {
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

/// Akinci's adhesion to a wall: dv_a/dt += -beta Psi_k A(r) r_ak / r, with Psi_k = rho0 V_k
/// the wall particle's mass (a dummy wall particle has the fluid's rho0 dp^D). Over the
/// cohesion's support; zero closer than h_c / 2, where the wall's pressure keeps the
/// particles off.
#[pair]
pub fn akinci_adhesion(a: &mut (WcsphFluid, EdacFluid), b: &WallBoundary, k: &Pair) {
    if k.r > 0.0 && k.r < a.cohesion_radius {
        a.d_v -= a.adhesion * b.m * adhesion_spline(k.r, a.cohesion_radius, trace(identity()))
            / k.r
            * k.r_ab;
    }
}

/// Akinci's adhesion spline A(r) for support h_c: 0.007 / h_c^3.25 (-4 r^2 / h_c + 6 r - 2
/// h_c)^(1/4) on h_c / 2 < r <= h_c in 3D. In 2D the factor is the one that gives the
/// spline the same integral over its support, 13 / (1200 h_c^2.25) (as the cohesion's).
#[function]
pub fn adhesion_spline(r: Real, hc: Real, dimensions: Real) -> Real {
    let shape = -4.0 * r * r / hc + 6.0 * r - 2.0 * hc;
    let factor = if dimensions > 2.5 {
        0.007 / powf(hc, 3.25)
    } else {
        13.0 / (1200.0 * powf(hc, 2.25))
    };
    if 2.0 * r > hc && r <= hc && shape > 0.0 {
        factor * sqrt(sqrt(shape))
    } else {
        0.0
    }
}
