//! Friction with contact history (Cundall & Strack 1979): each contact keeps a tangential
//! spring, the slip its contact point has made since the contact began, so that a
//! grain at rest on a slope is held by the spring's force and does not creep. The force
//! is the spring's and a dashpot's, at most mu times the normal force of the scene's law
//! `L`; while the contact slides, the spring is held at the length that bound allows.

use super::{spin_rate, tile_overlap, DemParticles, DemWall, NormalForce};
use sph::function;

/// The tangential force of the spring `xi` (its part in the contact's tangent plane, so
/// that it turns with the contact) and the dashpot m* eta_t on the slip velocity `v_t`,
/// at most mu F_n.
#[function]
pub fn spring_force(
    xi: Vector,
    v_t: Vector,
    n: Vector,
    k_t: Real,
    normal_force: Real,
    m_eff: Real,
    eta_t: Real,
    mu: Real,
) -> Vector {
    let trial = (0.0 - k_t) * (xi - dot(xi, n) * n) - m_eff * eta_t * v_t;
    let bound = mu * max(normal_force, 0.0);
    min(1.0, bound / max(norm(trial), 1e-30)) * trial
}

/// The spring's rate: the slip velocity, plus a relaxation at the rate eta_t towards the
/// spring in the tangent plane no longer than the Coulomb bound allows (mu F_n / k_t).
/// While the contact sticks that is only the normal part's decay; while it slides the
/// spring stays at the bound (beyond it by v_t / eta_t), so that it holds the grain as
/// soon as the slip stops.
#[function]
pub fn spring_rate(
    xi: Vector,
    v_t: Vector,
    n: Vector,
    k_t: Real,
    normal_force: Real,
    eta_t: Real,
    mu: Real,
) -> Vector {
    let tangent = xi - dot(xi, n) * n;
    let allowed = mu * max(normal_force, 0.0) / max(k_t, 1e-30);
    let held = min(1.0, allowed / max(norm(tangent), 1e-30)) * tangent;
    v_t + eta_t * (held - xi)
}

grain_contact_term! {
    /// Friction between grains with contact history. The tangential stiffness is the
    /// normal contact's tangent stiffness (the linear law's k, or Hertz's
    /// 2 E* sqrt(R* delta)) times `stiffness_ratio`.
    fn spring_friction(a, b, k, n, m_eff, r_eff, f_n) {
        let slip = k.v_ab - (a.radius * a.spin + b.radius * b.spin) * n;
        let v_t = slip - dot(slip, n) * n;
        let delta = a.radius + b.radius - k.r;
        let k_t = a.stiffness_ratio * (a.stiffness + 2.0 * a.e_star * sqrt(r_eff * delta));
        let xi = a.spring[b];
        let f_t = spring_force(xi, v_t, n, k_t, f_n, m_eff, a.eta_t, a.mu);
        a.d_v += f_t / a.m;
        a.d_spin += spin_rate((0.0 - a.radius) * n, f_t, a.inertia);
        a.d_spring[b] += spring_rate(xi, v_t, n, k_t, f_n, a.eta_t, a.mu);
    }
}

wall_contact_term! {
    /// Friction of a grain on a wall with contact history (twice the grains' E*, R* = R).
    fn wall_spring_friction(a, b, k, n, f_n) {
        let slip = a.v - a.radius * (a.spin * n);
        let v_t = slip - dot(slip, n) * n;
        let delta = tile_overlap(k.r_ab, b.normal, b.t1, b.t2, b.half, a.radius);
        let k_t = a.stiffness_ratio * (a.stiffness + 4.0 * a.e_star * sqrt(a.radius * delta));
        let xi = a.wall_spring[b];
        let f_t = spring_force(xi, v_t, n, k_t, f_n, a.m, a.eta_t, a.mu);
        a.d_v += f_t / a.m;
        a.d_spin += spin_rate((0.0 - a.radius) * n, f_t, a.inertia);
        a.d_wall_spring[b] += spring_rate(xi, v_t, n, k_t, f_n, a.eta_t, a.mu);
    }
}
