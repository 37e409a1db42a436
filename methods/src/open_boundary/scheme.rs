//! How open boundaries join a WCSPH or EDAC scene: the zones' passes (the characteristic
//! sums over the fluid, then the zone particles' state) and the fluid's terms over the
//! zone particles, as over its own.

use super::*;
use crate::boundary::WallBoundary;
use crate::edac::{add_edac, EdacFluid, EdacPressureEvolution};
use crate::fluid::{fused_pairs, viscosity_flags, DensityDiffusion, DensityModel, FluidTerms};
use crate::fluid::{
    AdamiViscosity, MonaghanViscosity, MorrisViscosity, PressureGradient, SummationDensity,
};
use crate::wcsph::*;
use sph::open_boundary::ZoneKind;
use sph::scene::{PairTerms, UpdateTerms};
use sph::{Handle, Kernel, ParticleSystem, Real, Scene};

/// The zone's particles are told what they are (`Characteristics::inflow` and
/// `::bidirectional`; of either fluid type).
macro_rules! tell_kind {
    ($zone:expr, $kind:expr, $t:ty) => {{
        let z = $zone;
        let flag = |yes: bool| <$t>::of(if yes { 1.0 } else { 0.0 });
        z.inflow = flag($kind == ZoneKind::Inflow);
        z.bidirectional = flag($kind == ZoneKind::Bidirectional);
    }};
}

/// A zone's state from the fluid `f`: the characteristic sums, then the state.
fn add_zone_state<T: Real, const D: usize, K: Kernel, F: ParticleSystem<T, D>>(
    scene: &mut Scene<T, D, K>,
    z: Handle<F>,
    f: Handle<F>,
) where
    (CharacteristicSums,): PairTerms<T, D, F, F>,
    (CharacteristicState,): UpdateTerms<T, D, F>,
{
    scene.pairs(z, f, (CharacteristicSums,));
    scene.update(z, (CharacteristicState,));
}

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
        tell_kind!(scene.get_mut(z), kind, T);
        add_zone_state(scene, z, f);
        fused_pairs!(scene, f, z, [PressureGradient]
            { !summation => Continuity }
            { t.artificial_viscosity => MonaghanViscosity }
            { mc => DensityDiffusionMolteniColagrossi }
            { morris => MorrisViscosity, adami => AdamiViscosity });
    }
}

/// An EDAC fluid `f` (`edac::add_edac`, with its walls) and its open boundaries: the zones'
/// masses in the fluid's summation density, the fluid's own passes, then per zone its state
/// (method of characteristics) and the fluid's pressure evolution, pressure gradient and
/// viscosities over the zone particles. The average pressure and the transport velocity
/// are the fluid's own (they do not see the zones).
pub fn add_edac_with_open_boundaries<T: Real, const D: usize, K: Kernel>(
    scene: &mut Scene<T, D, K>,
    f: Handle<EdacFluid<T, D>>,
    w: Option<Handle<WallBoundary<T, D>>>,
    zones: &[(Handle<EdacFluid<T, D>>, ZoneKind)],
    t: &FluidTerms,
) {
    for &(z, _) in zones {
        scene.pairs(f, z, (SummationDensity,));
    }
    add_edac(scene, f, w, t);
    let (morris, adami) = viscosity_flags(t);
    for &(z, kind) in zones {
        tell_kind!(scene.get_mut(z), kind, T);
        add_zone_state(scene, z, f);
        fused_pairs!(scene, f, z, [EdacPressureEvolution, PressureGradient]
            { t.artificial_viscosity => MonaghanViscosity }
            { morris => MorrisViscosity, adami => AdamiViscosity });
    }
}
