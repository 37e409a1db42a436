#![allow(unused_imports)] // (a macro that fails leaves its imports unused)
extern crate sph_runtime as sph;

/// A particle system needs a #[position] field.
#[sph::system]
pub struct Cloud {
    #[velocity]
    pub v: Vector,
    #[constant]
    pub m: Real,
}

fn main() {}
