//! How walls join a fluid scene: Adami's pressure extrapolation from the fluid (and the
//! no-slip velocity), before the fluid's terms read the walls.

use super::*;
use sph::{Handle, Kernel, ParticleSystem, Real, Scene};

/// The wall's passes: Adami's pressure extrapolation from the fluid (clipped at zero
/// where `clip_negative_pressure`: `ClipNegativeWallPressure`), and the no-slip velocity,
/// before the fluid's terms read the walls.
pub fn add_wall<T: Real, const D: usize, K: Kernel, F>(
    scene: &mut Scene<T, D, K>,
    w: Handle<WallBoundary<T, D>>,
    f: Handle<F>,
    no_slip: bool,
    clip_negative_pressure: bool,
) where
    F: ParticleSystem<T, D>,
    (AdamiPressureSums,): sph::scene::PairTerms<T, D, WallBoundary<T, D>, F>,
    (AdamiPressureSums, AdamiVelocitySums): sph::scene::PairTerms<T, D, WallBoundary<T, D>, F>,
{
    if no_slip {
        scene.pairs(w, f, (AdamiPressureSums, AdamiVelocitySums));
    } else {
        scene.pairs(w, f, (AdamiPressureSums,));
    }
    // One pass over the wall particles, whichever terms it runs.
    match (clip_negative_pressure, no_slip) {
        (false, false) => scene.update(w, (AdamiPressureExtrapolation,)),
        (false, true) => scene.update(w, (AdamiPressureExtrapolation, NoSlipWallVelocity)),
        (true, false) => scene.update(w, (AdamiPressureExtrapolation, ClipNegativeWallPressure)),
        (true, true) => scene.update(
            w,
            (
                AdamiPressureExtrapolation,
                ClipNegativeWallPressure,
                NoSlipWallVelocity,
            ),
        ),
    }
}

/// Which particles make a scene's walls.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum WallModel {
    /// Layers of dummy particles behind the wall (Adami et al. 2012), as thick as the
    /// kernel's support, carrying the fluid's extrapolated pressure.
    Dummy,
    /// One layer of repulsive particles on the wall (Monaghan & Kajtar 2009), free-slip.
    Repulsive,
}

impl sph::Named for WallModel {
    /// The names a flag or a file gives a wall model.
    const NAMES: &'static [(&'static str, Self)] = &[
        ("dummy", WallModel::Dummy),
        ("repulsive", WallModel::Repulsive),
    ];
}

/// The repulsive wall's pass, its force on the fluid (the only way the fluid sees it), and
/// the step that force allows.
pub fn add_repulsive_wall<T: Real, const D: usize, K: Kernel, F>(
    scene: &mut Scene<T, D, K>,
    f: Handle<F>,
    w: Handle<RepulsiveWall<T, D>>,
) where
    F: ParticleSystem<T, D>,
    (RepulsiveWallForce,): sph::scene::PairTerms<T, D, F, RepulsiveWall<T, D>>,
{
    scene.step_limit(w, RepulsiveWallStep);
    scene.pairs(f, w, (RepulsiveWallForce,));
}
