//! Mirroring (Tafuni, Dominguez, Vacondio & Crespo 2018): a zone particle at x, a distance
//! d behind the face, takes the fluid's values at its mirror point x_m = x + 2 d n inside
//! the domain (n the face's inward normal), extrapolated back to x:
//!   f(x) = f_m + grad f_m . (x - x_m),
//! where f_m and grad f_m solve the first-order corrected SPH interpolation over the fluid
//! neighbours b of the mirror point (V_b = m_b / rho_b, W and its gradient at x_m - x_b):
//!   sum_b V_b f_b [W, grad W] = [[sum V W, sum V (x_b - x_m) W], [sum V grad W,
//!   sum V grad W (x_b - x_m)^T]] [f_m, grad f_m].
//! Where the matrix is near singular (a mirror point with a thin neighbourhood), or with
//! the zeroth-order variant, f(x) is the Shepard average at the mirror point. A value the
//! zone prescribes (a reference not left free: `free_rho`, `free_p`, `free_v`) is taken
//! from the reference instead; a zone particle whose mirror point sees no fluid takes its
//! references. Tafuni's inflow prescribes the velocity and extrapolates the pressure and
//! density; the outflow prescribes the pressure and extrapolates the velocity.

use crate::edac::EdacFluid;
use crate::wcsph::WcsphFluid;
use sph::{field_group, pair, update};

/// What a zone particle needs to mirror the fluid: the face and its order, the mirror
/// point, and the kernel sums there. A fluid that is no mirroring zone allocates none of it.
#[field_group]
pub struct Mirroring {
    /// A point of the zone's face and its inward unit normal.
    #[param(default = 0.0)]
    pub face_point: Vector,
    #[param(default = 0.0)]
    pub face_normal: Vector,
    /// 1: first order (value and gradient); 0: zeroth order (the Shepard average).
    #[param(default = 1.0)]
    pub mirror_order: Real,
    /// The mirror point x + 2 d n.
    #[aux]
    pub x_mirror: Vector,
    /// The corrected interpolation's matrix: sum V W, sum V (x_b - x_m) W, sum V grad W,
    /// sum V (x_b - x_m) grad W^T.
    #[aux]
    pub mirror_w: Real,
    #[aux]
    pub mirror_xw: Vector,
    #[aux]
    pub mirror_gw: Vector,
    #[aux]
    pub mirror_xgw: Matrix,
    /// Its right-hand sides: sum V f W and sum V f grad W of the density, the pressure and
    /// the velocity (rows: the velocity's components).
    #[aux]
    pub mirror_rho_w: Real,
    #[aux]
    pub mirror_rho_gw: Vector,
    #[aux]
    pub mirror_p_w: Real,
    #[aux]
    pub mirror_p_gw: Vector,
    #[aux]
    pub mirror_v_w: Vector,
    #[aux]
    pub mirror_v_gw: Matrix,
}

/// The mirror point of a zone particle: as far in front of the face as it is behind.
#[update]
pub fn mirror_point(a: &mut (WcsphFluid, EdacFluid)) {
    let behind = dot(a.face_point - a.x, a.face_normal);
    a.x_mirror = a.x + 2.0 * behind * a.face_normal;
}

/// The fluid's kernel sums at the mirror point (a = zone particle, b = fluid neighbour of
/// its mirror point).
#[pair]
pub fn mirror_sums(
    a: &mut (WcsphFluid, EdacFluid),
    b: &(WcsphFluid, EdacFluid),
    k: &PairAt<x_mirror>,
) {
    let vol = b.m / b.rho;
    let towards = -k.r_ab;
    let vw = vol * k.w;
    let vgw = vol * k.grad_w;
    a.mirror_w += vw;
    a.mirror_xw += vw * towards;
    a.mirror_gw += vgw;
    a.mirror_xgw += outer(towards, vgw);
    a.mirror_rho_w += b.rho * vw;
    a.mirror_rho_gw += b.rho * vgw;
    a.mirror_p_w += b.p * vw;
    a.mirror_p_gw += b.p * vgw;
    a.mirror_v_w += vw * b.v;
    a.mirror_v_gw += outer(b.v, vgw);
}

/// A zone particle's state from its mirror point: the first-order extrapolation (the
/// zeroth where the correction is near singular or not asked for), or the references
/// where the zone prescribes them or the mirror point sees no fluid.
#[update]
pub fn mirror_state(a: &mut (WcsphFluid, EdacFluid)) {
    let mut rho = a.rho_ref;
    let mut p = a.p_ref;
    let mut v = a.v_ref;
    if a.mirror_w > 0.0 {
        let w = a.mirror_w;
        rho = a.mirror_rho_w / w;
        p = a.mirror_p_w / w;
        v = a.mirror_v_w / w;
        // The first row gives f_m = (sum V f W - grad f . sum V (x_b - x_m) W) / sum V W;
        // what is left for the gradients is the Schur complement s.
        let s = transpose(a.mirror_xgw) - outer(a.mirror_gw, a.mirror_xw / w);
        if a.mirror_order > 0.5 && abs(det(s)) > 0.001 {
            let si = inverse(s);
            let back = a.x - a.x_mirror;
            let g_rho = si * (a.mirror_rho_gw - a.mirror_gw * (a.mirror_rho_w / w));
            rho = (a.mirror_rho_w - dot(a.mirror_xw, g_rho)) / w + dot(g_rho, back);
            let g_p = si * (a.mirror_p_gw - a.mirror_gw * (a.mirror_p_w / w));
            p = (a.mirror_p_w - dot(a.mirror_xw, g_p)) / w + dot(g_p, back);
            // The velocity's gradient, row k the gradient of component k.
            let g_v =
                transpose(si * (transpose(a.mirror_v_gw) - outer(a.mirror_gw, a.mirror_v_w / w)));
            v = (a.mirror_v_w - g_v * a.mirror_xw) / w + g_v * back;
        }
        if a.free_rho < 0.5 {
            rho = a.rho_ref;
        }
        if a.free_p < 0.5 {
            p = a.p_ref;
        }
        if a.free_v < 0.5 {
            v = a.v_ref;
        }
    }
    a.rho = rho;
    a.p = p;
    a.v = v;
}
