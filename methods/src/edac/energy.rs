/// The acoustic energy per unit volume of EDAC's pressure, p^2 / (2 rho0 c0^2): EDAC
/// evolves the pressure rather than deriving it from the density, so its compression is
/// that of linear acoustics.
pub fn acoustic_energy_density(p: f64, rho0: f64, c0: f64) -> f64 {
    p * p / (2.0 * rho0 * c0 * c0)
}
