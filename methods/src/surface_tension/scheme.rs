//! How surface tension joins a fluid scene: the passes of each model, after the fluid's
//! own (they add to its acceleration).

use super::*;
use crate::boundary::WallBoundary;
use sph::system::StepLimitTerm;
use sph::{Handle, Kernel, Named, ParticleSystem, Real, Scene};

/// Which surface tension a fluid has.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SurfaceTensionModel {
    None,
    /// Morris (2000): the continuum surface force between a liquid and the fluid around it.
    Morris,
    /// Morris's force on a free surface: a liquid with nothing around it (a drop in vacuum).
    MorrisFreeSurface,
    /// Akinci et al. (2013): cohesion and curvature forces of a free surface.
    Akinci,
}

impl Named for SurfaceTensionModel {
    /// The names a flag or a file gives a surface-tension model.
    const NAMES: &'static [(&'static str, Self)] = &[
        ("none", SurfaceTensionModel::None),
        ("morris", SurfaceTensionModel::Morris),
        (
            "morris-free-surface",
            SurfaceTensionModel::MorrisFreeSurface,
        ),
        ("akinci", SurfaceTensionModel::Akinci),
    ];
}

/// The surface tension's passes for fluid `f`: Morris's colour gradient, trusted normals,
/// curvature and force (and the capillary step), the same on a free surface with its
/// tangential curvature and the curvature's mean, or Akinci's normals and forces. With
/// dummy walls `w`, Akinci's model counts the walls as liquid in its normals and pulls
/// the fluid towards them by its adhesion (the fluid's `adhesion`, beta); Morris's
/// continuum surface force has no wall terms.
pub fn add_surface_tension<T: Real, const D: usize, K: Kernel, F>(
    scene: &mut Scene<T, D, K>,
    f: Handle<F>,
    model: SurfaceTensionModel,
    w: Option<Handle<WallBoundary<T, D>>>,
) where
    F: ParticleSystem<T, D>,
    (ColourGradient,): sph::scene::PairTerms<T, D, F, F>,
    (CurvatureSums,): sph::scene::PairTerms<T, D, F, F>,
    (TrustedUnitNormal,): sph::scene::UpdateTerms<T, D, F>,
    (ContinuumSurfaceForce,): sph::scene::UpdateTerms<T, D, F>,
    CapillaryStep: StepLimitTerm<T, D, F> + Send + Sync + 'static,
    (FreeSurfaceColourGradient,): sph::scene::PairTerms<T, D, F, F>,
    (SurfaceCurvatureSums,): sph::scene::PairTerms<T, D, F, F>,
    (MeanCurvatureSums,): sph::scene::PairTerms<T, D, F, F>,
    (FreeSurfaceForce,): sph::scene::UpdateTerms<T, D, F>,
    (AkinciNormal,): sph::scene::PairTerms<T, D, F, F>,
    (AkinciSurfaceTension,): sph::scene::PairTerms<T, D, F, F>,
    (AkinciWallNormal,): sph::scene::PairTerms<T, D, F, WallBoundary<T, D>>,
    (AkinciAdhesion,): sph::scene::PairTerms<T, D, F, WallBoundary<T, D>>,
{
    match model {
        SurfaceTensionModel::None => {}
        SurfaceTensionModel::Morris => {
            scene.step_limit(f, CapillaryStep);
            scene.pairs(f, f, (ColourGradient,));
            scene.update(f, (TrustedUnitNormal,));
            scene.pairs(f, f, (CurvatureSums,));
            scene.update(f, (ContinuumSurfaceForce,));
        }
        SurfaceTensionModel::MorrisFreeSurface => {
            scene.step_limit(f, CapillaryStep);
            scene.pairs(f, f, (FreeSurfaceColourGradient,));
            scene.update(f, (TrustedUnitNormal,));
            scene.pairs(f, f, (SurfaceCurvatureSums,));
            scene.pairs(f, f, (MeanCurvatureSums,));
            scene.update(f, (FreeSurfaceForce,));
        }
        SurfaceTensionModel::Akinci => {
            scene.pairs(f, f, (AkinciNormal,));
            if let Some(w) = w {
                scene.pairs(f, w, (AkinciWallNormal,));
            }
            scene.pairs(f, f, (AkinciSurfaceTension,));
            if let Some(w) = w {
                scene.pairs(f, w, (AkinciAdhesion,));
            }
        }
    }
}
