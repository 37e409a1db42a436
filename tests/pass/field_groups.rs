extern crate sph_runtime as sph;
use sph::{field_group, system};
use sph_methods::boundary::AdamiPressureExtrapolation;
use sph_methods::kernels::WendlandC2;
use sph_methods::AdamiWallPressure;

/// A group of a user's own, and the built-in group of Adami's wall pressure, included in
/// a user's wall; the built-in extrapolation then serves that wall.
#[field_group]
pub struct Heat {
    /// Temperature.
    #[state]
    pub temp: Real,
    #[param(default = 1.0)]
    pub conductivity: Real,
}

#[system]
pub struct HotWall {
    #[position]
    pub x: Vector,
    #[include]
    pub pressure: AdamiWallPressure,
    #[param(default = 0.0)]
    pub g: Vector,
    #[include]
    pub heat: Heat,
}

fn main() {
    let mut scene = sph::Scene::<f64, 2, WendlandC2>::new(0.1).unwrap();
    let mut wall = HotWall::<f64, 2>::new(vec![]);
    wall.temp = vec![];
    wall.rho0 = 1000.0;
    wall.conductivity = 2.0;
    let w = scene.add("wall", wall);
    scene.update(w, (AdamiPressureExtrapolation,));
}
