//! The force laws, shared by the grain-grain and grain-wall terms: each takes the overlap
//! delta, its rate d(delta)/dt and the effective mass m* (and radius R*) of the contact.
//! The normal force is a law of the `NormalForce` family, so that each contact term is
//! written once for every law (`Contact<LinearLaw>`, `Contact<HertzLaw>`).

use sph::{function, law};

law! {
    /// The normal force of a contact: from the overlap delta, its rate d(delta)/dt, the
    /// contact's effective mass m* and radius R*, and the grain's stiffness (of the linear
    /// law), effective modulus E* (of Hertz's) and damping ratio zeta.
    pub trait NormalForce(
        overlap: Real,
        rate: Real,
        m_eff: Real,
        r_eff: Real,
        stiffness: Real,
        e_star: Real,
        zeta: Real,
    ) -> Real;
}

/// The linear spring-dashpot law.
pub type LinearLaw = linear_normal_force;
/// Hertz's law.
pub type HertzLaw = hertz_normal_force;

/// Linear spring-dashpot: stiffness delta + c_n d(delta)/dt with c_n = 2 zeta sqrt(m* stiffness).
/// No tensile cut-off: the force may pull at the very end of a contact, which is what makes
/// the rebound speed exactly e times the impact speed.
#[function(law = NormalForce)]
pub fn linear_normal_force(
    overlap: Real,
    rate: Real,
    m_eff: Real,
    r_eff: Real,
    stiffness: Real,
    e_star: Real,
    zeta: Real,
) -> Real {
    stiffness * overlap + 2.0 * zeta * sqrt(m_eff * stiffness) * rate
}

/// Hertz: 4/3 E* sqrt(R*) delta^(3/2), damped as Tsuji et al. (1992) with the constant of
/// Antypov & Elliott (2011): 2 sqrt(5/6) zeta sqrt(m* S_n) d(delta)/dt, where
/// S_n = 2 E* sqrt(R* delta) is the contact's tangent stiffness.
#[function(law = NormalForce)]
pub fn hertz_normal_force(
    overlap: Real,
    rate: Real,
    m_eff: Real,
    r_eff: Real,
    stiffness: Real,
    e_star: Real,
    zeta: Real,
) -> Real {
    let root = sqrt(r_eff * overlap);
    4.0 / 3.0 * e_star * root * overlap
        + 1.8257418583505538 * zeta * sqrt(2.0 * m_eff * e_star * root) * rate
}

/// Coulomb friction, regularised at small slip (no contact history): against the
/// tangential velocity v_t of the contact point, m* eta_t |v_t|, at most mu F_n.
#[function]
pub fn coulomb_friction(
    v_t: Vector,
    normal_force: Real,
    m_eff: Real,
    eta_t: Real,
    mu: Real,
) -> Vector {
    let slip = norm(v_t);
    let force = min(m_eff * eta_t * slip, mu * max(normal_force, 0.0));
    (0.0 - force / max(slip, 1e-30)) * v_t
}

/// The rate of a grain's spin matrix from a force f at the contact point d (from the
/// centre): the torque d x f as the skew matrix f d^T - d f^T, over the moment of inertia.
#[function]
pub fn spin_rate(d: Vector, f: Vector, inertia: Real) -> Matrix {
    (1.0 / inertia) * (outer(f, d) - outer(d, f))
}

/// Rolling resistance (the constant directional torque of Ai et al. 2011), regularised as
/// the friction is: against the relative spin W_rel, I eta_t |omega_rel| at most
/// mu_r R* F_n, as the rate of the spin matrix. |omega_rel|^2 = tr(W_rel^T W_rel) / 2.
#[function]
pub fn rolling_rate(
    w_rel: Matrix,
    normal_force: Real,
    r_eff: Real,
    inertia: Real,
    eta_t: Real,
    mu_r: Real,
) -> Matrix {
    let omega = sqrt(0.5 * trace(transpose(w_rel) * w_rel));
    let torque = min(
        inertia * eta_t * omega,
        mu_r * r_eff * max(normal_force, 0.0),
    );
    (0.0 - torque / (inertia * max(omega, 1e-30))) * w_rel
}

/// A grain's overlap with a wall tile (r_ab from the tile's centre to the grain's), or 0
/// where the grain's centre is behind the plane or projects outside the tile.
#[function]
pub fn tile_overlap(
    r_ab: Vector,
    normal: Vector,
    t1: Vector,
    t2: Vector,
    half: Real,
    radius: Real,
) -> Real {
    let d = dot(r_ab, normal);
    let o = r_ab - d * normal;
    let mut overlap = 0.0;
    if d > 0.0 && abs(dot(o, t1)) <= half && abs(dot(o, t2)) <= half {
        overlap = radius - d;
    }
    overlap
}
