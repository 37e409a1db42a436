//! Field names as a formula's symbols (upper case) compile without warnings from the
//! generated code, and formulas read a vector's component and a matrix's entry.
#![deny(warnings)]
extern crate sph_runtime as sph;
use sph::{pair, system, update};

#[system]
pub struct Heat {
    #[position]
    pub x: Vector,
    #[state]
    pub E: Real,
    #[aux]
    pub Q: Vector,
    #[aux]
    pub M: Matrix,
    #[constant]
    pub m: Real,
    #[param]
    pub K: Real,
}

#[pair]
pub fn conduction(a: &mut Heat, b: &Heat, k: &Pair) {
    a.d_E += a.K * b.m * (a.E - b.E) * k.dw;
    a.Q += b.E * k.grad_w;
}

#[update]
pub fn components(a: &mut Heat) {
    a.M = outer(a.Q, a.Q);
    a.d_E += a.Q[0] * a.M[(0, 1)] - a.Q[1];
}

fn main() {}
