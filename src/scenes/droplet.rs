//! A droplet without gravity, for surface tension: a square (a cube in 3D) of liquid that
//! surface tension pulls into a circle (a sphere), or a 2D ellipse that it sets
//! oscillating.
//!
//! With Morris's continuum surface force the liquid (colour 1) sits in a periodic box of a
//! fluid of the same density and viscosity (colour 0), as in Morris (2000): the pressure
//! jump across the interface is checked against Young-Laplace, (D - 1) sigma / R. With
//! Morris's force on a free surface (`MorrisFreeSurface`) or Akinci's cohesion the drop has
//! nothing around it, and the pressure inside it is its whole jump: against Young-Laplace
//! for Morris's, and sigma_eff = R Delta p, the surface tension the model gives, for
//! Akinci's. The free-surface ellipse is Rayleigh's drop in vacuum.
//!
//! On a floor (`DropletSetup::on_floor`, Akinci's model only) the square rests on a floor of
//! dummy particles under a small gravity, and Akinci's adhesion pulls it onto the floor:
//! the contact angle it reaches is the one of the circular cap (which a small Bond number
//! gives) of the drop's height and area (`Cap::angle`).
//!
//! Both run WCSPH with the continuity equation, the linear equation of state p = c0^2 (rho
//! - rho0), Morris's viscosity and Molteni-Colagrossi density diffusion.

use super::beam::Oscillation;
use super::cases::{run_scene, RunOptions};
use super::cavity::kinetic_energy;
use super::falling_sphere::centroid;
use super::fluid::{
    add_wcsph, DensityDiffusion, DensityModel, FluidTerms, PhysicalViscosity, Scheme,
    ShiftingModel, TaitFluid,
};
use crate::callbacks::{Every, RunState};
use crate::integrators::{RunStats, StepSize};
use crate::methods::surface_tension::{add_surface_tension, SurfaceTensionModel};
use crate::setups::lattice;
use crate::{input, Kernel, Real, Result, Scene, Vector};
use std::f64::consts::PI;

/// The drop's shape at the start.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum DropShape {
    /// A square of side `side`: it relaxes to a circle of the same area.
    Square,
    /// An ellipse of the square's area whose semi-axes are R (1 + e) and R / (1 + e):
    /// released at rest, it oscillates in mode 2. On a free surface its particles lie on
    /// rings (a circle's, stretched to the ellipse), so that its surface is smooth from the
    /// start: cut from the lattice, its steps gave the first half-period a low pressure
    /// (2 where sigma / R is 3.5 at 40 across) and the period was 10 % long.
    Ellipse { e: f64 },
}

/// The floor under a sessile drop: layers of dummy particles as deep as the kernel's
/// support, below the plane x_D = 0 on which the square sits.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Floor {
    /// Akinci's adhesion coefficient beta (0: no adhesion).
    pub adhesion: f64,
    /// Gravity (m/s^2, downwards), which holds the drop on the floor.
    pub gravity: f64,
}

#[derive(Clone, Debug)]
pub struct DropletSetup {
    pub model: SurfaceTensionModel,
    /// 2, or 3 for the cube relaxing to a sphere.
    pub dimensions: usize,
    pub shape: DropShape,
    /// Particles across the square's side (the ellipse has the square's area).
    pub particles_per_side: usize,
    /// The square's side (m).
    pub side: f64,
    /// Morris: sigma (N/m, N in 2D). Akinci: the cohesion coefficient gamma.
    pub sigma: f64,
    pub rho0: f64,
    /// Kinematic viscosity (both phases).
    pub nu: f64,
    /// Sound speed: 20 times the capillary speed sqrt(Delta p / rho0) by default.
    pub sound_speed: f64,
    /// h / spacing.
    pub smoothing_factor: f64,
    pub delta: f64,
    /// The floor under a sessile drop; none for the free drop.
    pub floor: Option<Floor>,
}

impl DropletSetup {
    /// A square of side 0.5 m at unit density, sigma = 1 N, nu = 0.05 m^2/s (Ohnesorge
    /// number 0.09), in a periodic box of side 1 m (Morris) or free (the other models).
    /// On a free surface Morris's force takes h = 1.3 dp: at h = dp its curvature's noise
    /// along the surface grew until the drop broke up, at 30 across and finer.
    pub fn square(model: SurfaceTensionModel, particles_per_side: usize) -> Self {
        let side = 0.5;
        let sigma = 1.0;
        let radius = side / PI.sqrt();
        DropletSetup {
            model,
            dimensions: 2,
            shape: DropShape::Square,
            particles_per_side,
            side,
            sigma,
            rho0: 1.0,
            nu: 0.05,
            sound_speed: 20.0 * (sigma / radius).sqrt(),
            smoothing_factor: if model == SurfaceTensionModel::MorrisFreeSurface {
                1.3
            } else {
                1.0
            },
            delta: 0.1,
            floor: None,
        }
    }

    /// The sessile drop: Akinci's square with cohesion gamma = 40 (sigma_eff about 0.67 N at
    /// 20 across, R Delta p of the free drop), on a floor with adhesion beta, under g = 0.85
    /// m/s^2 (a Bond number rho g R^2 / sigma_eff of about 0.1, so the cap stays round).
    pub fn on_floor(particles_per_side: usize, adhesion: f64) -> Self {
        DropletSetup {
            sigma: 40.0,
            floor: Some(Floor {
                adhesion,
                gravity: 0.85,
            }),
            ..Self::square(SurfaceTensionModel::Akinci, particles_per_side)
        }
    }

    /// The cube of the square's side, relaxing to a sphere: the 3D Young-Laplace jump 2
    /// sigma / R, with the sound speed scaled to it.
    pub fn cube(model: SurfaceTensionModel, particles_per_side: usize) -> Self {
        let mut s = DropletSetup {
            dimensions: 3,
            ..Self::square(model, particles_per_side)
        };
        s.sound_speed = 20.0 * (s.young_laplace() / s.rho0).sqrt();
        s
    }

    /// The oscillating drop: an ellipse with e = 0.1 and a tenth of the square's viscosity,
    /// in a fluid of its density (`Morris`) or in vacuum (`MorrisFreeSurface`).
    pub fn ellipse(model: SurfaceTensionModel, particles_per_side: usize) -> Self {
        DropletSetup {
            shape: DropShape::Ellipse { e: 0.1 },
            nu: 0.005,
            ..Self::square(model, particles_per_side)
        }
    }

    pub fn spacing(&self) -> f64 {
        self.side / self.particles_per_side as f64
    }
    pub fn smoothing_length(&self) -> f64 {
        self.smoothing_factor * self.spacing()
    }
    /// The radius of the circle of the drop's area (the sphere of its volume in 3D).
    pub fn radius(&self) -> f64 {
        if self.dimensions == 3 {
            self.side * (3.0 / (4.0 * PI)).cbrt()
        } else {
            self.side / PI.sqrt()
        }
    }
    /// The periodic box around Morris's drop: twice the square's side.
    pub fn box_side(&self) -> f64 {
        2.0 * self.side
    }
    /// Young-Laplace: Delta p = sigma / R in 2D, 2 sigma / R in 3D.
    pub fn young_laplace(&self) -> f64 {
        (self.dimensions - 1) as f64 * self.sigma / self.radius()
    }
    /// The mode-2 angular frequency of a 2D drop of density rho_in in a fluid of density
    /// rho_out: omega^2 = n (n^2 - 1) sigma / ((rho_in + rho_out) R^3) (Lamb 1932, section
    /// 275), n = 2. The two are equal in Morris's two-phase box; on a free surface rho_out
    /// = 0, Rayleigh's drop in vacuum, omega^2 = 6 sigma / (rho R^3).
    pub fn mode2_frequency(&self) -> f64 {
        let rho_out = if self.free_surface_force() {
            0.0
        } else {
            self.rho0
        };
        (6.0 * self.sigma / ((self.rho0 + rho_out) * self.radius().powi(3))).sqrt()
    }
    /// The reference the mode-2 period is compared with.
    pub fn mode2_reference(&self) -> &'static str {
        if self.free_surface_force() {
            "Rayleigh's, in vacuum"
        } else {
            "Lamb's, in a fluid of the same density"
        }
    }
    fn free_surface_force(&self) -> bool {
        self.model == SurfaceTensionModel::MorrisFreeSurface
    }

    fn check(&self, dimensions: usize) -> Result<()> {
        if self.dimensions != dimensions || !(2..=3).contains(&dimensions) {
            return input(format!(
                "this droplet is set up in {}D, built in {dimensions}D",
                self.dimensions
            ));
        }
        if self.particles_per_side < 4 {
            return input(format!(
                "--particles-per-side must be at least 4, got {}",
                self.particles_per_side
            ));
        }
        for (name, v) in [
            ("drop side", self.side),
            ("surface tension", self.sigma),
            ("density", self.rho0),
            ("sound speed", self.sound_speed),
            ("smoothing length factor", self.smoothing_factor),
        ] {
            if !(v > 0.0 && v.is_finite()) {
                return input(format!("the {name} must be positive, got {v}"));
            }
        }
        for (name, v) in [("viscosity", self.nu), ("delta", self.delta)] {
            if !(v >= 0.0 && v.is_finite()) {
                return input(format!("the {name} must be zero or positive, got {v}"));
            }
        }
        if let DropShape::Ellipse { e } = self.shape {
            if dimensions != 2 {
                return input("the oscillating ellipse is a 2D case");
            }
            if self.model == SurfaceTensionModel::Akinci {
                return input("the oscillating ellipse runs with Morris's force (--model morris or morris-free-surface): Akinci's sigma is not a physical one, so it has no reference period");
            }
            if !(0.0..1.0).contains(&e) {
                return input(format!("the ellipse's e must be in [0, 1), got {e}"));
            }
        }
        if self.model == SurfaceTensionModel::None {
            return input("a droplet needs a surface-tension model: morris or akinci");
        }
        if let Some(floor) = self.floor {
            if self.model != SurfaceTensionModel::Akinci || self.shape != DropShape::Square {
                return input("the drop on a floor is Akinci's square (--model akinci): Morris's force has no wall terms");
            }
            for (name, v) in [("adhesion", floor.adhesion), ("gravity", floor.gravity)] {
                if !(v >= 0.0 && v.is_finite()) {
                    return input(format!("the {name} must be zero or positive, got {v}"));
                }
            }
        }
        Ok(())
    }

    /// Whether a point (relative to the drop's centre) is in the drop at the start.
    fn inside(&self, x: &[f64]) -> bool {
        match self.shape {
            DropShape::Square => x.iter().all(|v| v.abs() < 0.5 * self.side),
            DropShape::Ellipse { e } => {
                let (a, b) = (self.radius() * (1.0 + e), self.radius() / (1.0 + e));
                (x[0] / a).powi(2) + (x[1] / b).powi(2) < 1.0
            }
        }
    }

    /// The floor's dummy particles: a square patch (a strip in 2D) four sides wide under
    /// the drop, wide enough for the film a strong adhesion spreads, as many layers deep
    /// as the kernel's support reaches.
    fn floor_particles<T: Real, const D: usize>(&self, support: f64) -> Result<Vec<Vector<T, D>>> {
        let dp = self.spacing();
        let across = 4 * self.particles_per_side + 2 * (support / dp).ceil() as usize;
        let layers = (support / dp).ceil() as usize;
        let half = 0.5 * across as f64 * dp;
        let mut origin = [-half + 0.5 * dp; D];
        origin[D - 1] = -(layers as f64 - 0.5) * dp;
        let mut counts = [across; D];
        counts[D - 1] = layers;
        lattice::<T, D>(dp, origin, counts)
    }

    pub fn build<T: Real, const D: usize, K: Kernel>(&self) -> Result<DropletScene<T, D, K>> {
        self.check(D)?;
        let dp = self.spacing();
        let h = self.smoothing_length();
        let morris = self.model == SurfaceTensionModel::Morris;
        // Morris: the lattice fills the periodic box, centred on the drop; free surfaces:
        // the lattice over the drop's bounding square (cube) only, or the free-surface
        // ellipse's rings; on a floor, the square itself, standing on x_D = 0.
        let extent = if morris {
            self.box_side()
        } else {
            2.0 * self.radius() * 1.2 + self.side
        };
        let n = (extent / dp).round() as usize;
        let mut x = Vec::new();
        let mut colour = Vec::new();
        let rings = match self.shape {
            DropShape::Ellipse { e } if self.free_surface_force() => Some(e),
            _ => None,
        };
        if self.floor.is_some() {
            let mut origin = [0.5 * (dp - self.side); D];
            origin[D - 1] = 0.5 * dp;
            x = lattice::<T, D>(dp, origin, [self.particles_per_side; D])?;
        } else if let Some(e) = rings {
            let centre = 0.5 * n as f64 * dp;
            x = ellipse_rings(self.radius(), e, dp, centre);
        } else {
            let centre = 0.5 * n as f64 * dp;
            for p in lattice::<T, D>(dp, [0.5 * dp; D], [n; D])? {
                let relative: [f64; D] = std::array::from_fn(|k| p[k].f64() - centre);
                let liquid = self.inside(&relative);
                if liquid || morris {
                    x.push(p);
                    colour.push(T::of(if liquid { 1.0 } else { 0.0 }));
                }
            }
        }
        let tait = TaitFluid {
            rho0: self.rho0,
            c0: self.sound_speed,
            gamma: 1.0,
        };
        // The rings hold the ellipse's area exactly; the free-surface ellipse starts at its
        // Young-Laplace pressure, so that no breathing mode starts with it.
        let (volume, pressure) = match rings {
            Some(_) => (
                PI * self.radius() * self.radius() / x.len() as f64,
                self.young_laplace(),
            ),
            None => (dp.powi(D as i32), 0.0),
        };
        let mut fluid = tait.fluid(x, volume, |_| pressure);
        fluid.nu = T::of(self.nu);
        fluid.delta = T::of(self.delta);
        if morris {
            fluid.colour = colour;
            fluid.sigma = T::of(self.sigma);
            fluid.normal_threshold = T::of(0.01 / h);
        } else if self.free_surface_force() {
            // A free surface's gradient is about 0.5 / dp at the surface layer, 0.14 / dp a
            // layer in and 0.02 / dp two layers in: Morris's 0.01 / h trusted the disorder
            // inside the drop too, and the drop broke up.
            fluid.sigma = T::of(self.sigma);
            fluid.normal_threshold = T::of(0.1 / h);
        } else {
            fluid.cohesion = T::of(self.sigma);
            fluid.cohesion_radius = T::of(K::SUPPORT * h);
        }
        let on_floor = self.floor.is_some();
        let mut gravity = Vector::<T, D>::zeros();
        if let Some(floor) = self.floor {
            fluid.adhesion = T::of(floor.adhesion);
            gravity[D - 1] = T::of(-floor.gravity);
            fluid.g = gravity;
        }
        let terms = FluidTerms {
            scheme: Scheme::Wcsph,
            density: DensityModel::Continuity,
            diffusion: DensityDiffusion::MolteniColagrossi.unless_zero(self.delta),
            artificial_viscosity: false,
            viscosity: PhysicalViscosity::Morris,
            transport_velocity: false,
            shifting: ShiftingModel::None,
            average_pressure: false,
            no_slip: false,
            gravity: on_floor,
            // The floor pushes and never pulls: its suction would be an adhesion of its
            // own, stronger than Akinci's (beta 1000 = 25 gamma changed nothing with it).
            clip_negative_wall_pressure: on_floor,
        };
        let mut scene = Scene::<T, D, K>::new(h)?;
        let f = scene.add("fluid", fluid);
        let w = if on_floor {
            let x = self.floor_particles(K::SUPPORT * h)?;
            Some(scene.add("floor", tait.walls(x, dp.powi(D as i32), gravity)))
        } else {
            None
        };
        add_wcsph(&mut scene, f, w, &terms);
        add_surface_tension(&mut scene, f, self.model, w);
        if morris {
            let l = n as f64 * dp;
            let axes: Vec<usize> = (0..D).collect();
            scene.set_periodic([0.0; D], [l; D], &axes)?;
        }
        scene.prepare()?;
        Ok(DropletScene {
            scene,
            fluid: f.index,
            setup: self.clone(),
        })
    }
}

pub struct DropletScene<T: Real, const D: usize, K: Kernel> {
    pub scene: Scene<T, D, K>,
    pub fluid: usize,
    pub setup: DropletSetup,
}

/// What the droplet looks like at one time.
#[derive(Clone, Copy, Debug, serde::Serialize)]
pub struct DropletSample {
    pub t: f64,
    /// Mean pressure inside (within R / 2 of the drop's centre) minus outside (beyond R +
    /// 3 h, Morris; zero for Akinci's free surface).
    pub pressure_jump: f64,
    /// (largest - smallest) / mean of the drop's radius over up to 36 directions from its
    /// centre in 2D, 100 in 3D (0 for a circle; about 0.34 for the square at the start).
    pub radius_spread: f64,
    /// The drop's second moments' difference (Ixx - Iyy) / (Ixx + Iyy): the mode-2
    /// deformation along x.
    pub deformation: f64,
    pub kinetic_energy: f64,
    /// On a floor: the contact angle (degrees) of the circular cap of the drop's height
    /// and area (`Cap::angle`; 180 where the drop is no cap).
    pub contact_angle: Option<f64>,
}

impl<T: Real, const D: usize, K: Kernel> DropletScene<T, D, K> {
    pub fn sample(&self, t: f64) -> DropletSample {
        sample(&self.scene, self.fluid, &self.setup, t)
    }

    /// The drop's cap on the floor (the sessile drop), now.
    pub fn cap(&self) -> Cap {
        let x = self.scene.positions(self.fluid);
        cap(x, centroid(x), self.setup.spacing())
    }
}

/// The droplet of `setup`, system `fluid` of `scene`, at time t.
pub fn sample<T: Real, const D: usize, K: Kernel>(
    s: &Scene<T, D, K>,
    fluid: usize,
    setup: &DropletSetup,
    t: f64,
) -> DropletSample {
    let x = s.positions(fluid);
    let p = s.field(fluid, "p").expect("a fluid has a pressure");
    let colour = s.field(fluid, "colour").filter(|c| c.len() == x.len());
    let liquid = |i: usize| colour.as_ref().is_none_or(|c| c.get(i, 0).f64() > 0.5);
    let at = |i: usize| x[i].map(|v| v.f64());
    let drop: Vec<usize> = (0..x.len()).filter(|&i| liquid(i)).collect();
    // The centre: the drop does not cross the periodic faces (it is centred in the box).
    let c = drop
        .iter()
        .fold(Vector::<f64, D>::zeros(), |c, &i| c + at(i))
        / drop.len() as f64;
    let r_of = |i: usize| at(i) - c;
    let radius = setup.radius();
    let h = setup.smoothing_length();
    let mean = |ids: &mut dyn Iterator<Item = usize>| {
        let (sum, count) = ids.fold((0.0, 0usize), |(s, n), i| (s + p.get(i, 0).f64(), n + 1));
        if count > 0 {
            sum / count as f64
        } else {
            0.0
        }
    };
    let inside = mean(
        &mut drop
            .iter()
            .copied()
            .filter(|&i| r_of(i).norm() < 0.5 * radius),
    );
    let outside = if colour.is_some() {
        mean(&mut (0..x.len()).filter(|&i| !liquid(i) && r_of(i).norm() > radius + 3.0 * h))
    } else {
        0.0
    };
    // The drop's radius in a set of directions: its farthest particle in each one's
    // bin, plus half a spacing (the particle's own extent). A bin spans about three
    // surface particles at least, so that none falls between two of them.
    let bins = DirectionBins::<D>::new(radius / setup.spacing());
    let mut reach = vec![0.0f64; bins.count()];
    let (mut ixx, mut iyy) = (0.0, 0.0);
    for &i in &drop {
        let d = r_of(i);
        let k = bins.of(&d);
        reach[k] = reach[k].max(d.norm());
        ixx += d[0] * d[0];
        iyy += d[1] * d[1];
    }
    let half = 0.5 * setup.spacing();
    let (lo, hi, sum) = reach
        .iter()
        .fold((f64::INFINITY, 0.0f64, 0.0), |(lo, hi, s), r| {
            (lo.min(r + half), hi.max(r + half), s + r + half)
        });
    DropletSample {
        t,
        pressure_jump: inside - outside,
        radius_spread: (hi - lo) / (sum / reach.len() as f64),
        deformation: (ixx - iyy) / (ixx + iyy),
        kinetic_energy: kinetic_energy(s, fluid),
        contact_angle: setup.floor.map(|_| cap(x, c, setup.spacing()).angle()),
    }
}

/// The particles of a circle of radius `radius` about (`centre`, `centre`) on rings a
/// spacing `dp` apart, each ring's particles as close to dp apart as its length allows
/// (every other ring turned by half a spacing), stretched to the ellipse of semi-axes
/// R (1 + e) and R / (1 + e), which has the circle's area.
fn ellipse_rings<T: Real, const D: usize>(
    radius: f64,
    e: f64,
    dp: f64,
    centre: f64,
) -> Vec<Vector<T, D>> {
    let rings = ((radius / dp).round() as usize).max(1);
    let mut x = Vec::new();
    for k in 0..rings {
        let r = (k as f64 + 0.5) * radius / rings as f64;
        let count = ((2.0 * PI * r / dp).round() as usize).max(1);
        for j in 0..count {
            let phi = 2.0 * PI * (j as f64 + 0.5 * (k % 2) as f64) / count as f64;
            let at = [r * phi.cos() * (1.0 + e), r * phi.sin() / (1.0 + e)];
            x.push(Vector::<T, D>::from_fn(|i, _| T::of(centre + at[i])));
        }
    }
    x
}

/// A sessile drop's cap: its height above the floor x_D = 0 (to the top particle's outer
/// edge, half a spacing above its centre), its volume (area in 2D: the particles' dp^D),
/// and its base half-width (the particles within a spacing of the floor, to their edge).
#[derive(Clone, Copy, Debug)]
pub struct Cap {
    pub dimensions: usize,
    pub height: f64,
    pub volume: f64,
    pub base_half_width: f64,
    /// Particles below the floor's face (that went into the wall).
    pub below_floor: usize,
}

impl Cap {
    /// The contact angle (degrees) of the circular cap (spherical in 3D) of this height and
    /// volume: the root of V / H^D = f(theta), with f(theta) = (theta - sin theta cos
    /// theta) / (1 - cos theta)^2 in 2D and pi (2 - 3 cos theta + cos^3 theta) / (3 (1 -
    /// cos theta)^3) in 3D, both falling from infinity at 0 to their values at 180
    /// degrees. The height and the volume are what a drop shows best: its base, a row of
    /// particles, is coarse.
    pub fn angle(&self) -> f64 {
        let shape = |theta: f64| {
            let c = theta.cos();
            if self.dimensions == 3 {
                PI * (2.0 - 3.0 * c + c * c * c) / (3.0 * (1.0 - c).powi(3))
            } else {
                (theta - theta.sin() * c) / (1.0 - c).powi(2)
            }
        };
        let target = self.volume / self.height.powi(self.dimensions as i32);
        if !(target.is_finite() && target > shape(PI)) {
            return 180.0;
        }
        let (mut lo, mut hi) = (1e-6, PI);
        for _ in 0..60 {
            let mid = 0.5 * (lo + hi);
            if shape(mid) > target {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        (0.5 * (lo + hi)).to_degrees()
    }
}

/// The cap of the drop at positions `x` with centre `c`, spacing `dp`.
fn cap<T: Real, const D: usize>(x: &[Vector<T, D>], c: Vector<f64, D>, dp: f64) -> Cap {
    let (mut top, mut base, mut below_floor) = (0.0f64, None::<f64>, 0);
    for p in x {
        let up = p[D - 1].f64();
        top = top.max(up);
        below_floor += usize::from(up < 0.0);
        if up < dp {
            let across = (0..D - 1)
                .map(|k| (p[k].f64() - c[k]).powi(2))
                .sum::<f64>()
                .sqrt();
            base = Some(base.unwrap_or(0.0).max(across));
        }
    }
    Cap {
        dimensions: D,
        height: top + 0.5 * dp,
        volume: x.len() as f64 * dp.powi(D as i32),
        base_half_width: base.map_or(0.0, |b| b + 0.5 * dp),
        below_floor,
    }
}

/// Directions from a drop's centre that split its surface into bins of about three
/// surface particles across: in 2D, 8 to 36 equal sectors; in 3D, 8 to 100 points of a
/// Fibonacci lattice on the sphere, each bin the directions nearest to one.
struct DirectionBins<const D: usize> {
    sectors: usize,
    points: Vec<Vector<f64, D>>,
}

impl<const D: usize> DirectionBins<D> {
    /// For a drop `radius` spacings across.
    fn new(radius: f64) -> Self {
        if D == 2 {
            let around = 2.0 * PI * radius;
            let sectors = ((around / 3.0).round() as usize).clamp(8, 36);
            return DirectionBins {
                sectors,
                points: Vec::new(),
            };
        }
        let surface = 4.0 * PI * radius * radius;
        let n = ((surface / 9.0).round() as usize).clamp(8, 100);
        let golden = PI * (3.0 - 5.0_f64.sqrt());
        let points = (0..n)
            .map(|i| {
                let z = 1.0 - (2 * i + 1) as f64 / n as f64;
                let ring = (1.0 - z * z).sqrt();
                let phi = golden * i as f64;
                Vector::<f64, D>::from_fn(|k, _| [ring * phi.cos(), ring * phi.sin(), z][k])
            })
            .collect();
        DirectionBins { sectors: n, points }
    }
    fn count(&self) -> usize {
        self.sectors
    }
    /// The bin of a direction `d` (not normalised).
    fn of(&self, d: &Vector<f64, D>) -> usize {
        if D == 2 {
            let angle = d[1].atan2(d[0]) + PI;
            return ((angle / (2.0 * PI) * self.sectors as f64) as usize).min(self.sectors - 1);
        }
        let mut best = (0, f64::NEG_INFINITY);
        for (k, p) in self.points.iter().enumerate() {
            let c = p.dot(d);
            if c > best.1 {
                best = (k, c);
            }
        }
        best.0
    }
}

pub struct DropletResult<T: Real, const D: usize, K: Kernel> {
    pub droplet: DropletScene<T, D, K>,
    pub stats: RunStats,
    pub samples: Vec<DropletSample>,
}

impl<T: Real, const D: usize, K: Kernel> DropletResult<T, D, K> {
    /// The mean of a sample's value over the last `fraction` of the run.
    pub fn late_mean(&self, fraction: f64, value: impl Fn(&DropletSample) -> f64) -> f64 {
        let from = self.stats.t * (1.0 - fraction);
        let late: Vec<f64> = self
            .samples
            .iter()
            .filter(|s| s.t >= from)
            .map(value)
            .collect();
        late.iter().sum::<f64>() / late.len().max(1) as f64
    }

    /// The mode-2 period: the deformation's, from its extrema (`beam::Oscillation`, as
    /// the beam's and the plate's). `None` with fewer than two extrema.
    pub fn oscillation_period(&self) -> Option<f64> {
        let d: Vec<(f64, f64)> = self.samples.iter().map(|s| (s.t, s.deformation)).collect();
        Oscillation::of(&d).map(|o| o.period)
    }
}

/// Runs the droplet to `opts.t_end`, sampling it `samples` times.
pub fn run_droplet<T: Real, const D: usize, K: Kernel>(
    setup: &DropletSetup,
    opts: &RunOptions,
    samples: usize,
) -> Result<DropletResult<T, D, K>> {
    let mut droplet = setup.build::<T, D, K>()?;
    let (fluid, s) = (droplet.fluid, setup.clone());
    let mut taken = Vec::new();
    let mut probe = Every::new(
        opts.t_end / samples.max(1) as f64,
        |scene: &Scene<T, D, K>, state: &RunState| {
            taken.push(sample(scene, fluid, &s, state.t));
            Ok(())
        },
    );
    let stats = run_scene(
        &mut droplet.scene,
        opts,
        StepSize::cfl(opts.cfl),
        &mut probe,
    )?;
    if taken.last().is_none_or(|l| l.t < stats.t) {
        taken.push(droplet.sample(stats.t));
    }
    Ok(DropletResult {
        droplet,
        stats,
        samples: taken,
    })
}
