//! The fields of a fluid's interface, which both fluids include and only scenes with
//! surface tension allocate.

use sph::field_group;

#[field_group]
pub struct Interface {
    /// The phase's colour (Morris's continuum surface force): 1 in the liquid, 0 in the
    /// fluid around it.
    #[constant]
    pub colour: Real,
    /// The surface normal: the colour gradient (Morris), or Akinci's h_c sum_b V_b grad W.
    #[aux]
    pub normal: Vector,
    /// n / |n| where |n| is large enough to trust, zero elsewhere (Morris).
    #[aux]
    pub unit_normal: Vector,
    /// The sums of the curvature: of V_b (n_a - n_b) . grad W and of V_b (r_b - r_a) .
    /// grad W (over the neighbours with trusted normals), whose ratio times the dimension
    /// is the curvature.
    #[aux]
    pub curvature_sum: Real,
    #[aux]
    pub curvature_weight: Real,
    /// On a free surface: the Shepard sums of the trusted neighbours' curvatures, sum_b
    /// V_b W_ab kappa_b and sum_b V_b W_ab, whose ratio is the curvature the force uses.
    #[aux]
    pub mean_curvature_sum: Real,
    #[aux]
    pub mean_curvature_weight: Real,
    /// Morris: the surface tension sigma (N/m in 3D, N in 2D), and the colour-gradient
    /// magnitude above which a normal is trusted (0.01 / h, Morris 2000; 0.1 / h on a free
    /// surface).
    #[param]
    pub sigma: Real,
    #[param]
    pub normal_threshold: Real,
    /// Akinci: the cohesion coefficient gamma, and the cohesion's support radius h_c.
    #[param]
    pub cohesion: Real,
    #[param]
    pub cohesion_radius: Real,
    /// Akinci: the adhesion coefficient beta, of the pull towards walls.
    #[param]
    pub adhesion: Real,
}
