// `AdamiWallPressure` (the group of fields of `boundary`) is a macro, in textual scope.
use sph::system;

/// An elastic solid discretised in its initial configuration. The fields below the
/// elastic ones are the moving-wall view of the solid that a fluid sees; they are
/// allocated only in scenes that couple it to a fluid.
#[system]
pub struct TlsphSolid {
    #[position]
    pub x: Vector,
    #[velocity]
    pub v: Vector,
    /// The initial positions X, where every kernel is evaluated.
    #[reference]
    pub x0: Vector,
    /// Volume in the initial configuration.
    #[constant]
    pub vol: Real,
    /// 1 for a free particle, 0 for a clamped one (with `ClampedParticles`).
    #[constant]
    pub free: Real,
    /// Kernel correction L = (sum_b V_b grad0 W_ab (X_b - X_a)^T)^-1, computed once.
    #[aux]
    pub corr: Matrix,
    /// Deformation gradient F = sum_b V_b (x_b - x_a) (L_a grad0 W_ab)^T.
    #[aux]
    pub f: Matrix,
    /// The corrected first Piola-Kirchhoff stress over the density, P L / rho_s.
    #[aux]
    pub stress: Matrix,
    /// The mass a fluid sees: the fluid's reference density times `vol`.
    #[constant]
    pub m: Real,
    /// The moving wall's pressure and density (Adami's extrapolation), as a dummy wall's.
    #[include]
    pub pressure: AdamiWallPressure,
    /// The acceleration of the last evaluation, for the moving-wall pressure extrapolation
    /// (read before this evaluation's is known: zero at the start).
    #[aux(or_zero)]
    pub acc: Vector,
    /// Velocity damping (1/s), where the scene names `StructureDamping`.
    #[param(default = 0.0)]
    pub damping: Real,
    /// Density of the solid.
    #[param]
    pub rho_s: Real,
    /// Lame parameters lambda = E nu / ((1 + nu)(1 - 2 nu)), mu = E / (2 (1 + nu)).
    #[param]
    pub lambda: Real,
    #[param]
    pub mu: Real,
    /// Young's modulus, which scales the hourglass penalty.
    #[param]
    pub young: Real,
    /// Hourglass penalty coefficient (Ganzenmueller 2015), 0.01 to 0.1.
    #[param(default = 0.0)]
    pub alpha_hg: Real,
    /// Body force per unit mass.
    #[param(default = 0.0)]
    pub g: Vector,
}
