//! The viscous flows' fluid (Taylor-Green vortex, cavity, channel). How a fluid scene is
//! assembled (schemes, options, walls) is the methods' own (`sph::methods::fluid::scheme`,
//! `wcsph::scheme`, `edac::scheme`, `boundary::scheme`), re-exported here.

use crate::methods::boundary::*;
use crate::methods::edac::*;
use crate::methods::fluid::transport_velocity_parameters;
use crate::methods::shifting::{ShiftingFluid, ShiftingParameters};
use crate::methods::wcsph::*;
use crate::{input, Handle, Kernel, Real, Result, Scene, Vector};

pub use crate::methods::boundary::add_wall;
pub use crate::methods::edac::add_edac;
pub use crate::methods::fluid::scheme::*;
pub use crate::methods::wcsph::{add_wcsph, TaitFluid};

/// The fluid of the viscous flows (Taylor-Green vortex, cavity, channel, a scene file's
/// `[flow]`): its lattice spacing, smoothing length, rest density, sound speed, largest
/// expected speed, viscosity and EDAC damping.
#[derive(Clone, Copy, Debug)]
pub struct ViscousFluid {
    pub spacing: f64,
    /// The rest density (the shipped flows' is 1).
    pub rho0: f64,
    pub h: f64,
    pub c0: f64,
    pub u_max: f64,
    pub nu: f64,
    pub edac_alpha: f64,
    /// The body force per unit mass (its first D components), for the `Gravity` term.
    pub body_force: [f64; 3],
}

/// Checks the flags every viscous flow shares.
pub fn check_viscous_flow(particles_per_side: usize, reynolds: f64, smoothing: f64) -> Result<()> {
    if particles_per_side < 4 {
        return input(format!(
            "--particles-per-side must be at least 4, got {particles_per_side}"
        ));
    }
    for (name, v) in [
        ("Reynolds number", reynolds),
        ("smoothing length factor", smoothing),
    ] {
        if !(v > 0.0 && v.is_finite()) {
            return input(format!("the {name} must be positive, got {v}"));
        }
    }
    Ok(())
}

/// Adds the fluid (EDAC or, by `terms.scheme`, WCSPH with the linear equation of state
/// p = c0^2 (rho - rho0) and summation density) at positions `x` with velocities `v` and
/// pressures `p`, and its passes (against `wall` if any). Returns its system index.
pub fn add_viscous_fluid<T: Real, const D: usize, K: Kernel>(
    scene: &mut Scene<T, D, K>,
    fluid: &ViscousFluid,
    x: Vec<Vector<T, D>>,
    v: Vec<Vector<T, D>>,
    p: &[f64],
    wall: Option<Handle<WallBoundary<T, D>>>,
    terms: &FluidTerms,
) -> usize {
    let (dp, h, c0) = (fluid.spacing, fluid.h, fluid.c0);
    let rho0 = fluid.rho0;
    let (p_tv, tv_time) = transport_velocity_parameters(rho0, c0, h, fluid.u_max);
    let shifting = ShiftingParameters::new::<K>(fluid.u_max, dp, h, D);
    match terms.scheme {
        Scheme::Edac => {
            let mut f = EdacFluid::<T, D>::new(x);
            f.v = v;
            f.p = p.iter().map(|p| T::of(*p)).collect();
            f.m = vec![T::of(rho0 * dp.powi(D as i32)); p.len()];
            f.rho0 = T::of(rho0);
            f.c0 = T::of(c0);
            f.nu_edac = T::of(alpha_viscosity(fluid.edac_alpha, h, c0));
            f.nu = T::of(fluid.nu);
            f.p_tv = T::of(p_tv);
            f.tv_time = T::of(tv_time);
            f.set_shifting(&shifting);
            f.g = Vector::from_fn(|k, _| T::of(fluid.body_force[k]));
            let f = scene.add("fluid", f);
            add_edac(scene, f, wall, terms);
            f.index
        }
        Scheme::Wcsph => {
            // The initial pressure through the masses, since the density is the kernel sum.
            let mut f = WcsphFluid::<T, D>::new(x);
            f.v = v;
            f.rho = p.iter().map(|p| T::of(rho0 + p / (c0 * c0))).collect();
            f.m = f
                .rho
                .iter()
                .map(|r| *r * T::of(dp.powi(D as i32)))
                .collect();
            f.rho0 = T::of(rho0);
            f.c0 = T::of(c0);
            f.gamma = T::one();
            f.nu = T::of(fluid.nu);
            f.p_tv = T::of(p_tv);
            f.tv_time = T::of(tv_time);
            f.set_shifting(&shifting);
            f.g = Vector::from_fn(|k, _| T::of(fluid.body_force[k]));
            let f = scene.add("fluid", f);
            add_wcsph(scene, f, wall, terms);
            f.index
        }
    }
}
