extern crate sph_runtime as sph;
use sph::{function, pair, update};
use sph_methods::boundary::WallBoundary;
use sph_methods::wcsph::WcsphFluid;

/// The forms a formula may take: locals (mutable ones too), if / else, comparisons and
/// logic, integer literals where reals are expected, the maths library, a user function,
/// several system types on either side, and the debug option.
#[function]
pub fn squared(x: Real) -> Real {
    x * x
}

#[pair(debug)]
pub fn many_forms(a: &mut WcsphFluid, b: &(WcsphFluid, WallBoundary), k: &Pair) {
    let mut q = k.r / k.h;
    if q > 1 && q < 2.0 {
        q = 2 - q;
    } else {
        q *= 0.5;
    }
    let n = k.r_ab / max(k.r, 1e-12);
    a.d_v += b.m * squared(q) * powi(q, 3) * n - 0.5 * outer(n, n) * k.grad_w;
    a.d_rho -= b.m * dot(k.v_ab, k.grad_w);
}

#[update]
pub fn tait(a: &mut WcsphFluid) {
    a.p = a.rho0 * a.c0 * a.c0 / a.gamma * (powf(a.rho / a.rho0, a.gamma) - 1);
}

fn main() {}
