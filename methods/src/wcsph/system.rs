use sph::system;

/// A weakly compressible fluid. Fields used only by optional terms (`rho_sum` by summation
/// density, `grad_rho` and `correction` by Antuono's diffusion) are allocated only in
/// scenes that name those terms.
#[system]
pub struct WcsphFluid {
    #[position]
    pub x: Vector,
    #[velocity]
    pub v: Vector,
    #[state]
    pub rho: Real,
    #[constant]
    pub m: Real,
    #[aux]
    pub p: Real,
    /// Kernel sum of the masses (summation density), before it replaces `rho`.
    #[aux]
    pub rho_sum: Real,
    /// Sum of (rho_b - rho_a) V_b grad W: the raw density gradient.
    #[aux]
    pub grad_rho_raw: Vector,
    /// Sum of V_b grad W (x) r_ba, whose inverse renormalises gradients.
    #[aux]
    pub correction: Matrix,
    /// Renormalised density gradient (Antuono's density diffusion).
    #[aux]
    pub grad_rho: Vector,
    /// Reference density.
    #[param]
    pub rho0: Real,
    /// Artificial sound speed.
    #[param]
    pub c0: Real,
    /// Exponent of the Tait equation (7 for water, 1 in TrixiParticles' dam break).
    #[param]
    pub gamma: Real,
    /// Background pressure.
    #[param]
    pub p_bg: Real,
    /// Monaghan viscosity coefficients.
    #[param]
    pub alpha: Real,
    #[param]
    pub beta: Real,
    /// Density diffusion coefficient.
    #[param]
    pub delta: Real,
    /// Body force per unit mass.
    #[param]
    pub g: Vector,
}
