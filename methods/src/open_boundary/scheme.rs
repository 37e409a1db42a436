//! How open boundaries join a WCSPH scene: the zones' passes (the characteristic sums over
//! the fluid, then the zone particles' state) and the fluid's terms over the zone
//! particles, as over its own.

use super::*;
use crate::boundary::WallBoundary;
use crate::fluid::{fused_pairs, viscosity_flags, DensityDiffusion, DensityModel, FluidTerms};
use crate::fluid::{
    AdamiViscosity, MonaghanViscosity, MorrisViscosity, PressureGradient, SummationDensity,
};
use crate::wcsph::*;
use sph::open_boundary::ZoneKind;
use sph::{Handle, Kernel, Real, Scene};

/// A WCSPH fluid `f` (`wcsph::add_wcsph`, with its walls) and its open boundaries, each a
/// system of zone particles and what it is. In order: the zones' masses in the fluid's
/// summation density (if it sums), the fluid's own passes, then per zone its state by the
/// method of characteristics (from the fluid's pressure of this evaluation) and the fluid's
/// continuity, pressure gradient and viscosities over the zone particles. Of the density
/// diffusions only Molteni-Colagrossi sees the zones (Antuono's renormalised gradient is
/// the fluid's own); the transport velocity does not.
pub fn add_wcsph_with_open_boundaries<T: Real, const D: usize, K: Kernel>(
    scene: &mut Scene<T, D, K>,
    f: Handle<WcsphFluid<T, D>>,
    w: Option<Handle<WallBoundary<T, D>>>,
    zones: &[(Handle<WcsphFluid<T, D>>, ZoneKind)],
    t: &FluidTerms,
) {
    let summation = t.density == DensityModel::Summation;
    if summation {
        for &(z, _) in zones {
            scene.pairs(f, z, (SummationDensity,));
        }
    }
    add_wcsph(scene, f, w, t);
    let mc = !summation && t.diffusion == DensityDiffusion::MolteniColagrossi;
    let (morris, adami) = viscosity_flags(t);
    for &(z, kind) in zones {
        scene.pairs(z, f, (CharacteristicSums,));
        match kind {
            ZoneKind::Inflow => scene.update(z, (InflowCharacteristics,)),
            ZoneKind::Outflow => scene.update(z, (OutflowCharacteristics,)),
        }
        fused_pairs!(scene, f, z, [PressureGradient]
            { !summation => Continuity }
            { t.artificial_viscosity => MonaghanViscosity }
            { mc => DensityDiffusionMolteniColagrossi }
            { morris => MorrisViscosity, adami => AdamiViscosity });
    }
}
