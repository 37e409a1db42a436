//! Kernels: W integrates to 1 over its support, and dW/dr matches a finite difference of W.

use sph::kernel::KernelAt;
use sph::methods::kernels::*;
use sph::Kernel;

/// Midpoint quadrature of W over the plane (2D) or space (3D), in polar/spherical shells.
fn integral<K: Kernel>(dim: usize, h: f64) -> f64 {
    let k = KernelAt::<K, f64>::new(h, dim);
    let radius = K::SUPPORT * h;
    let n = 20_000;
    let dr = radius / n as f64;
    (0..n)
        .map(|i| {
            let r = (i as f64 + 0.5) * dr;
            let shell = if dim == 2 {
                2.0 * std::f64::consts::PI * r
            } else {
                4.0 * std::f64::consts::PI * r * r
            };
            k.w(r) * shell * dr
        })
        .sum()
}

fn check<K: Kernel>() {
    for dim in [2, 3] {
        for h in [0.37, 1.0, 2.5] {
            let i = integral::<K>(dim, h);
            assert!(
                (i - 1.0).abs() < 1e-3,
                "{} in {dim}D, h = {h}: integral {i}",
                K::NAME
            );
            let k = KernelAt::<K, f64>::new(h, dim);
            let radius = K::SUPPORT * h;
            for s in 1..40 {
                let r = radius * s as f64 / 40.0;
                let eps = 1e-6 * h;
                let fd = (k.w(r + eps) - k.w(r - eps)) / (2.0 * eps);
                let scale = k.w(0.0) / h;
                assert!(
                    (fd - k.dw(r)).abs() < 1e-6 * scale,
                    "{} in {dim}D: dW/dr at r = {r}: {} vs finite difference {fd}",
                    K::NAME,
                    k.dw(r)
                );
            }
            assert_eq!(
                k.w(radius * 1.0001),
                0.0,
                "{} vanishes outside its support",
                K::NAME
            );
        }
    }
}

#[test]
fn cubic_spline() {
    check::<CubicSpline>();
}
#[test]
fn quintic_spline() {
    check::<QuinticSpline>();
}
#[test]
fn wendland_c2() {
    check::<WendlandC2>();
}
#[test]
fn wendland_c4() {
    check::<WendlandC4>();
}
