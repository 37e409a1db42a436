//! The passes of a fluid scene from what it asks for: scheme (WCSPH or EDAC), density,
//! viscosities, density diffusion, transport velocity, walls. A term the setup does not
//! ask for is not in any loop or module, and its fields are never allocated.

use crate::methods::boundary::*;
use crate::methods::edac::*;
use crate::methods::fluid::*;
use crate::methods::wcsph::*;
use crate::{input, Handle, Kernel, Real, Result, Scene, Vector};

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Scheme {
    /// Weakly compressible SPH: the pressure from the density by the Tait equation.
    Wcsph,
    /// Entropically damped artificial compressibility: an evolution equation for the pressure.
    Edac,
}

impl Scheme {
    pub fn parse(s: &str) -> Result<Self> {
        match s {
            "wcsph" => Ok(Self::Wcsph),
            "edac" => Ok(Self::Edac),
            _ => input(format!("unknown scheme `{s}`: use wcsph or edac")),
        }
    }
    pub fn name(&self) -> &'static str {
        match self {
            Self::Wcsph => "wcsph",
            Self::Edac => "edac",
        }
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum DensityModel {
    Continuity,
    Summation,
}

impl DensityModel {
    pub fn name(&self) -> &'static str {
        match self {
            Self::Continuity => "continuity",
            Self::Summation => "summation",
        }
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum DensityDiffusion {
    None,
    MolteniColagrossi,
    Antuono,
}

impl DensityDiffusion {
    pub fn name(&self) -> &'static str {
        match self {
            Self::None => "none",
            Self::MolteniColagrossi => "molteni-colagrossi",
            Self::Antuono => "antuono",
        }
    }
    /// This diffusion where its coefficient is positive, none where it is 0 (a zero delta
    /// names no term).
    pub fn unless_zero(self, delta: f64) -> Self {
        if delta > 0.0 {
            self
        } else {
            Self::None
        }
    }
    pub fn parse(s: &str) -> Result<Self> {
        match s {
            "none" => Ok(Self::None),
            "molteni-colagrossi" => Ok(Self::MolteniColagrossi),
            "antuono" => Ok(Self::Antuono),
            _ => input(format!(
                "unknown density diffusion `{s}`: use none, molteni-colagrossi or antuono"
            )),
        }
    }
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

impl PhysicalViscosity {
    pub fn parse(s: &str) -> Result<Self> {
        match s {
            "none" => Ok(Self::None),
            "morris" => Ok(Self::Morris),
            "adami" => Ok(Self::Adami),
            _ => input(format!(
                "unknown viscosity `{s}`: use adami, morris or none"
            )),
        }
    }
    pub fn name(&self) -> &'static str {
        match self {
            Self::None => "none",
            Self::Morris => "morris",
            Self::Adami => "adami",
        }
    }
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
    /// EDAC only: subtract the neighbours' average pressure in the pressure gradient.
    pub average_pressure: bool,
    /// Walls extrapolate a no-slip velocity for the viscous terms.
    pub no_slip: bool,
    pub gravity: bool,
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

/// The wall's passes: Adami's pressure extrapolation from the fluid (and the no-slip
/// velocity), before the fluid's terms read the walls.
fn add_wall<T: Real, const D: usize, K: Kernel, F>(
    scene: &mut Scene<T, D, K>,
    w: Handle<WallBoundary<T, D>>,
    f: Handle<F>,
    no_slip: bool,
) where
    F: crate::ParticleSystem<T, D>,
    (AdamiPressureSums,): crate::scene::PairTerms<T, D, WallBoundary<T, D>, F>,
    (AdamiPressureSums, AdamiVelocitySums): crate::scene::PairTerms<T, D, WallBoundary<T, D>, F>,
{
    if no_slip {
        scene.pairs(w, f, (AdamiPressureSums, AdamiVelocitySums));
        scene.update(w, (AdamiPressureExtrapolation, NoSlipWallVelocity));
    } else {
        scene.pairs(w, f, (AdamiPressureSums,));
        scene.update(w, (AdamiPressureExtrapolation,));
    }
}

/// The passes of a WCSPH fluid (and its walls, if any).
pub fn add_wcsph<T: Real, const D: usize, K: Kernel>(
    scene: &mut Scene<T, D, K>,
    f: Handle<WcsphFluid<T, D>>,
    w: Option<Handle<WallBoundary<T, D>>>,
    t: &FluidTerms,
) {
    let summation = t.density == DensityModel::Summation;
    let continuity = !summation;
    if summation {
        scene.pairs(f, f, (SummationDensity,));
        if let Some(w) = w {
            scene.pairs(f, w, (SummationDensity,));
        }
        scene.update(f, (UseSummationDensity,));
    }
    scene.update(f, (TaitEquationOfState,));
    scene.add_energy(f, "compressive", |s: &WcsphFluid<T, D>, i| {
        s.m[i].f64()
            * crate::methods::wcsph::tait_internal_energy(
                s.rho[i].f64(),
                s.rho0.f64(),
                s.c0.f64(),
                s.gamma.f64(),
                s.p_bg.f64(),
            )
    });
    if let Some(w) = w {
        add_wall(scene, w, f, t.no_slip);
    }
    // Summation density has no continuity equation, hence nothing to diffuse.
    let diffusion = if continuity {
        t.diffusion
    } else {
        DensityDiffusion::None
    };
    if diffusion == DensityDiffusion::Antuono {
        scene.pairs(f, f, (DensityGradientSums,));
        scene.update(f, (RenormalisedDensityGradient,));
    }
    add_transport_velocity(scene, f, w, t);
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

fn viscosity_flags(t: &FluidTerms) -> (bool, bool) {
    (
        t.viscosity == PhysicalViscosity::Morris,
        t.viscosity == PhysicalViscosity::Adami,
    )
}

/// The background-pressure pass and the transport velocity, for either fluid.
fn add_transport_velocity<T: Real, const D: usize, K: Kernel, F>(
    scene: &mut Scene<T, D, K>,
    f: Handle<F>,
    w: Option<Handle<WallBoundary<T, D>>>,
    t: &FluidTerms,
) where
    F: crate::ParticleSystem<T, D>,
    (BackgroundPressure,):
        crate::scene::PairTerms<T, D, F, F> + crate::scene::PairTerms<T, D, F, WallBoundary<T, D>>,
    (TransportVelocity,): crate::scene::UpdateTerms<T, D, F>,
{
    if !t.transport_velocity {
        return;
    }
    scene.pairs(f, f, (BackgroundPressure,));
    if let Some(w) = w {
        scene.pairs(f, w, (BackgroundPressure,));
    }
    scene.update(f, (TransportVelocity,));
}

/// The passes of an EDAC fluid (and its walls, if any).
pub fn add_edac<T: Real, const D: usize, K: Kernel>(
    scene: &mut Scene<T, D, K>,
    f: Handle<EdacFluid<T, D>>,
    w: Option<Handle<WallBoundary<T, D>>>,
    t: &FluidTerms,
) {
    scene.pairs(f, f, (SummationDensity,));
    if let Some(w) = w {
        scene.pairs(f, w, (SummationDensity,));
    }
    scene.update(f, (UseSummationDensity,));
    scene.add_energy(f, "compressive", |s: &EdacFluid<T, D>, i| {
        s.m[i].f64() / s.rho[i].f64()
            * crate::methods::edac::acoustic_energy_density(s.p[i].f64(), s.rho0.f64(), s.c0.f64())
    });
    if let Some(w) = w {
        add_wall(scene, w, f, t.no_slip);
    }
    add_transport_velocity(scene, f, w, t);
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

/// The flow model of the viscous flows (Taylor-Green vortex, cavity, channel): scheme,
/// physical viscosity, transport velocity, and EDAC's average pressure and damping.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FlowModel {
    pub scheme: Scheme,
    pub viscosity: PhysicalViscosity,
    pub transport_velocity: bool,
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
            average_pressure: self.average_pressure,
            no_slip,
            gravity,
        }
    }
}

/// The fluid of the viscous flows at unit density (Taylor-Green vortex, cavity): its
/// lattice spacing, smoothing length, sound speed, largest expected speed, viscosity and
/// EDAC damping.
#[derive(Clone, Copy, Debug)]
pub struct ViscousFluid {
    pub spacing: f64,
    pub h: f64,
    pub c0: f64,
    pub u_max: f64,
    pub nu: f64,
    pub edac_alpha: f64,
    /// The body force per unit mass (its first D components), for the `Gravity` term.
    pub body_force: [f64; 3],
}

/// Checks the flags every viscous flow shares.
pub fn check_viscous_flow(particles_per_side: usize, reynolds: f64, smoothing: f64) -> Result<()> {
    if particles_per_side < 4 {
        return input(format!(
            "--particles-per-side must be at least 4, got {particles_per_side}"
        ));
    }
    for (name, v) in [
        ("Reynolds number", reynolds),
        ("smoothing length factor", smoothing),
    ] {
        if !(v > 0.0 && v.is_finite()) {
            return input(format!("the {name} must be positive, got {v}"));
        }
    }
    Ok(())
}

/// Adds the fluid (EDAC or, by `terms.scheme`, WCSPH with the linear equation of state
/// p = c0^2 (rho - rho0) and summation density) at positions `x` with velocities `v` and
/// pressures `p`, and its passes (against `wall` if any). Returns its system index.
pub fn add_viscous_fluid<T: Real, const D: usize, K: Kernel>(
    scene: &mut Scene<T, D, K>,
    fluid: &ViscousFluid,
    x: Vec<Vector<T, D>>,
    v: Vec<Vector<T, D>>,
    p: &[f64],
    wall: Option<Handle<WallBoundary<T, D>>>,
    terms: &FluidTerms,
) -> usize {
    let (dp, h, c0) = (fluid.spacing, fluid.h, fluid.c0);
    // The background pressure of the transport velocity (Adami et al. 2013) and the step
    // of CFL 0.25, the time over which it shifts the particles (as PySPH's
    // predictor-corrector applies it).
    let p_tv = c0 * c0;
    let tv_time = 0.25 * h / (c0 + fluid.u_max);
    match terms.scheme {
        Scheme::Edac => {
            let mut f = EdacFluid::<T, D>::new(x);
            f.v = v;
            f.p = p.iter().map(|p| T::of(*p)).collect();
            f.m = vec![T::of(dp.powi(D as i32)); p.len()];
            f.rho0 = T::one();
            f.c0 = T::of(c0);
            f.nu_edac = T::of(alpha_viscosity(fluid.edac_alpha, h, c0));
            f.nu = T::of(fluid.nu);
            f.p_tv = T::of(p_tv);
            f.tv_time = T::of(tv_time);
            f.g = Vector::from_fn(|k, _| T::of(fluid.body_force[k]));
            let f = scene.add("fluid", f);
            add_edac(scene, f, wall, terms);
            f.index
        }
        Scheme::Wcsph => {
            // The initial pressure through the masses, since the density is the kernel sum.
            let mut f = WcsphFluid::<T, D>::new(x);
            f.v = v;
            f.rho = p.iter().map(|p| T::of(1.0 + p / (c0 * c0))).collect();
            f.m = f
                .rho
                .iter()
                .map(|r| *r * T::of(dp.powi(D as i32)))
                .collect();
            f.rho0 = T::one();
            f.c0 = T::of(c0);
            f.gamma = T::one();
            f.nu = T::of(fluid.nu);
            f.p_tv = T::of(p_tv);
            f.tv_time = T::of(tv_time);
            f.g = Vector::from_fn(|k, _| T::of(fluid.body_force[k]));
            let f = scene.add("fluid", f);
            add_wcsph(scene, f, wall, terms);
            f.index
        }
    }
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
            average_pressure: false,
            no_slip: false,
            gravity,
        }
    }
}

/// The kinematic viscosity alpha h c0 / 8 (2D) that a coefficient alpha stands for:
/// Monaghan's artificial viscosity's (for the step size), and EDAC's pressure damping.
pub fn alpha_viscosity(alpha: f64, h: f64, c0: f64) -> f64 {
    alpha * h * c0 / 8.0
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
        let b = self.rho0 * self.c0 * self.c0 / self.gamma;
        let mut fluid = WcsphFluid::<T, D>::new(x);
        fluid.rho = fluid
            .x
            .iter()
            .map(|x| T::of(self.rho0 * (p(x) / b + 1.0).powf(1.0 / self.gamma)))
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
