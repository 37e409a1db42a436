//! Kernels: W integrates to 1 over its support, and dW/dr matches a finite difference of W;
//! on both backends, the kernel sums of a pair loop match W and grad W evaluated here.

use sph::integrators::Backend;
use sph::kernel::KernelAt;
use sph::methods::kernels::*;
use sph::{Kernel, Real, Scene, Vector};

use crate::common;

/// Kernel sums over the neighbours: the Shepard sum and the gradient sum.
#[sph::system]
pub struct Lattice {
    #[position]
    pub x: Vector,
    #[constant]
    pub vol: Real,
    #[aux]
    pub sum_w: Real,
    #[aux]
    pub sum_grad_w: Vector,
}

#[sph::pair]
fn kernel_sums(a: &mut Lattice, b: &Lattice, k: &Pair) {
    a.sum_w += b.vol * k.w;
    a.sum_grad_w += b.vol * k.grad_w;
}

/// A jittered 2D lattice at h = 1.3 dp: every particle's sums, as the backend computes
/// them in its pair loop (the kernel's generated WGSL on the GPU), against W and dW/dr
/// evaluated in f64 here.
fn kernel_sums_match<T: Real, K: Kernel>(backend: Backend) {
    let dp = 0.1;
    let h = 1.3 * dp;
    let mut rng = sph::setups::Random::new(99);
    let x: Vec<Vector<f64, 2>> = (0..15 * 15)
        .map(|i| {
            let (a, b) = ((i % 15) as f64, (i / 15) as f64);
            Vector::<f64, 2>::new(a + 0.3 * rng.uniform(), b + 0.3 * rng.uniform()) * dp
        })
        .collect();
    let mut l = Lattice::<T, 2>::new(x.iter().map(|p| p.map(T::of)).collect());
    l.vol = vec![T::of(dp * dp); x.len()];
    let mut scene = Scene::<T, 2, K>::new(h).unwrap();
    let hl = scene.add("lattice", l);
    scene.pairs(hl, hl, (KernelSums,));
    common::evaluate(&mut scene, backend);
    let k = KernelAt::<K, f64>::new(h, 2);
    let l = scene.get(hl);
    let scale_w = k.w(0.0) * dp * dp;
    let scale_g = scale_w / h;
    for i in 0..x.len() {
        let (mut w, mut g) = (0.0, Vector::<f64, 2>::zeros());
        for p in &x {
            let r_ab = x[i] - p;
            let r = r_ab.norm();
            if r < K::SUPPORT * h {
                w += dp * dp * k.w(r);
                if r > 1e-9 * h {
                    g += r_ab * (dp * dp * k.dw(r) / r);
                }
            }
        }
        let got_g = Vector::<f64, 2>::new(l.sum_grad_w[i][0].f64(), l.sum_grad_w[i][1].f64());
        // f32 on the GPU: a few ulps of the largest term per neighbour.
        let tol = if T::NAME == "f32" { 1e-5 } else { 1e-12 };
        assert!(
            (l.sum_w[i].f64() - w).abs() < tol * scale_w * 10.0,
            "{} {backend:?}: particle {i}: sum W {} vs {w}",
            K::NAME,
            l.sum_w[i]
        );
        assert!(
            (got_g - g).norm() < tol * scale_g * 10.0,
            "{} {backend:?}: particle {i}: sum grad W {got_g:?} vs {g:?}",
            K::NAME
        );
    }
}

fn kernel_sums_on_the_backend_match_the_kernels<T: Real>(backend: Backend) {
    kernel_sums_match::<T, CubicSpline>(backend);
    kernel_sums_match::<T, QuinticSpline>(backend);
    kernel_sums_match::<T, WendlandC2>(backend);
    kernel_sums_match::<T, WendlandC4>(backend);
}

on_both_backends!(kernel_sums_on_the_backend_match_the_kernels);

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
                // grad W's factor, with or without a division of its own.
                let (a, b) = (k.dw_over_r(r), k.dw(r) / r);
                assert!(
                    (a - b).abs() <= 1e-12 * (k.w(0.0) / (h * h)),
                    "{} in {dim}D: dW/dr / r at r = {r}: {a} vs {b}",
                    K::NAME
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

/// The neighbour counts `Scene::prepare` requires (the kernel's lattice requirement), as
/// the doc of `kernel::lattice_requirement` states them.
#[test]
fn lattice_requirements_are_as_documented() {
    use sph::kernel::lattice_requirement;
    use sph::methods::kernels::{CubicSpline, QuinticSpline, WendlandC2, WendlandC4};
    assert_eq!(lattice_requirement::<WendlandC2>(2), (0.95, 9));
    assert_eq!(lattice_requirement::<WendlandC2>(3), (0.95, 27));
    assert_eq!(lattice_requirement::<WendlandC4>(2), (1.0, 9));
    assert_eq!(lattice_requirement::<WendlandC4>(3), (1.05, 33));
    assert_eq!(lattice_requirement::<CubicSpline>(2), (0.75, 9));
    assert_eq!(lattice_requirement::<CubicSpline>(3), (0.8, 19));
    assert_eq!(lattice_requirement::<QuinticSpline>(2), (0.65, 9));
    assert_eq!(lattice_requirement::<QuinticSpline>(3), (0.7, 33));
}
