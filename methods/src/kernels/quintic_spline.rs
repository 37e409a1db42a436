use sph::{function, kernel};
use std::f64::consts::PI;

/// Schoenberg M6 quintic spline: (3-q)^5 - 6 (2-q)^5 + 15 (1-q)^5 (terms only where positive).
#[function]
pub fn quintic_spline_shape(q: Real) -> Real {
    powi(max(3.0 - q, 0.0), 5) - 6.0 * powi(max(2.0 - q, 0.0), 5)
        + 15.0 * powi(max(1.0 - q, 0.0), 5)
}

#[function]
pub fn quintic_spline_derivative(q: Real) -> Real {
    -5.0 * powi(max(3.0 - q, 0.0), 4) + 30.0 * powi(max(2.0 - q, 0.0), 4)
        - 75.0 * powi(max(1.0 - q, 0.0), 4)
}

kernel! {
    /// Schoenberg quintic spline, support 3h.
    pub struct QuinticSpline {
        name: "quintic-spline", support: 3.0, sigma_2d: 7.0 / (478.0 * PI), sigma_3d: 1.0 / (120.0 * PI),
        shape: quintic_spline_shape, derivative: quintic_spline_derivative,
    }
}
