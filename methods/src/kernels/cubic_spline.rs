use sph::{function, kernel};
use std::f64::consts::PI;

/// Schoenberg M4 cubic spline: (2-q)^3/4 - (1-q)^3 (terms only where positive).
#[function]
pub fn cubic_spline_shape(q: Real) -> Real {
    powi(max(2.0 - q, 0.0), 3) / 4.0 - powi(max(1.0 - q, 0.0), 3)
}

#[function]
pub fn cubic_spline_derivative(q: Real) -> Real {
    -0.75 * powi(max(2.0 - q, 0.0), 2) + 3.0 * powi(max(1.0 - q, 0.0), 2)
}

kernel! {
    /// Schoenberg cubic spline, support 2h.
    pub struct CubicSpline {
        name: "cubic-spline", support: 2.0, sigma_2d: 10.0 / (7.0 * PI), sigma_3d: 1.0 / PI,
        shape: cubic_spline_shape, derivative: cubic_spline_derivative,
    }
}
