use crate::edac::EdacFluid;
use crate::wcsph::WcsphFluid;
use sph::{function, step_limit};

/// A body force's bound on the step, 0.25 sqrt(h / |g|) (Monaghan 1992), or `otherwise`
/// where there is no body force. Fluids and solids share it.
#[function]
pub fn body_force_step(h: Real, g: Vector, otherwise: Real) -> Real {
    let magnitude = norm(g);
    if magnitude > 0.0 {
        0.25 * sqrt(h / magnitude)
    } else {
        otherwise
    }
}

/// A fluid's step (Monaghan 1992; as TrixiParticles' `calculate_dt`): the acoustic CFL
/// condition cfl h / (c0 + |v|), the body force's bound, and the viscous 0.125 h^2 / nu,
/// with nu the larger of the physical viscosity and the artificial one's equivalent
/// alpha h c0 / 8.
#[step_limit]
pub fn fluid_step(a: &(WcsphFluid, EdacFluid), k: &Step) -> Real {
    let acoustic = k.cfl * k.h / (a.c0 + norm(a.v));
    let body = body_force_step(k.h, a.g, acoustic);
    let nu = max(a.nu, a.alpha * k.h * a.c0 / 8.0);
    let viscous = if nu > 0.0 {
        0.125 * k.h * k.h / nu
    } else {
        acoustic
    };
    min(acoustic, min(body, viscous))
}
