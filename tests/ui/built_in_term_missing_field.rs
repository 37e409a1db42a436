#![allow(unused_imports)] // (a macro that fails leaves its imports unused)
extern crate sph_runtime as sph;
use sph::system;
use sph_methods::fluid::PressureGradient;
use sph_methods::kernels::WendlandC2;

/// A user's fluid without the pressure that the built-in pressure gradient reads: the
/// scene that names the term for it says which field is missing.
#[system]
pub struct Sand {
    #[position]
    pub x: Vector,
    #[velocity]
    pub v: Vector,
    #[constant]
    pub m: Real,
    #[state]
    pub rho: Real,
}

fn main() {
    let mut scene = sph::Scene::<f64, 2, WendlandC2>::new(0.1).unwrap();
    let sand = scene.add("sand", Sand::<f64, 2>::new(vec![]));
    scene.pairs(sand, sand, (PressureGradient,));
}
