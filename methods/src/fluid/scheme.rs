//! How a fluid scene is assembled from what it asks for: the scheme (WCSPH or EDAC), the
//! density model, viscosities, density diffusion, the transport velocity, walls. A term
//! the options do not name is in no loop or module, and its fields are never allocated.
//! The passes of each scheme are in `wcsph::scheme` and `edac::scheme`, the walls' in
//! `boundary::scheme`; what both fluids share is here.

use super::{BackgroundPressure, TransportVelocity};
use crate::boundary::WallBoundary;
pub use crate::shifting::ShiftingModel;
use sph::{Handle, Kernel, Named, ParticleSystem, Real, Scene};

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Scheme {
    /// Weakly compressible SPH: the pressure from the density by the Tait equation.
    Wcsph,
    /// Entropically damped artificial compressibility: an evolution equation for the pressure.
    Edac,
}

impl Named for Scheme {
    /// The names a flag or a file gives a scheme.
    const NAMES: &'static [(&'static str, Self)] =
        &[("wcsph", Scheme::Wcsph), ("edac", Scheme::Edac)];
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum DensityModel {
    Continuity,
    Summation,
}

impl Named for DensityModel {
    /// The names a flag or a file gives a density model.
    const NAMES: &'static [(&'static str, Self)] = &[
        ("continuity", DensityModel::Continuity),
        ("summation", DensityModel::Summation),
    ];
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum DensityDiffusion {
    None,
    MolteniColagrossi,
    Antuono,
}

impl DensityDiffusion {
    /// This diffusion where its coefficient is positive, none where it is 0 (a zero delta
    /// names no term).
    pub fn unless_zero(self, delta: f64) -> Self {
        if delta > 0.0 {
            self
        } else {
            Self::None
        }
    }
}

impl Named for DensityDiffusion {
    /// The names a flag or a file gives a density diffusion.
    const NAMES: &'static [(&'static str, Self)] = &[
        ("none", DensityDiffusion::None),
        ("molteni-colagrossi", DensityDiffusion::MolteniColagrossi),
        ("antuono", DensityDiffusion::Antuono),
    ];
}

/// The physical (laminar) viscosity term.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PhysicalViscosity {
    None,
    /// Morris, Fox & Zhu (1997).
    Morris,
    /// Adami, Hu & Adams (2012).
    Adami,
}

impl Named for PhysicalViscosity {
    /// The names a flag or a file gives a physical viscosity.
    const NAMES: &'static [(&'static str, Self)] = &[
        ("adami", PhysicalViscosity::Adami),
        ("morris", PhysicalViscosity::Morris),
        ("none", PhysicalViscosity::None),
    ];
}

/// Which terms a fluid scene runs.
#[derive(Clone, Copy, Debug)]
pub struct FluidTerms {
    pub scheme: Scheme,
    /// WCSPH only (EDAC always sums the density).
    pub density: DensityModel,
    /// WCSPH with continuity only.
    pub diffusion: DensityDiffusion,
    /// Monaghan's artificial viscosity.
    pub artificial_viscosity: bool,
    pub viscosity: PhysicalViscosity,
    pub transport_velocity: bool,
    /// Particle shifting (Sun et al. 2017), with or without free-surface detection.
    pub shifting: ShiftingModel,
    /// EDAC only: subtract the neighbours' average pressure in the pressure gradient.
    pub average_pressure: bool,
    /// Walls extrapolate a no-slip velocity for the viscous terms.
    pub no_slip: bool,
    pub gravity: bool,
    /// The walls' extrapolated pressure clipped at zero, so that walls push and never pull
    /// (`ClipNegativeWallPressure`): for a free surface that meets a wall, whose
    /// tension would otherwise hold the fluid to the wall.
    pub clip_negative_wall_pressure: bool,
}

impl FluidTerms {
    /// WCSPH with the continuity equation (the dam break's model): Monaghan's viscosity
    /// where alpha > 0, `diffusion` where delta > 0, no physical viscosity.
    pub fn wcsph_continuity(
        diffusion: DensityDiffusion,
        alpha: f64,
        delta: f64,
        gravity: bool,
    ) -> Self {
        FluidTerms {
            scheme: Scheme::Wcsph,
            density: DensityModel::Continuity,
            diffusion: diffusion.unless_zero(delta),
            artificial_viscosity: alpha > 0.0,
            viscosity: PhysicalViscosity::None,
            transport_velocity: false,
            shifting: ShiftingModel::None,
            average_pressure: false,
            no_slip: false,
            gravity,
            clip_negative_wall_pressure: false,
        }
    }
}

/// The flow model of the viscous flows (Taylor-Green vortex, cavity, channel): scheme,
/// physical viscosity, transport velocity, and EDAC's average pressure and damping.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FlowModel {
    pub scheme: Scheme,
    pub viscosity: PhysicalViscosity,
    pub transport_velocity: bool,
    /// Particle shifting (Sun et al. 2017) everywhere: these flows have no free surface.
    pub shifting: bool,
    /// EDAC only: subtract the neighbours' average pressure in the pressure gradient.
    pub average_pressure: bool,
    /// EDAC's pressure damping: nu_edac = edac_alpha h c0 / 8.
    pub edac_alpha: f64,
}

impl Default for FlowModel {
    /// Ramachandran & Puri's: EDAC with the transport velocity and Adami's viscosity.
    fn default() -> Self {
        FlowModel {
            scheme: Scheme::Edac,
            viscosity: PhysicalViscosity::Adami,
            transport_velocity: true,
            shifting: false,
            average_pressure: true,
            edac_alpha: 0.5,
        }
    }
}

impl FlowModel {
    /// The terms of a viscous flow with this model: summation density, no density
    /// diffusion or artificial viscosity.
    pub fn terms(&self, no_slip: bool, gravity: bool) -> FluidTerms {
        FluidTerms {
            scheme: self.scheme,
            density: DensityModel::Summation,
            diffusion: DensityDiffusion::None,
            artificial_viscosity: false,
            viscosity: self.viscosity,
            transport_velocity: self.transport_velocity,
            shifting: if self.shifting {
                ShiftingModel::Interior
            } else {
                ShiftingModel::None
            },
            average_pressure: self.average_pressure,
            no_slip,
            gravity,
            clip_negative_wall_pressure: false,
        }
    }
}

/// The kinematic viscosity alpha h c0 / 8 (2D) that a coefficient alpha stands for:
/// Monaghan's artificial viscosity's (for the step size), and EDAC's pressure damping.
pub fn alpha_viscosity(alpha: f64, h: f64, c0: f64) -> f64 {
    alpha * h * c0 / 8.0
}

/// Appends one fused pair pass of the terms in brackets plus, from each `{ cond => Term,
/// ... }` group, the first term whose condition holds (or none; `_ => Term` always holds). Every combination is its
/// own monomorphised loop and WGSL module, so a term left out costs nothing.
macro_rules! fused_pairs {
    (@go $s:expr, $a:expr, $b:expr, [$($t:expr),*]) => {
        fused_pairs!(@emit $s, $a, $b, [$($t),*])
    };
    (@go $s:expr, $a:expr, $b:expr, [$($t:expr),*] { $($group:tt)* } $($rest:tt)*) => {
        fused_pairs!(@group $s, $a, $b, [$($t),*], [$($rest)*], $($group)*)
    };
    (@group $s:expr, $a:expr, $b:expr, [$($t:expr),*], [$($rest:tt)*], _ => $o:expr $(,)?) => {
        fused_pairs!(@go $s, $a, $b, [$($t,)* $o] $($rest)*)
    };
    (@group $s:expr, $a:expr, $b:expr, [$($t:expr),*], [$($rest:tt)*], $c:expr => $o:expr $(,)?) => {
        if $c {
            fused_pairs!(@go $s, $a, $b, [$($t,)* $o] $($rest)*)
        } else {
            fused_pairs!(@go $s, $a, $b, [$($t),*] $($rest)*)
        }
    };
    (@group $s:expr, $a:expr, $b:expr, [$($t:expr),*], [$($rest:tt)*], $c:expr => $o:expr, $($more:tt)+) => {
        if $c {
            fused_pairs!(@go $s, $a, $b, [$($t,)* $o] $($rest)*)
        } else {
            fused_pairs!(@group $s, $a, $b, [$($t),*], [$($rest)*], $($more)+)
        }
    };
    (@emit $s:expr, $a:expr, $b:expr, []) => {
        ()
    };
    (@emit $s:expr, $a:expr, $b:expr, [$($t:expr),+]) => {
        $s.pairs($a, $b, ($($t,)+))
    };
    ($s:expr, $a:expr, $b:expr, [$($t:expr),*] $($rest:tt)*) => {
        fused_pairs!(@go $s, $a, $b, [$($t),*] $($rest)*)
    };
}
pub(crate) use fused_pairs;

pub(crate) fn viscosity_flags(t: &FluidTerms) -> (bool, bool) {
    (
        t.viscosity == PhysicalViscosity::Morris,
        t.viscosity == PhysicalViscosity::Adami,
    )
}

/// The background-pressure pass (over the fluid, its walls and `neighbours`: other
/// systems of the same kind, as open boundaries' zones) and the transport velocity, for
/// either fluid.
pub(crate) fn add_transport_velocity<T: Real, const D: usize, K: Kernel, F>(
    scene: &mut Scene<T, D, K>,
    f: Handle<F>,
    w: Option<Handle<WallBoundary<T, D>>>,
    neighbours: &[Handle<F>],
    t: &FluidTerms,
) where
    F: ParticleSystem<T, D>,
    (BackgroundPressure,):
        sph::scene::PairTerms<T, D, F, F> + sph::scene::PairTerms<T, D, F, WallBoundary<T, D>>,
    (TransportVelocity,): sph::scene::UpdateTerms<T, D, F>,
{
    if !t.transport_velocity {
        return;
    }
    scene.pairs(f, f, (BackgroundPressure,));
    if let Some(w) = w {
        scene.pairs(f, w, (BackgroundPressure,));
    }
    for &n in neighbours {
        scene.pairs(f, n, (BackgroundPressure,));
    }
    scene.update(f, (TransportVelocity,));
}
