//! How a TLSPH solid joins a scene: its material and derived constants (Lame's
//! parameters, the P-wave speed), its passes in order, its energies, and its two-way
//! coupling to a WCSPH fluid.

use super::*;
use crate::fluid::Gravity;
use sph::{input, Handle, Kernel, Real, Result, Scene, Vector};

/// A St. Venant-Kirchhoff material.
#[derive(Clone, Copy, Debug)]
pub struct ElasticMaterial {
    pub density: f64,
    pub young: f64,
    pub poisson: f64,
}

impl ElasticMaterial {
    pub fn check(&self) -> Result<()> {
        let positive = |v: f64| v > 0.0 && v.is_finite();
        if !(positive(self.density) && positive(self.young)) {
            return input(format!(
                "a material needs a positive density and Young's modulus, got {} kg/m^3 and {} Pa",
                self.density, self.young
            ));
        }
        if !(self.poisson > -1.0 && self.poisson < 0.5) {
            return input(format!(
                "Poisson's ratio must lie in (-1, 0.5), got {}",
                self.poisson
            ));
        }
        Ok(())
    }
    /// Lame's lambda and mu.
    pub fn lame(&self) -> (f64, f64) {
        let (e, nu) = (self.young, self.poisson);
        (
            e * nu / ((1.0 + nu) * (1.0 - 2.0 * nu)),
            e / (2.0 * (1.0 + nu)),
        )
    }
}

/// What a solid is made of and how it is held.
pub struct SolidSpec<T: Real, const D: usize> {
    pub positions: Vec<Vector<T, D>>,
    /// Clamped particles (fixed in place); none for a free body.
    pub clamped: Vec<bool>,
    pub spacing: f64,
    pub material: ElasticMaterial,
    pub gravity: [f64; D],
    /// Hourglass penalty coefficient (0: no term).
    pub hourglass: f64,
}

/// Adds a TLSPH solid and its passes: the kernel correction once, then per evaluation the
/// deformation gradient, the stress, the momentum balance (with the hourglass penalty
/// where named), gravity and the clamp. The fluid coupling is added by the scene that
/// holds a fluid.
pub fn add_solid<T: Real, const D: usize, K: Kernel>(
    scene: &mut Scene<T, D, K>,
    name: &str,
    spec: SolidSpec<T, D>,
) -> Result<Handle<TlsphSolid<T, D>>> {
    spec.material.check()?;
    if !(spec.hourglass >= 0.0 && spec.hourglass.is_finite()) {
        return input(format!(
            "the hourglass coefficient must be zero or positive, got {}",
            spec.hourglass
        ));
    }
    let n = spec.positions.len();
    let mut solid = TlsphSolid::new(spec.positions.clone());
    solid.x0 = spec.positions;
    solid.vol = vec![T::of(spec.spacing.powi(D as i32)); n];
    let (lambda, mu) = spec.material.lame();
    solid.rho_s = T::of(spec.material.density);
    solid.lambda = T::of(lambda);
    solid.mu = T::of(mu);
    solid.young = T::of(spec.material.young);
    solid.alpha_hg = T::of(spec.hourglass);
    solid.g = Vector::from_fn(|k, _| T::of(spec.gravity[k]));
    let clamped = spec.clamped.iter().any(|&c| c);
    if clamped {
        if spec.clamped.len() != n {
            return input(format!(
                "{} clamp flags for {n} particles of `{name}`",
                spec.clamped.len()
            ));
        }
        solid.free = spec
            .clamped
            .iter()
            .map(|&c| if c { T::zero() } else { T::one() })
            .collect();
    }
    let h = scene.add(name, solid);
    scene.setup_pairs(h, h, (KernelCorrectionSums,));
    scene.setup_update(h, (KernelCorrection,));
    scene.step_limit(h, SolidStep);
    scene.pairs(h, h, (DeformationGradient,));
    scene.update(h, (StVenantKirchhoffStress,));
    // The solid's mass is rho_s V0 (it has no per-particle `m`).
    scene.add_energy(h, "kinetic", |s: &TlsphSolid<T, D>, i| {
        0.5 * s.rho_s.f64() * s.vol[i].f64() * s.v[i].norm_squared().f64()
    });
    scene.add_energy(h, "potential", |s: &TlsphSolid<T, D>, i| {
        -s.rho_s.f64() * s.vol[i].f64() * s.g.dot(&s.x[i]).f64()
    });
    scene.add_energy(h, "elastic", |s: &TlsphSolid<T, D>, i| {
        let mut f = [0.0; 9];
        for (c, v) in f.iter_mut().take(D * D).enumerate() {
            *v = s.f[i][(c / D, c % D)].f64();
        }
        s.vol[i].f64()
            * super::st_venant_kirchhoff_energy(&f[..D * D], D, s.lambda.f64(), s.mu.f64())
    });
    if spec.hourglass > 0.0 {
        scene.pairs(h, h, (StructureMomentum, HourglassPenalty));
    } else {
        scene.pairs(h, h, (StructureMomentum,));
    }
    if clamped {
        scene.update(h, (Gravity, ClampedParticles));
    } else {
        scene.update(h, (Gravity,));
    }
    Ok(h)
}

/// Couples a solid both ways to a WCSPH fluid: the solid's wall pressure from the fluid
/// (Adami's extrapolation; with `moving`, his moving-wall term, which needs the solid's
/// acceleration kept by a last pass), the fluid against the solid, the solid against the
/// fluid, and the clamp again, after the fluid's force. The solid's view as a wall (the
/// fluid's equation of state, the mass of the fluid its volume holds at rho0) is taken
/// from the fluid. Call after both systems' own passes.
pub fn couple_to_wcsph<T: Real, const D: usize, K: Kernel>(
    scene: &mut Scene<T, D, K>,
    s: Handle<TlsphSolid<T, D>>,
    f: Handle<crate::wcsph::WcsphFluid<T, D>>,
    moving: bool,
    clamped: bool,
) {
    use crate::boundary::{AdamiPressureExtrapolation, AdamiPressureSums};
    use crate::fluid::PressureGradient;
    use crate::wcsph::Continuity;
    let (rho0, c0, gamma) = {
        let fluid = scene.get(f);
        (fluid.rho0, fluid.c0, fluid.gamma)
    };
    let solid = scene.get_mut(s);
    solid.m = solid
        .vol
        .iter()
        .map(|v| T::of(rho0.f64() * v.f64()))
        .collect();
    (solid.rho0, solid.c0, solid.gamma) = (rho0, c0, gamma);
    scene.pairs(s, f, (AdamiPressureSums,));
    if moving {
        scene.update(s, (MovingWallPressureExtrapolation,));
    } else {
        scene.update(s, (AdamiPressureExtrapolation,));
    }
    scene.pairs(f, s, (Continuity, PressureGradient));
    scene.pairs(s, f, (FluidPressureOnStructure,));
    match (moving, clamped) {
        (true, true) => scene.update(s, (ClampedParticles, RecordAcceleration)),
        (true, false) => scene.update(s, (RecordAcceleration,)),
        (false, true) => scene.update(s, (ClampedParticles,)),
        (false, false) => {}
    }
}
