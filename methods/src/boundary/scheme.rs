//! How walls join a fluid scene: Adami's pressure extrapolation from the fluid (and the
//! no-slip velocity), before the fluid's terms read the walls.

use super::*;
use sph::{Handle, Kernel, ParticleSystem, Real, Scene};

/// The wall's passes: Adami's pressure extrapolation from the fluid (and the no-slip
/// velocity), before the fluid's terms read the walls.
pub fn add_wall<T: Real, const D: usize, K: Kernel, F>(
    scene: &mut Scene<T, D, K>,
    w: Handle<WallBoundary<T, D>>,
    f: Handle<F>,
    no_slip: bool,
) where
    F: ParticleSystem<T, D>,
    (AdamiPressureSums,): sph::scene::PairTerms<T, D, WallBoundary<T, D>, F>,
    (AdamiPressureSums, AdamiVelocitySums): sph::scene::PairTerms<T, D, WallBoundary<T, D>, F>,
{
    if no_slip {
        scene.pairs(w, f, (AdamiPressureSums, AdamiVelocitySums));
        scene.update(w, (AdamiPressureExtrapolation, NoSlipWallVelocity));
    } else {
        scene.pairs(w, f, (AdamiPressureSums,));
        scene.update(w, (AdamiPressureExtrapolation,));
    }
}
