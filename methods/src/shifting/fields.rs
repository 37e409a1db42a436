//! The fields of particle shifting, which both fluids include and only scenes that name
//! shifting allocate.

use sph::field_group;

#[field_group]
pub struct Shifting {
    /// sum_b V_b (1 + R (W_ab / W(dp))^n) grad_a W_ab: the gradient of the particle
    /// concentration, with Sun et al.'s anti-clustering weight.
    #[aux]
    pub shift_sum: Vector,
    /// -sum_b V_b r_ab . grad_a W_ab: the divergence of position, the dimension where the
    /// kernel's support is full and less at a free surface.
    #[aux]
    pub position_divergence: Real,
    /// sum_b V_b grad_a W_ab, which points into the fluid at a free surface.
    #[aux]
    pub concentration_gradient: Vector,
    /// How many wall particles lie within the kernel (free-surface flows only): a particle
    /// near a wall does not shift. Zero in a scene without walls, where no pass counts.
    #[aux(or_zero)]
    pub wall_neighbours: Real,
    /// How many neighbours lie at the free surface (free-surface flows only).
    #[aux]
    pub surface_neighbours: Real,
    /// The shifting velocity the particle moves with on top of its own.
    #[aux]
    pub shift_velocity: Vector,
    /// U_max R^2 / h: Sun et al.'s CFL Ma (2h)^2 per step, a step being CFL h / c0 (their
    /// 2h is the kernel's support radius R).
    #[param]
    pub shift_coefficient: Real,
    /// The largest shifting speed.
    #[param]
    pub shift_limit: Real,
    /// The kernel's value at the particle spacing, W(dp).
    #[param]
    pub kernel_at_spacing: Real,
    /// The divergence of position below which a particle is at the free surface.
    #[param]
    pub surface_divergence: Real,
}
