//! A water column in a rectangular tank with dummy-particle walls: the hydrostatic column
//! and the dam break. The scene names its terms from what the setup asks for, so a run
//! without density diffusion has no diffusion code in its loops and no diffusion fields.

use super::fluid::{add_edac, add_wcsph, alpha_viscosity, FluidTerms, ShiftingModel, TaitFluid};
pub use super::fluid::{DensityDiffusion, DensityModel, Scheme};
pub use crate::methods::boundary::WallModel;
use crate::methods::boundary::*;
use crate::methods::edac::*;
use crate::methods::shifting::{ShiftingFluid, ShiftingParameters};
use crate::methods::wcsph::*;
use crate::setups::RectangularTank;
use crate::{input, Handle, Kernel, ParticleSystem, Real, Result, Scene, Vector};

/// Everything that defines a tank scene, in SI units.
#[derive(Clone, Debug)]
pub struct TankSetup {
    pub fluid_size: [f64; 2],
    pub tank_size: [f64; 2],
    pub spacing: f64,
    /// h / spacing.
    pub smoothing_factor: f64,
    /// Dummy-particle layers (with `WallModel::Dummy`).
    pub wall_layers: usize,
    /// Dummy particles behind the walls, or one layer of repulsive particles on them.
    pub walls: WallModel,
    /// Repulsive walls: fluid spacing / wall spacing (Monaghan & Kajtar's beta).
    pub wall_spacing_ratio: f64,
    pub rho0: f64,
    pub gravity: f64,
    pub sound_speed: f64,
    pub gamma: f64,
    /// Monaghan viscosity; 0 leaves the term out of the scene.
    pub alpha: f64,
    pub delta: f64,
    pub density: DensityModel,
    pub diffusion: DensityDiffusion,
    /// WCSPH or EDAC (which always sums the density and has no density diffusion).
    pub scheme: Scheme,
    /// EDAC's pressure damping: nu_edac = edac_alpha h c0 / 8.
    pub edac_alpha: f64,
    /// Particle shifting (Sun et al. 2017) with free-surface detection.
    pub shifting: bool,
    /// The terms to name instead of those the coefficients imply: to name a term whose
    /// coefficient is zero (the effects_cost benchmark), or the transport velocity.
    pub terms: Option<FluidTerms>,
}

impl TankSetup {
    /// TrixiParticles' dam break: H = 0.6 m, W = 2H, floor 5.366 H, c0 = 20 sqrt(g H),
    /// Tait exponent 1, alpha = 0.02, Molteni-Colagrossi delta = 0.1, tank 4 m high.
    pub fn dam_break(particles_per_height: usize) -> Self {
        let h = 0.6;
        let g = 9.81;
        let dp = h / particles_per_height as f64;
        TankSetup {
            fluid_size: [2.0 * h, h],
            tank_size: [(5.366 * h / dp).floor() * dp, 4.0],
            spacing: dp,
            smoothing_factor: 1.0,
            wall_layers: 4,
            walls: WallModel::Dummy,
            wall_spacing_ratio: 3.0,
            rho0: 1000.0,
            gravity: g,
            sound_speed: 20.0 * (g * h).sqrt(),
            gamma: 1.0,
            alpha: 0.02,
            delta: 0.1,
            density: DensityModel::Continuity,
            diffusion: DensityDiffusion::MolteniColagrossi,
            scheme: Scheme::Wcsph,
            edac_alpha: 0.5,
            shifting: false,
            terms: None,
        }
    }

    /// The experiment of Martin & Moyce (1952): a column a wide and 2a high, a = 2.25 in,
    /// on a floor 16 a long.
    pub fn martin_moyce(particles_per_height: usize) -> Self {
        let a = MARTIN_MOYCE_A;
        let mut s = Self::dam_break(particles_per_height);
        let dp = 2.0 * a / particles_per_height as f64;
        s.fluid_size = [a, 2.0 * a];
        s.tank_size = [(16.0 * a / dp).round() * dp, 6.0 * a];
        s.spacing = dp;
        s.sound_speed = 20.0 * (s.gravity * 2.0 * a).sqrt();
        s
    }

    /// A column at rest: the fluid fills the tank's width.
    pub fn hydrostatic(particles_per_height: usize) -> Self {
        let mut s = Self::dam_break(particles_per_height);
        let h = 1.0;
        let dp = h / particles_per_height as f64;
        s.fluid_size = [h, h];
        s.tank_size = [h, 1.5 * h];
        s.spacing = dp;
        s.sound_speed = 20.0 * (s.gravity * h).sqrt();
        s.diffusion = DensityDiffusion::Antuono;
        s
    }

    pub fn smoothing_length(&self) -> f64 {
        self.smoothing_factor * self.spacing
    }
}

pub const MARTIN_MOYCE_A: f64 = 0.05715;

pub struct TankScene<T: Real, K: Kernel> {
    pub scene: Scene<T, 2, K>,
    /// The fluid's system (a `WcsphFluid` or an `EdacFluid`, by the setup's scheme).
    pub fluid: usize,
    pub wall: usize,
    pub setup: TankSetup,
}

impl TankSetup {
    pub fn build<T: Real, K: Kernel>(&self) -> Result<TankScene<T, K>> {
        // The numbers first (`assemble_among` checks them too, but after the tank's sizes).
        self.check()?;
        let tank = RectangularTank::<T>::new(
            self.spacing,
            self.fluid_size,
            self.tank_size,
            self.wall_layers,
        )?;
        let (walls, outline) = match self.walls {
            WallModel::Repulsive => (Vec::new(), Some(tank.outline(self.wall_spacing_ratio)?)),
            WallModel::Dummy => (tank.wall, None),
        };
        let (mut scene, fluid, wall) = self.assemble_among::<T, 2, K>(
            tank.fluid,
            walls,
            outline,
            self.fluid_size[1],
            self.fluid_size[1],
            None,
        )?;
        scene.prepare()?;
        let Some(wall) = wall else {
            return input("a tank needs walls: give it at least one wall layer");
        };
        Ok(TankScene {
            scene,
            fluid,
            wall,
            setup: self.clone(),
        })
    }

    /// The numbers `build` checks: positive where they divide, non-negative where zero
    /// leaves a term out.
    pub fn check(&self) -> Result<()> {
        for (name, v) in [
            ("reference density", self.rho0),
            ("sound speed", self.sound_speed),
            ("Tait exponent", self.gamma),
            ("smoothing length factor", self.smoothing_factor),
        ] {
            if !(v > 0.0 && v.is_finite()) {
                return input(format!("the {name} must be positive, got {v}"));
            }
        }
        for (name, v) in [
            ("alpha", self.alpha),
            ("delta", self.delta),
            ("gravity", self.gravity),
            ("EDAC alpha", self.edac_alpha),
        ] {
            if !(v >= 0.0 && v.is_finite()) {
                return input(format!("{name} must be zero or positive, got {v}"));
            }
        }
        Ok(())
    }

    /// This setup's fluid at `fluid_x` among its walls at `wall_x` (dummy particles), or
    /// where `outline` is given, a layer of repulsive particles there instead, or no walls
    /// where both are empty; in D dimensions with gravity along -x_(D-1), and the
    /// hydrostatic pressure below a free surface at height `surface` (or the `pressure`
    /// given, one per particle), the fluid `depth` deep there (shifting's speed scale,
    /// sqrt(2 g depth)): what `build` makes of a rectangular tank, and a scene file of its
    /// shapes (`sph::scene_file`). The sizes and the wall layers of the setup are not
    /// read. Returns the scene, not yet prepared (a scene file adds its structures to it
    /// first), the fluid's system index and the walls'.
    pub fn assemble_among<T: Real, const D: usize, K: Kernel>(
        &self,
        fluid_x: Vec<Vector<T, D>>,
        wall_x: Vec<Vector<T, D>>,
        outline: Option<Vec<Vector<T, D>>>,
        surface: f64,
        depth: f64,
        pressure: Option<&[f64]>,
    ) -> Result<(Scene<T, D, K>, usize, Option<usize>)> {
        self.check()?;
        if let Some(p) = pressure {
            if p.len() != fluid_x.len() {
                return input(format!(
                    "{} initial pressures for {} fluid particles",
                    p.len(),
                    fluid_x.len()
                ));
            }
        }
        if !(depth >= 0.0 && depth.is_finite()) {
            return input(format!(
                "the fluid's depth below its surface must be zero or more, got {depth}"
            ));
        }
        let dp = self.spacing;
        // dp^D and rho0 dp^D, multiplied in the order the 2D tank always did.
        let volume = (0..D).fold(1.0, |v, _| v * dp);
        let mass = (0..D).fold(self.rho0, |m, _| m * dp);
        let mut g = Vector::<T, D>::zeros();
        g[D - 1] = T::of(-self.gravity);
        let hydrostatic = |x: &Vector<T, D>| self.rho0 * self.gravity * (surface - x[D - 1].f64());
        let p0: Vec<f64> = match pressure {
            Some(p) => p.to_vec(),
            None => fluid_x.iter().map(hydrostatic).collect(),
        };
        let terms = self.terms.unwrap_or(FluidTerms {
            scheme: self.scheme,
            density: self.density,
            shifting: if self.shifting {
                ShiftingModel::FreeSurface
            } else {
                ShiftingModel::None
            },
            ..FluidTerms::wcsph_continuity(
                self.diffusion,
                self.alpha,
                self.delta,
                self.gravity > 0.0,
            )
        });

        // The shifting speed scale: a collapse's sqrt(2 g H).
        let shifting = ShiftingParameters::new::<K>(
            (2.0 * self.gravity * depth).sqrt(),
            dp,
            self.smoothing_length(),
            D,
        );
        let mut scene = Scene::<T, D, K>::new(self.smoothing_length())?;
        // Monaghan & Kajtar's K = g D for a tank of depth D (TrixiParticles' dam break uses
        // the same): c0^2 / 400 in these scenes, whose c0 = 20 sqrt(g D), and a scale that
        // stays positive without gravity. Each wall particle has a fluid particle's mass,
        // so 2 m_k / (m_a + m_k) = 1.
        let outline = outline.map(|x| {
            let mut rw = RepulsiveWall::<T, D>::new(x);
            rw.m = vec![T::of(mass); rw.x.len()];
            rw.strength = T::of(self.sound_speed * self.sound_speed / 400.0);
            rw.spacing_ratio = T::of(self.wall_spacing_ratio);
            rw.spacing = T::of(dp / self.wall_spacing_ratio);
            rw
        });
        let mut wall = WallBoundary::<T, D>::new(wall_x);
        wall.m = vec![T::of(mass); wall.x.len()];
        wall.rho0 = T::of(self.rho0);
        wall.c0 = T::of(self.sound_speed);
        wall.g = g;
        let (fluid, wall_index) = match self.scheme {
            Scheme::Wcsph => {
                let tait = TaitFluid {
                    rho0: self.rho0,
                    c0: self.sound_speed,
                    gamma: self.gamma,
                };
                let mut fluid = tait.fluid_at_pressures(fluid_x, volume, &p0);
                fluid.alpha = T::of(self.alpha);
                fluid.delta = T::of(self.delta);
                fluid.g = g;
                fluid.set_shifting(&shifting);
                wall.gamma = fluid.gamma;
                let f = scene.add("fluid", fluid);
                let w = add_fluid_and_walls(&mut scene, f, wall, outline, |s, f, w| {
                    add_wcsph(s, f, w, &terms)
                });
                (f.index, w)
            }
            Scheme::Edac => {
                let mut fluid = EdacFluid::<T, D>::new(fluid_x);
                fluid.p = p0.iter().map(|p| T::of(*p)).collect();
                fluid.m = vec![T::of(mass); fluid.x.len()];
                fluid.rho0 = T::of(self.rho0);
                fluid.c0 = T::of(self.sound_speed);
                fluid.nu_edac = T::of(alpha_viscosity(
                    self.edac_alpha,
                    self.smoothing_length(),
                    self.sound_speed,
                ));
                fluid.alpha = T::of(self.alpha);
                fluid.g = g;
                fluid.set_shifting(&shifting);
                // The walls' density from their pressure by the linear equation of state
                // p = c0^2 (rho - rho0), the one EDAC's pressure equation linearises.
                wall.gamma = T::one();
                let f = scene.add("fluid", fluid);
                let w = add_fluid_and_walls(&mut scene, f, wall, outline, |s, f, w| {
                    add_edac(s, f, w, &terms)
                });
                (f.index, w)
            }
        };
        Ok((scene, fluid, wall_index))
    }
}

/// Adds the tank's walls and fluid `f`'s passes (`add_fluid`, given the dummy walls it
/// reads, or none): the dummy walls `wall`, or the repulsive layer `outline` where there is
/// one, or none where `wall` is empty too. Returns the walls' system index.
fn add_fluid_and_walls<T: Real, const D: usize, K: Kernel, F: ParticleSystem<T, D>>(
    scene: &mut Scene<T, D, K>,
    f: Handle<F>,
    wall: WallBoundary<T, D>,
    outline: Option<RepulsiveWall<T, D>>,
    add_fluid: impl FnOnce(&mut Scene<T, D, K>, Handle<F>, Option<Handle<WallBoundary<T, D>>>),
) -> Option<usize>
where
    (RepulsiveWallForce,): crate::scene::PairTerms<T, D, F, RepulsiveWall<T, D>>,
{
    match outline {
        Some(layer) => {
            add_fluid(scene, f, None);
            let w = scene.add("wall", layer);
            add_repulsive_wall(scene, f, w);
            Some(w.index)
        }
        None if wall.x.is_empty() => {
            add_fluid(scene, f, None);
            None
        }
        None => {
            let w = scene.add("wall", wall);
            add_fluid(scene, f, Some(w));
            Some(w.index)
        }
    }
}

impl<T: Real, K: Kernel> TankScene<T, K> {
    pub fn positions(&self) -> &[Vector<T, 2>] {
        self.scene.positions(self.fluid)
    }

    /// The fluid's pressure, whichever its scheme.
    pub fn pressure(&self) -> Vec<f64> {
        self.scene
            .field(self.fluid, "p")
            .map(|d| (0..d.len()).map(|i| d.get(i, 0).f64()).collect())
            .unwrap_or_default()
    }

    /// The WCSPH fluid (panics for an EDAC scene).
    pub fn wcsph(&self) -> &WcsphFluid<T, 2> {
        self.scene
            .get(self.scene.handle(self.fluid).expect("a WCSPH tank"))
    }

    /// Mutable access (the scene re-checks its data before the next evaluation).
    pub fn wcsph_mut(&mut self) -> &mut WcsphFluid<T, 2> {
        let h = self.scene.handle(self.fluid).expect("a WCSPH tank");
        self.scene.get_mut(h)
    }

    /// The largest fluid x: the surge front, measured from the wall behind the column.
    /// Puts the fluid's particles in a random order (`seed`), what a long run's mixing
    /// does to their memory order: for benchmarks of what the cell sort recovers.
    pub fn shuffle_fluid(&mut self, seed: u64) {
        let n = self.scene.system(self.fluid).len();
        let order = crate::setups::Random::new(seed).permutation(n);
        self.scene.permute(self.fluid, &order);
    }

    pub fn front(&self) -> f64 {
        front(self.positions())
    }

    /// The fluid particles with no other within 1.5 spacings: the drops the free surface
    /// has shed (spurious fragmentation shows as many).
    pub fn isolated(&self) -> usize {
        super::taylor_green::isolated_particles(&self.scene, self.fluid, 1.5 * self.setup.spacing)
    }

    /// The number of fluid particles outside the tank's walls (the inner box, open at the top).
    pub fn escaped(&self) -> usize {
        escaped(self.positions(), self.setup.tank_size)
    }
}

/// The largest x of these positions.
pub fn front<T: Real>(x: &[Vector<T, 2>]) -> f64 {
    x.iter()
        .map(|x| x[0].f64())
        .fold(f64::NEG_INFINITY, f64::max)
}

/// How many of these positions are outside a tank (open at the top) of this size.
pub fn escaped<T: Real>(x: &[Vector<T, 2>], tank_size: [f64; 2]) -> usize {
    let tol = 1e-9;
    x.iter()
        .filter(|x| {
            let (px, py) = (x[0].f64(), x[1].f64());
            px < -tol || px > tank_size[0] + tol || py < -tol
        })
        .count()
}
