//! The passes of an EDAC fluid, in order, from the options of `fluid::scheme`.

use super::*;
use crate::boundary::{add_wall, WallBoundary};
use crate::fluid::*;
use crate::shifting::add_shifting;
use sph::{Handle, Kernel, Real, Scene};

/// The passes of an EDAC fluid (and its walls, if any).
pub fn add_edac<T: Real, const D: usize, K: Kernel>(
    scene: &mut Scene<T, D, K>,
    f: Handle<EdacFluid<T, D>>,
    w: Option<Handle<WallBoundary<T, D>>>,
    t: &FluidTerms,
) {
    add_edac_state(scene, f, w, t);
    add_edac_motion(scene, f, w, &[], t);
}

/// The first half of `add_edac`: the step limit, the summation density and the walls'
/// state, what a scene's other systems may read before the fluid moves (the open
/// boundaries' zones take their state from it).
pub(crate) fn add_edac_state<T: Real, const D: usize, K: Kernel>(
    scene: &mut Scene<T, D, K>,
    f: Handle<EdacFluid<T, D>>,
    w: Option<Handle<WallBoundary<T, D>>>,
    t: &FluidTerms,
) {
    scene.step_limit(f, FluidStep);
    scene.pairs(f, f, (SummationDensity,));
    if let Some(w) = w {
        scene.pairs(f, w, (SummationDensity,));
    }
    scene.update(f, (UseSummationDensity,));
    scene.add_energy(f, "compressive", |s: &EdacFluid<T, D>, i| {
        s.m[i].f64() / s.rho[i].f64()
            * super::acoustic_energy_density(s.p[i].f64(), s.rho0.f64(), s.c0.f64())
    });
    if let Some(w) = w {
        add_wall(scene, w, f, t.no_slip, t.clip_negative_wall_pressure);
    }
}

/// The second half of `add_edac`: the transport velocity (its background pressure over
/// the walls and `neighbours`, systems of the same fluid whose density is known by now),
/// the pressure evolution, the pressure gradient and the viscosities.
pub(crate) fn add_edac_motion<T: Real, const D: usize, K: Kernel>(
    scene: &mut Scene<T, D, K>,
    f: Handle<EdacFluid<T, D>>,
    w: Option<Handle<WallBoundary<T, D>>>,
    neighbours: &[Handle<EdacFluid<T, D>>],
    t: &FluidTerms,
) {
    add_transport_velocity(scene, f, w, neighbours, t);
    add_shifting(scene, f, w, t.shifting, t.transport_velocity);
    let avg = t.average_pressure;
    if avg {
        scene.pairs(f, f, (AveragePressureSums,));
        if let Some(w) = w {
            scene.pairs(f, w, (AveragePressureSums,));
        }
        scene.update(f, (AveragePressure,));
    }
    let (morris, adami) = viscosity_flags(t);
    fused_pairs!(scene, f, f, [EdacPressureEvolution]
        { avg => PressureGradientAverage, _ => PressureGradient }
        { t.artificial_viscosity => MonaghanViscosity }
        { morris => MorrisViscosity, adami => AdamiViscosity }
        { t.transport_velocity => TransportVelocityStress });
    if let Some(w) = w {
        fused_pairs!(scene, f, w, [EdacPressureEvolution]
            { avg => PressureGradientAverage, _ => PressureGradient }
            { morris => MorrisViscosity, adami => AdamiViscosity });
    }
    if t.gravity {
        scene.update(f, (Gravity,));
    }
}
