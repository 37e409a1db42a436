use sph::{function, kernel};
use std::f64::consts::PI;

/// Wendland C2: (1 - q/2)^4 (2q + 1).
#[function]
pub fn wendland_c2_shape(q: Real) -> Real {
    powi(max(1.0 - 0.5 * q, 0.0), 4) * (2.0 * q + 1.0)
}

#[function]
pub fn wendland_c2_derivative(q: Real) -> Real {
    -5.0 * q * powi(max(1.0 - 0.5 * q, 0.0), 3)
}

/// f'(q) / q: the gradient without a division by r.
#[function]
pub fn wendland_c2_derivative_over_q(q: Real) -> Real {
    -5.0 * powi(max(1.0 - 0.5 * q, 0.0), 3)
}

/// Wendland C4: (1 - q/2)^6 (35 q^2 / 12 + 3q + 1).
#[function]
pub fn wendland_c4_shape(q: Real) -> Real {
    powi(max(1.0 - 0.5 * q, 0.0), 6) * (35.0 / 12.0 * q * q + 3.0 * q + 1.0)
}

#[function]
pub fn wendland_c4_derivative(q: Real) -> Real {
    -14.0 / 3.0 * q * (1.0 + 2.5 * q) * powi(max(1.0 - 0.5 * q, 0.0), 5)
}

#[function]
pub fn wendland_c4_derivative_over_q(q: Real) -> Real {
    -14.0 / 3.0 * (1.0 + 2.5 * q) * powi(max(1.0 - 0.5 * q, 0.0), 5)
}

kernel! {
    /// Wendland C2, support 2h.
    pub struct WendlandC2 {
        name: "wendland-c2", support: 2.0, sigma_2d: 7.0 / (4.0 * PI), sigma_3d: 21.0 / (16.0 * PI),
        shape: wendland_c2_shape, derivative: wendland_c2_derivative,
        derivative_over_q: wendland_c2_derivative_over_q,
    }
}

kernel! {
    /// Wendland C4, support 2h.
    pub struct WendlandC4 {
        name: "wendland-c4", support: 2.0, sigma_2d: 9.0 / (4.0 * PI), sigma_3d: 495.0 / (256.0 * PI),
        shape: wendland_c4_shape, derivative: wendland_c4_derivative,
        derivative_over_q: wendland_c4_derivative_over_q,
    }
}
