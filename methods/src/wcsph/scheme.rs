//! The passes of a WCSPH fluid, in order, from the options of `fluid::scheme`, and the
//! Tait fluid's parameters.

use super::*;
use crate::boundary::{add_wall, WallBoundary};
use crate::fluid::*;
use crate::shifting::add_shifting;
use sph::{Handle, Kernel, Real, Scene, Vector};

/// The passes of a WCSPH fluid (and its walls, if any).
pub fn add_wcsph<T: Real, const D: usize, K: Kernel>(
    scene: &mut Scene<T, D, K>,
    f: Handle<WcsphFluid<T, D>>,
    w: Option<Handle<WallBoundary<T, D>>>,
    t: &FluidTerms,
) {
    add_wcsph_state(scene, f, w, t);
    add_wcsph_motion(scene, f, w, &[], t);
}

/// The first half of `add_wcsph`: the step limit, the density (summation) and the
/// pressure, the walls' state and Antuono's density gradient, what a scene's other systems
/// may read before the fluid moves (the open boundaries' zones take their state from it).
pub(crate) fn add_wcsph_state<T: Real, const D: usize, K: Kernel>(
    scene: &mut Scene<T, D, K>,
    f: Handle<WcsphFluid<T, D>>,
    w: Option<Handle<WallBoundary<T, D>>>,
    t: &FluidTerms,
) {
    scene.step_limit(f, FluidStep);
    if t.density == DensityModel::Summation {
        scene.pairs(f, f, (SummationDensity,));
        if let Some(w) = w {
            scene.pairs(f, w, (SummationDensity,));
        }
        scene.update(f, (UseSummationDensity,));
    }
    scene.update(f, (TaitEquationOfState,));
    scene.add_energy(f, "compressive", |s: &WcsphFluid<T, D>, i| {
        s.m[i].f64()
            * super::tait_internal_energy(
                s.rho[i].f64(),
                s.rho0.f64(),
                s.c0.f64(),
                s.gamma.f64(),
                s.p_bg.f64(),
            )
    });
    if let Some(w) = w {
        add_wall(scene, w, f, t.no_slip, t.clip_negative_wall_pressure);
    }
    if diffusion(t) == DensityDiffusion::Antuono {
        scene.pairs(f, f, (DensityGradientSums,));
        scene.update(f, (RenormalisedDensityGradient,));
    }
}

/// Summation density has no continuity equation, hence nothing to diffuse.
fn diffusion(t: &FluidTerms) -> DensityDiffusion {
    if t.density == DensityModel::Summation {
        DensityDiffusion::None
    } else {
        t.diffusion
    }
}

/// The second half of `add_wcsph`: the transport velocity (its background pressure over
/// the walls and `neighbours`, systems of the same fluid whose density is known by now),
/// the continuity equation, the pressure gradient, the viscosities, the diffusion and
/// gravity.
pub(crate) fn add_wcsph_motion<T: Real, const D: usize, K: Kernel>(
    scene: &mut Scene<T, D, K>,
    f: Handle<WcsphFluid<T, D>>,
    w: Option<Handle<WallBoundary<T, D>>>,
    neighbours: &[Handle<WcsphFluid<T, D>>],
    t: &FluidTerms,
) {
    let continuity = t.density != DensityModel::Summation;
    let diffusion = diffusion(t);
    add_transport_velocity(scene, f, w, neighbours, t);
    add_shifting(scene, f, w, t.shifting, t.transport_velocity);
    use DensityDiffusion as Dd;
    let (mc, an) = (diffusion == Dd::MolteniColagrossi, diffusion == Dd::Antuono);
    fused_pairs!(scene, f, f, []
        { continuity => Continuity }
        { _ => PressureGradient }
        { t.artificial_viscosity => MonaghanViscosity }
        { mc => DensityDiffusionMolteniColagrossi, an => DensityDiffusionAntuono });
    // The physical viscosity and the transport-velocity stress of WCSPH scenes in a pass
    // of their own (EDAC fuses them; WCSPH's combinations are many already).
    let (morris, adami) = viscosity_flags(t);
    fused_pairs!(scene, f, f, []
        { morris => MorrisViscosity, adami => AdamiViscosity }
        { t.transport_velocity => TransportVelocityStress });
    if let Some(w) = w {
        fused_pairs!(scene, f, w, []
            { continuity => Continuity }
            { _ => PressureGradient }
            { morris => MorrisViscosity, adami => AdamiViscosity });
    }
    if t.gravity {
        scene.update(f, (Gravity,));
    }
}

/// The Tait equation's parameters of a WCSPH fluid.
#[derive(Clone, Copy, Debug)]
pub struct TaitFluid {
    pub rho0: f64,
    pub c0: f64,
    pub gamma: f64,
}

impl TaitFluid {
    /// A WCSPH fluid at `x` with the pressure `p(x)`: the density from the inverse Tait
    /// equation, and a mass that keeps each particle's volume at `volume`.
    pub fn fluid<T: Real, const D: usize>(
        &self,
        x: Vec<Vector<T, D>>,
        volume: f64,
        p: impl Fn(&Vector<T, D>) -> f64,
    ) -> WcsphFluid<T, D> {
        let p: Vec<f64> = x.iter().map(p).collect();
        self.fluid_at_pressures(x, volume, &p)
    }

    /// As `fluid`, with particle i's pressure `p[i]` (one per particle).
    pub fn fluid_at_pressures<T: Real, const D: usize>(
        &self,
        x: Vec<Vector<T, D>>,
        volume: f64,
        p: &[f64],
    ) -> WcsphFluid<T, D> {
        debug_assert_eq!(x.len(), p.len(), "one pressure per particle");
        let b = self.rho0 * self.c0 * self.c0 / self.gamma;
        let mut fluid = WcsphFluid::<T, D>::new(x);
        fluid.rho = p
            .iter()
            .map(|p| T::of(self.rho0 * (p / b + 1.0).powf(1.0 / self.gamma)))
            .collect();
        fluid.m = fluid.rho.iter().map(|r| *r * T::of(volume)).collect();
        fluid.rho0 = T::of(self.rho0);
        fluid.c0 = T::of(self.c0);
        fluid.gamma = T::of(self.gamma);
        fluid
    }

    /// Dummy-particle walls at `x` for this fluid: the mass of a fluid particle of
    /// `volume` at rest, the fluid's equation of state and body force.
    pub fn walls<T: Real, const D: usize>(
        &self,
        x: Vec<Vector<T, D>>,
        volume: f64,
        g: Vector<T, D>,
    ) -> WallBoundary<T, D> {
        let mut wall = WallBoundary::<T, D>::new(x);
        wall.m = vec![T::of(self.rho0 * volume); wall.x.len()];
        wall.rho0 = T::of(self.rho0);
        wall.c0 = T::of(self.c0);
        wall.gamma = T::of(self.gamma);
        wall.g = g;
        wall
    }
}
