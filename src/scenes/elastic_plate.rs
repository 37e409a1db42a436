//! A water column resting on an elastic plate clamped at both ends (O'Connor & Rogers
//! 2021; TrixiParticles' `validation/hydrostatic_water_column_2d`): TLSPH coupled both
//! ways to WCSPH. At rest the plate's mid-span deflection is the clamped-clamped plate's
//! under the water's weight and its own, q L^4 / (384 D).

use super::cases::{run_scene, RunOptions};
use super::fluid::{add_wcsph, DensityDiffusion, FluidTerms, TaitFluid};
use super::structure::{add_solid, couple_to_wcsph, ElasticMaterial, SolidSpec};
use crate::callbacks::{Every, RunState};
use crate::integrators::{RunStats, StepSize};
use crate::methods::tlsph::{StructureDamping, TlsphSolid};
use crate::methods::wcsph::WcsphFluid;
use crate::setups::lattice;
use crate::{input, Handle, Kernel, Real, Result, Scene, Vector};

/// beta L of a clamped-clamped beam's first mode: cos bL cosh bL = 1.
const CLAMPED_FIRST_MODE_BL: f64 = 4.730;

#[derive(Clone, Debug)]
pub struct ElasticPlateSetup {
    /// Particles across the plate's thickness (cell centres: the spacing is t / n).
    pub particles_thick: usize,
    /// The free span L between the clamps.
    pub span: f64,
    pub thickness: f64,
    pub material: ElasticMaterial,
    pub water_height: f64,
    pub rho0: f64,
    pub gravity: f64,
    /// Artificial sound speed over sqrt(g H).
    pub sound_speed_factor: f64,
    pub smoothing_factor: f64,
    /// The fluid's particle spacing over the plate's: 1, the same; 2, a plate twice as
    /// fine as the water on it. Each system has its own smoothing length,
    /// `smoothing_factor` times its own spacing.
    pub fluid_spacing_ratio: f64,
    pub alpha: f64,
    pub delta: f64,
    /// Columns of clamped plate particles beyond each end, and layers of the side walls.
    pub wall_layers: usize,
    /// The plate's velocity damping (1/s); `None`: critical for its first dry mode, 2 omega_1.
    pub damping: Option<f64>,
    /// Adami's moving-wall term in the plate's pressure extrapolation.
    pub moving_wall: bool,
}

impl ElasticPlateSetup {
    /// O'Connor & Rogers (2021): water 2 m high on a plate 1 m long and 0.05 m thick,
    /// E = 67.5e9 Pa, nu = 0.3, rho = 2700 kg/m^3; the fluid as the dam break's.
    pub fn new(particles_thick: usize) -> Self {
        ElasticPlateSetup {
            particles_thick,
            span: 1.0,
            thickness: 0.05,
            material: ElasticMaterial {
                density: 2700.0,
                young: 67.5e9,
                poisson: 0.3,
            },
            water_height: 2.0,
            rho0: 1000.0,
            gravity: 9.81,
            sound_speed_factor: 20.0,
            smoothing_factor: std::f64::consts::SQRT_2,
            fluid_spacing_ratio: 1.0,
            alpha: 0.02,
            delta: 0.1,
            wall_layers: 3,
            damping: None,
            moving_wall: true,
        }
    }

    /// The plate's particle spacing.
    pub fn spacing(&self) -> f64 {
        self.thickness / self.particles_thick as f64
    }

    /// The water's (and the side walls') particle spacing.
    pub fn fluid_spacing(&self) -> f64 {
        self.fluid_spacing_ratio * self.spacing()
    }

    pub fn sound_speed(&self) -> f64 {
        self.sound_speed_factor * (self.gravity * self.water_height).sqrt()
    }

    /// The plane-strain flexural rigidity D = E t^3 / (12 (1 - nu^2)).
    pub fn rigidity(&self) -> f64 {
        let m = &self.material;
        m.young * self.thickness.powi(3) / (12.0 * (1.0 - m.poisson * m.poisson))
    }

    /// The first dry mode's angular frequency, (4.730 / L)^2 sqrt(D / (rho_s t)).
    pub fn first_mode(&self) -> f64 {
        (CLAMPED_FIRST_MODE_BL / self.span).powi(2)
            * (self.rigidity() / (self.material.density * self.thickness)).sqrt()
    }

    pub fn damping(&self) -> f64 {
        self.damping.unwrap_or(2.0 * self.first_mode())
    }

    /// The analytic mid-span deflection (negative: down), q L^4 / (384 D) with q the
    /// water's pressure rho0 g H plus the plate's weight rho_s g t.
    pub fn exact_deflection(&self) -> f64 {
        let q = self.rho0 * self.gravity * self.water_height
            + self.material.density * self.gravity * self.thickness;
        -q * self.span.powi(4) / (384.0 * self.rigidity())
    }

    /// The window the steady deflection is averaged over, and the run's unit of time: the
    /// column's slowest acoustic period 4 H / c0 (closed below, free above); without
    /// water, the plate's first period.
    pub fn slowest_period(&self) -> f64 {
        if self.water_height > 0.0 {
            4.0 * self.water_height / self.sound_speed()
        } else {
            2.0 * std::f64::consts::PI / self.first_mode()
        }
    }

    pub fn build<T: Real, K: Kernel>(&self) -> Result<ElasticPlateScene<T, K>> {
        if self.particles_thick < 2 {
            return input(format!(
                "the plate needs at least 2 particles across its thickness, got {}",
                self.particles_thick
            ));
        }
        for (name, v) in [
            ("span", self.span),
            ("thickness", self.thickness),
            ("reference density", self.rho0),
            ("sound speed factor", self.sound_speed_factor),
            ("smoothing length factor", self.smoothing_factor),
            ("fluid spacing ratio", self.fluid_spacing_ratio),
        ] {
            if !(v > 0.0 && v.is_finite()) {
                return input(format!("the {name} must be positive, got {v}"));
            }
        }
        if !(self.water_height >= 0.0 && self.water_height.is_finite()) {
            return input(format!(
                "the water height must be zero (the plate alone) or positive, got {}",
                self.water_height
            ));
        }
        if let Some(d) = self.damping {
            if !(d >= 0.0 && d.is_finite()) {
                return input(format!(
                    "the plate's damping must be zero or positive, got {d}"
                ));
            }
        }
        let (dp, dp_fluid) = (self.spacing(), self.fluid_spacing());
        let water = self.water_height > 0.0;
        // The water fills the span and its height in whole cells of its own spacing.
        if water {
            for (name, len) in [("span", self.span), ("water height", self.water_height)] {
                let n = len / dp_fluid;
                if (n - n.round()).abs() > 1e-6 * n.max(1.0) {
                    return input(format!(
                        "the {name} ({len} m) is not a whole number of fluid spacings \
                         ({dp_fluid} m): choose a fluid spacing ratio that divides it"
                    ));
                }
            }
        }
        let cells = |len: f64| (len / dp).round() as usize;
        // The clamped columns run on under the side walls, whose layers are the fluid's.
        let l = (self.wall_layers as f64 * self.fluid_spacing_ratio - 1e-9).ceil() as usize;
        let nx = cells(self.span);
        // Cell centres throughout: the plate's cells below y = 0 running on under the side
        // walls, where they are clamped; the water above (`add_water`).
        let plate_x = lattice::<T, 2>(
            dp,
            [(0.5 - l as f64) * dp, 0.5 * dp - self.thickness],
            [nx + 2 * l, self.particles_thick],
        )?;
        let clamped: Vec<bool> = plate_x
            .iter()
            .map(|p| p[0].f64() < 0.0 || p[0].f64() > self.span)
            .collect();
        let mut scene = Scene::<T, 2, K>::new(self.smoothing_factor * dp_fluid)?;
        let f = if water {
            Some(self.add_water(&mut scene)?)
        } else {
            None
        };
        let mid = self.mid_span_particles(&plate_x);
        let s = add_solid(
            &mut scene,
            "plate",
            SolidSpec {
                positions: plate_x,
                clamped,
                spacing: dp,
                material: self.material,
                gravity: [0.0, -self.gravity],
                hourglass: 0.0,
            },
        )?;
        scene.set_smoothing_length(s, self.smoothing_factor * dp)?;
        scene.get_mut(s).damping = T::of(self.damping());
        if self.damping() > 0.0 {
            scene.update(s, (StructureDamping,));
        }
        // (The clamp again after the fluid's force; the plate alone has it from add_solid,
        // and damping leaves its particles, at rest, at rest.)
        if let Some(f) = f {
            couple_to_wcsph(&mut scene, s, f, self.moving_wall, true);
        }
        Ok(ElasticPlateScene {
            scene,
            fluid: f.map(|f| f.index),
            solid: s.index,
            mid,
            setup: self.clone(),
        })
    }

    /// The water column at rest (hydrostatic) above the plate, between side walls of
    /// `wall_layers` layers, and its passes.
    fn add_water<T: Real, K: Kernel>(
        &self,
        scene: &mut Scene<T, 2, K>,
    ) -> Result<Handle<WcsphFluid<T, 2>>> {
        let dp = self.fluid_spacing();
        let cells = |len: f64| (len / dp).round() as usize;
        let (nx, l) = (cells(self.span), self.wall_layers);
        let fluid_x = lattice::<T, 2>(dp, [0.5 * dp, 0.5 * dp], [nx, cells(self.water_height)])?;
        let wall_x: Vec<Vector<T, 2>> = lattice::<f64, 2>(
            dp,
            [(0.5 - l as f64) * dp, 0.5 * dp],
            [nx + 2 * l, cells(1.25 * self.water_height)],
        )?
        .into_iter()
        .filter(|x| x[0] < 0.0 || x[0] > self.span)
        .map(|x| x.map(T::of))
        .collect();
        let g = Vector::<T, 2>::new(T::zero(), T::of(-self.gravity));
        // The dam break's equation of state (Tait exponent 1).
        let tait = TaitFluid {
            rho0: self.rho0,
            c0: self.sound_speed(),
            gamma: 1.0,
        };
        let mut fluid = tait.fluid(fluid_x, dp * dp, |x| {
            self.rho0 * self.gravity * (self.water_height - x[1].f64())
        });
        fluid.alpha = T::of(self.alpha);
        fluid.delta = T::of(self.delta);
        fluid.g = g;
        let f = scene.add("fluid", fluid);
        let w = scene.add("wall", tait.walls(wall_x, dp * dp, g));
        let terms = FluidTerms::wcsph_continuity(
            DensityDiffusion::MolteniColagrossi,
            self.alpha,
            self.delta,
            true,
        );
        add_wcsph(scene, f, Some(w), &terms);
        Ok(f)
    }

    /// The particles on the plate's middle line nearest mid-span (two columns when the
    /// span holds an even number of cells).
    fn mid_span_particles<T: Real>(&self, x: &[Vector<T, 2>]) -> Vec<usize> {
        let dp = self.spacing();
        let tol = 0.5 * dp + 1e-9 * dp;
        let nearest_row = x
            .iter()
            .map(|p| (p[1].f64() + 0.5 * self.thickness).abs())
            .fold(f64::INFINITY, f64::min);
        (0..x.len())
            .filter(|&i| {
                let p = x[i];
                (p[0].f64() - 0.5 * self.span).abs() <= tol
                    && (p[1].f64() + 0.5 * self.thickness).abs() <= nearest_row + 1e-9 * dp
            })
            .collect()
    }
}

pub struct ElasticPlateScene<T: Real, K: Kernel> {
    pub scene: Scene<T, 2, K>,
    /// The water (none for the plate alone).
    pub fluid: Option<usize>,
    pub solid: usize,
    /// The plate particles whose mean vertical displacement is the mid-span deflection.
    pub mid: Vec<usize>,
    pub setup: ElasticPlateSetup,
}

pub struct ElasticPlateResult<T: Real, K: Kernel> {
    pub plate: ElasticPlateScene<T, K>,
    pub stats: RunStats,
    /// (t, mid-span deflection).
    pub deflection: Vec<(f64, f64)>,
}

impl<T: Real, K: Kernel> ElasticPlateResult<T, K> {
    /// The mean, smallest and largest deflection over the last acoustic period of the
    /// column (the whole run if shorter).
    pub fn steady(&self) -> (f64, f64, f64) {
        let t_end = self.deflection.last().map(|d| d.0).unwrap_or(0.0);
        let from = t_end - self.plate.setup.slowest_period();
        let window: Vec<f64> = self
            .deflection
            .iter()
            .filter(|d| d.0 >= from)
            .map(|d| d.1)
            .collect();
        let n = window.len().max(1) as f64;
        (
            window.iter().sum::<f64>() / n,
            window.iter().copied().fold(f64::INFINITY, f64::min),
            window.iter().copied().fold(f64::NEG_INFINITY, f64::max),
        )
    }
}

/// Builds and runs the case to `opts.t_end`, sampling the mid-span deflection `samples`
/// times per acoustic period.
pub fn run_elastic_plate<T: Real, K: Kernel>(
    setup: &ElasticPlateSetup,
    opts: &RunOptions,
    samples: usize,
) -> Result<ElasticPlateResult<T, K>> {
    let mut plate = setup.build::<T, K>()?;
    let (solid, mid) = (plate.solid, plate.mid.clone());
    let mut deflection = Vec::new();
    let interval = setup.slowest_period() / samples.max(1) as f64;
    let mut probe = Every::new(interval, |scene: &Scene<T, 2, K>, state: &RunState| {
        let h = scene.handle(solid).expect("the plate is a TLSPH solid");
        let s: &TlsphSolid<T, 2> = scene.get(h);
        let uy: f64 = mid.iter().map(|&i| (s.x[i][1] - s.x0[i][1]).f64()).sum();
        deflection.push((state.t, uy / mid.len() as f64));
        Ok(())
    });
    let stats = run_scene(&mut plate.scene, opts, StepSize::cfl(opts.cfl), &mut probe)?;
    Ok(ElasticPlateResult {
        plate,
        stats,
        deflection,
    })
}
