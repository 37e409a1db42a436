/// The internal energy per unit mass the Tait equation of state stores, e(rho) = the
/// integral of p / rho^2 from rho0 to rho, with p = B ((rho / rho0)^gamma - 1) + p_bg and
/// B = rho0 c0^2 / gamma: the work the pressure did compressing the particle.
pub fn tait_internal_energy(rho: f64, rho0: f64, c0: f64, gamma: f64, p_bg: f64) -> f64 {
    let b = rho0 * c0 * c0 / gamma;
    let r = rho / rho0;
    let power = if (gamma - 1.0).abs() < 1e-12 {
        r.ln()
    } else {
        (r.powf(gamma - 1.0) - 1.0) / (gamma - 1.0)
    };
    b / rho0 * (power + 1.0 / r - 1.0) + p_bg * (1.0 / rho0 - 1.0 / rho)
}
