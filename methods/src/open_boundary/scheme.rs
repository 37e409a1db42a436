//! How open boundaries join a WCSPH or EDAC scene: the zones' passes (the boundary
//! model's sums over the fluid, then the zone particles' state) and the fluid's terms over
//! the zone particles, as over its own.

use super::*;
use crate::boundary::WallBoundary;
use crate::edac::{add_edac_motion, add_edac_state, EdacFluid, EdacPressureEvolution};
use crate::fluid::{fused_pairs, viscosity_flags, DensityDiffusion, DensityModel, FluidTerms};
use crate::fluid::{
    AdamiViscosity, MonaghanViscosity, MorrisViscosity, PressureGradient, SummationDensity,
};
use crate::wcsph::*;
use sph::open_boundary::{BoundaryZone, ZoneKind};
use sph::scene::{PairTerms, UpdateTerms};
use sph::{Handle, Kernel, Named, ParticleSystem, Real, Scene, Vector};

/// How a zone's particles take their state from the fluid.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum BoundaryModel {
    /// The method of characteristics (Lastiwka, Basa & Quinlan 2009).
    Characteristics,
    /// Mirroring, first order (Tafuni et al. 2018).
    Mirroring,
    /// Mirroring, zeroth order: the Shepard average at the mirror point.
    MirroringZerothOrder,
}

impl Named for BoundaryModel {
    /// The names a flag or a file gives a boundary model.
    const NAMES: &'static [(&'static str, Self)] = &[
        ("characteristics", BoundaryModel::Characteristics),
        ("mirroring", BoundaryModel::Mirroring),
        (
            "mirroring-zeroth-order",
            BoundaryModel::MirroringZerothOrder,
        ),
    ];
}

/// The zone's particles are told what they are (`Characteristics::inflow`,
/// `::bidirectional`, `::flow_direction`: downstream, the inward normal for an inflow and
/// a bidirectional zone, the outward one for an outflow; `Mirroring::face_point`,
/// `::face_normal`, `::mirror_order`; of either fluid type).
macro_rules! tell_zone {
    ($zone:expr, $geometry:expr, $model:expr, $t:ty) => {{
        let (z, g) = ($zone, $geometry);
        let flag = |yes: bool| <$t>::of(if yes { 1.0 } else { 0.0 });
        z.inflow = flag(g.kind == ZoneKind::Inflow);
        z.bidirectional = flag(g.kind == ZoneKind::Bidirectional);
        z.face_point = Vector::from_fn(|k, _| <$t>::of(g.origin[k]));
        z.face_normal = Vector::from_fn(|k, _| <$t>::of(g.normal[k]));
        let out = if g.kind == ZoneKind::Outflow {
            -1.0
        } else {
            1.0
        };
        z.flow_direction = Vector::from_fn(|k, _| <$t>::of(out * g.normal[k]));
        z.mirror_order = flag($model == BoundaryModel::Mirroring);
    }};
}

/// A zone's state from the fluid `f`, by the boundary model.
fn add_zone_state<T: Real, const D: usize, K: Kernel, F: ParticleSystem<T, D>>(
    scene: &mut Scene<T, D, K>,
    z: Handle<F>,
    f: Handle<F>,
    model: BoundaryModel,
) where
    (CharacteristicSums,): PairTerms<T, D, F, F>,
    (CharacteristicState,): UpdateTerms<T, D, F>,
    (MirrorPoint,): UpdateTerms<T, D, F>,
    (MirrorSums,): PairTerms<T, D, F, F>,
    (MirrorState,): UpdateTerms<T, D, F>,
{
    match model {
        BoundaryModel::Characteristics => {
            scene.pairs(z, f, (CharacteristicSums,));
            scene.update(z, (CharacteristicState,));
        }
        BoundaryModel::Mirroring | BoundaryModel::MirroringZerothOrder => {
            scene.update(z, (MirrorPoint,));
            scene.pairs(z, f, (MirrorSums,));
            scene.update(z, (MirrorState,));
        }
    }
}

/// A WCSPH fluid `f` (`wcsph::add_wcsph`, with its walls) and its open boundaries, each a
/// system of zone particles and its zone (the geometry `add_open_boundary` takes too). In
/// order: the zones' masses in the fluid's summation density (if it sums), the fluid's
/// density, pressure and walls, per zone its state by the boundary model (from the
/// fluid's pressure of this evaluation), the fluid's motion (its transport velocity's
/// background pressure over the zone particles too), then per zone the fluid's
/// continuity, pressure gradient and viscosities over the zone particles. Of the density
/// diffusions only Molteni-Colagrossi sees the zones (Antuono's renormalised gradient is
/// the fluid's own).
pub fn add_wcsph_with_open_boundaries<T: Real, const D: usize, K: Kernel>(
    scene: &mut Scene<T, D, K>,
    f: Handle<WcsphFluid<T, D>>,
    w: Option<Handle<WallBoundary<T, D>>>,
    zones: &[(Handle<WcsphFluid<T, D>>, &BoundaryZone<D>)],
    model: BoundaryModel,
    t: &FluidTerms,
) {
    let summation = t.density == DensityModel::Summation;
    if summation {
        for &(z, _) in zones {
            scene.pairs(f, z, (SummationDensity,));
        }
    }
    add_wcsph_state(scene, f, w, t);
    for &(z, zone) in zones {
        tell_zone!(scene.get_mut(z), zone, model, T);
        add_zone_state(scene, z, f, model);
    }
    add_wcsph_motion(scene, f, w, &zone_handles(zones), t);
    let mc = !summation && t.diffusion == DensityDiffusion::MolteniColagrossi;
    let (morris, adami) = viscosity_flags(t);
    for &(z, _) in zones {
        fused_pairs!(scene, f, z, [PressureGradient]
            { !summation => Continuity }
            { t.artificial_viscosity => MonaghanViscosity }
            { mc => DensityDiffusionMolteniColagrossi }
            { morris => MorrisViscosity, adami => AdamiViscosity });
    }
}

/// An EDAC fluid `f` (`edac::add_edac`, with its walls) and its open boundaries: the zones'
/// masses in the fluid's summation density, the fluid's density and walls, per zone its
/// state (by the boundary model), the fluid's motion (its transport velocity's background
/// pressure over the zone particles too), then per zone the fluid's pressure evolution,
/// pressure gradient and viscosities over the zone particles. The average pressure is the
/// fluid's own (it does not see the zones).
pub fn add_edac_with_open_boundaries<T: Real, const D: usize, K: Kernel>(
    scene: &mut Scene<T, D, K>,
    f: Handle<EdacFluid<T, D>>,
    w: Option<Handle<WallBoundary<T, D>>>,
    zones: &[(Handle<EdacFluid<T, D>>, &BoundaryZone<D>)],
    model: BoundaryModel,
    t: &FluidTerms,
) {
    for &(z, _) in zones {
        scene.pairs(f, z, (SummationDensity,));
    }
    add_edac_state(scene, f, w, t);
    for &(z, zone) in zones {
        tell_zone!(scene.get_mut(z), zone, model, T);
        add_zone_state(scene, z, f, model);
    }
    add_edac_motion(scene, f, w, &zone_handles(zones), t);
    let (morris, adami) = viscosity_flags(t);
    for &(z, _) in zones {
        fused_pairs!(scene, f, z, [EdacPressureEvolution, PressureGradient]
            { t.artificial_viscosity => MonaghanViscosity }
            { morris => MorrisViscosity, adami => AdamiViscosity });
    }
}

fn zone_handles<F, const D: usize>(zones: &[(Handle<F>, &BoundaryZone<D>)]) -> Vec<Handle<F>> {
    zones.iter().map(|z| z.0).collect()
}
