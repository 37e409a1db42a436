//! Rolling resistance with contact history: the elastic-plastic spring-dashpot of Ai et
//! al. (2011). Each contact keeps a rolling spring, the grains' relative rotation since
//! the contact began (as a skew matrix, as the spin is), whose torque -k_r theta holds a
//! grain at rest on a slope; with a dashpot I eta_t on the relative spin, at most
//! mu_r R* F_n of the scene's law `L`, the spring held at that bound while the contact
//! rolls. k_r = 2.25 mu_r^2 R*^2 k_n (Ai et al.'s eq. 21), k_n the normal contact's
//! tangent stiffness.

use super::{tile_overlap, DemParticles, DemWall, NormalForce};
use sph::function;

/// The size of a skew matrix's rotation, sqrt(tr(W^T W) / 2) (|omega| for a spin).
#[function]
pub fn rotation_size(w: Matrix) -> Real {
    sqrt(0.5 * trace(transpose(w) * w))
}

/// The rolling torque (as a matrix, as `spin_rate` takes torques) of the spring `theta`
/// and the dashpot I eta_t on the relative spin `w_rel`, at most mu_r R* F_n.
#[function]
pub fn rolling_spring_torque(
    theta: Matrix,
    w_rel: Matrix,
    k_r: Real,
    normal_force: Real,
    r_eff: Real,
    inertia: Real,
    eta_t: Real,
    mu_r: Real,
) -> Matrix {
    let trial = (0.0 - k_r) * theta - inertia * eta_t * w_rel;
    let bound = mu_r * r_eff * max(normal_force, 0.0);
    min(1.0, bound / max(rotation_size(trial), 1e-30)) * trial
}

/// The rolling spring's rate: the relative spin, plus a relaxation at the rate eta_t to
/// the spring no longer than the bound allows (mu_r R* F_n / k_r): the same rule as the
/// tangential spring's (`spring_rate`).
#[function]
pub fn rolling_spring_rate(
    theta: Matrix,
    w_rel: Matrix,
    k_r: Real,
    normal_force: Real,
    r_eff: Real,
    eta_t: Real,
    mu_r: Real,
) -> Matrix {
    let allowed = mu_r * r_eff * max(normal_force, 0.0) / max(k_r, 1e-30);
    let held = min(1.0, allowed / max(rotation_size(theta), 1e-30));
    w_rel + (eta_t * (held - 1.0)) * theta
}

grain_contact_term! {
    /// Rolling resistance between grains with contact history.
    fn rolling_spring(a, b, k, n, m_eff, r_eff, f_n) {
        let delta = a.radius + b.radius - k.r;
        let k_n = a.stiffness + 2.0 * a.e_star * sqrt(r_eff * delta);
        let k_r = 2.25 * a.mu_r * a.mu_r * r_eff * r_eff * k_n;
        let w_rel = a.spin - b.spin;
        let theta = a.roll[b];
        let torque = rolling_spring_torque(theta, w_rel, k_r, f_n, r_eff, a.inertia, a.eta_t, a.mu_r);
        a.d_spin += (1.0 / a.inertia) * torque;
        a.d_roll[b] += rolling_spring_rate(theta, w_rel, k_r, f_n, r_eff, a.eta_t, a.mu_r);
    }
}

wall_contact_term! {
    /// Rolling resistance of a grain on a wall with contact history (R* = R, twice the
    /// grains' E*).
    fn wall_rolling_spring(a, b, k, n, f_n) {
        let delta = tile_overlap(k.r_ab, b.normal, b.t1, b.t2, b.half, a.radius);
        let k_n = a.stiffness + 4.0 * a.e_star * sqrt(a.radius * delta);
        let k_r = 2.25 * a.mu_r * a.mu_r * a.radius * a.radius * k_n;
        let theta = a.wall_roll[b];
        let torque = rolling_spring_torque(theta, a.spin, k_r, f_n, a.radius, a.inertia, a.eta_t, a.mu_r);
        a.d_spin += (1.0 / a.inertia) * torque;
        a.d_wall_roll[b] += rolling_spring_rate(theta, a.spin, k_r, f_n, a.radius, a.eta_t, a.mu_r);
    }
}
