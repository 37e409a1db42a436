//! Monaghan's (1994) elliptic drop: a circle of fluid, no gravity, no walls, started with
//! the straining flow u = -A0 x, v = A0 y, stretches into an ellipse whose semi-axes follow
//! an ordinary differential equation (the incompressible solution). A free-surface case
//! with large deformation: the test of tensile clumping at a stretching surface.

use super::cases::{run_scene, RunOptions};
use super::fluid::{add_wcsph, DensityDiffusion, FluidTerms, TaitFluid};
use super::taylor_green::min_pair_distance;
use crate::callbacks::{Every, RunState};
use crate::integrators::{RunStats, StepSize};
use crate::setups::sphere;
use crate::{input, Kernel, Real, Result, Scene, Vector};

#[derive(Clone, Debug)]
pub struct EllipticDropSetup {
    /// Particles across the radius (the resolution).
    pub particles_per_radius: usize,
    pub radius: f64,
    /// A0, the initial strain rate (1/s).
    pub strain_rate: f64,
    pub rho0: f64,
    /// Monaghan's c0 = 1400 m/s: 14 times the largest initial speed A0 R.
    pub sound_speed: f64,
    /// Tait exponent (7 for water, as Monaghan's).
    pub gamma: f64,
    pub smoothing_factor: f64,
    /// Monaghan viscosity (0 leaves the term out).
    pub alpha: f64,
    pub diffusion: DensityDiffusion,
    pub delta: f64,
}

impl EllipticDropSetup {
    /// Monaghan (1994): R = 1 m, A0 = 100 /s, rho0 = 1000, c0 = 1400 m/s, Tait gamma 7;
    /// here with the dam break's Molteni-Colagrossi diffusion and alpha.
    pub fn new(particles_per_radius: usize) -> Self {
        EllipticDropSetup {
            particles_per_radius,
            radius: 1.0,
            strain_rate: 100.0,
            rho0: 1000.0,
            sound_speed: 1400.0,
            gamma: 7.0,
            smoothing_factor: 1.3,
            alpha: 0.02,
            diffusion: DensityDiffusion::MolteniColagrossi,
            delta: 0.1,
        }
    }

    pub fn spacing(&self) -> f64 {
        self.radius / self.particles_per_radius as f64
    }

    pub fn build<T: Real, K: Kernel>(&self) -> Result<EllipticDropScene<T, K>> {
        if self.particles_per_radius < 4 {
            return input(format!(
                "--particles-per-radius must be at least 4, got {}",
                self.particles_per_radius
            ));
        }
        for (name, v) in [
            ("radius", self.radius),
            ("sound speed", self.sound_speed),
            ("reference density", self.rho0),
            ("Tait exponent", self.gamma),
            ("smoothing length factor", self.smoothing_factor),
        ] {
            if !(v > 0.0 && v.is_finite()) {
                return input(format!("the drop's {name} must be positive, got {v}"));
            }
        }
        for (name, v) in [
            ("strain rate", self.strain_rate),
            ("alpha", self.alpha),
            ("delta", self.delta),
        ] {
            if !(v >= 0.0 && v.is_finite()) {
                return input(format!(
                    "the drop's {name} must be zero or positive, got {v}"
                ));
            }
        }
        let dp = self.spacing();
        let x = sphere::<T, 2>(dp, [0.0, 0.0], self.radius, None)?;
        let (a0, r2) = (self.strain_rate, self.radius * self.radius);
        let tait = TaitFluid {
            rho0: self.rho0,
            c0: self.sound_speed,
            gamma: self.gamma,
        };
        // The incompressible flow's pressure at t = 0 (dA/dt = 0 while a = 1):
        // p = rho0 A0^2 (R^2 - x^2 - y^2) / 2, zero on the surface.
        let mut fluid = tait.fluid(x, dp * dp, |x| {
            0.5 * self.rho0 * a0 * a0 * (r2 - x.norm_squared().f64()).max(0.0)
        });
        fluid.v = fluid
            .x
            .iter()
            .map(|x| Vector::<T, 2>::new(T::of(-a0) * x[0], T::of(a0) * x[1]))
            .collect();
        fluid.alpha = T::of(self.alpha);
        fluid.delta = T::of(self.delta);
        let terms = FluidTerms::wcsph_continuity(self.diffusion, self.alpha, self.delta, false);
        let mut scene = Scene::<T, 2, K>::new(self.smoothing_factor * dp)?;
        let f = scene.add("fluid", fluid);
        add_wcsph(&mut scene, f, None, &terms);
        scene.prepare()?;
        Ok(EllipticDropScene {
            scene,
            fluid: f.index,
            setup: self.clone(),
        })
    }

    /// The incompressible solution's semi-axes (major along y, minor along x) at time t:
    /// dA/dt = A^2 (a^4 - 1) / (a^4 + 1), da/dt = -a A from A = A0, a = 1 (Monaghan 1994),
    /// integrated by classical Runge-Kutta in steps far below the flow's time 1 / A0.
    pub fn exact_axes(&self, t: f64) -> (f64, f64) {
        let rhs = |(big_a, a): (f64, f64)| {
            let a4 = a.powi(4);
            (big_a * big_a * (a4 - 1.0) / (a4 + 1.0), -a * big_a)
        };
        let steps = ((t * self.strain_rate * 1e4).ceil() as usize).max(1);
        let h = t / steps as f64;
        let mut y = (self.strain_rate, 1.0);
        for _ in 0..steps {
            let k1 = rhs(y);
            let k2 = rhs((y.0 + 0.5 * h * k1.0, y.1 + 0.5 * h * k1.1));
            let k3 = rhs((y.0 + 0.5 * h * k2.0, y.1 + 0.5 * h * k2.1));
            let k4 = rhs((y.0 + h * k3.0, y.1 + h * k3.1));
            y.0 += h / 6.0 * (k1.0 + 2.0 * k2.0 + 2.0 * k3.0 + k4.0);
            y.1 += h / 6.0 * (k1.1 + 2.0 * k2.1 + 2.0 * k3.1 + k4.1);
        }
        (self.radius / y.1, self.radius * y.1)
    }
}

pub struct EllipticDropScene<T: Real, K: Kernel> {
    pub scene: Scene<T, 2, K>,
    pub fluid: usize,
    pub setup: EllipticDropSetup,
}

/// The second moments (mean x^2, mean y^2) of a system's positions about the origin.
fn second_moments<T: Real, K: Kernel>(scene: &Scene<T, 2, K>, fluid: usize) -> (f64, f64) {
    let x = scene.positions(fluid);
    let (sx, sy) = x.iter().fold((0.0, 0.0), |(a, b), p| {
        (a + p[0].f64().powi(2), b + p[1].f64().powi(2))
    });
    (sx / x.len() as f64, sy / x.len() as f64)
}

/// One sample of the drop: time, semi-axes measured and exact.
#[derive(Clone, Copy, Debug)]
pub struct AxesSample {
    pub t: f64,
    pub major: f64,
    pub minor: f64,
    pub exact_major: f64,
    pub exact_minor: f64,
}

pub struct EllipticDropResult<T: Real, K: Kernel> {
    pub drop: EllipticDropScene<T, K>,
    pub stats: RunStats,
    pub axes: Vec<AxesSample>,
    /// The smallest pair distance over the spacing over all samples.
    pub min_pair_distance: f64,
    /// The smallest pair distance over what the straining flow alone leaves of the
    /// spacing, dp minor / R (the flow squeezes the lattice along x by that factor): well
    /// below 1 is clumping, not kinematics.
    pub min_pair_distance_strained: f64,
}

impl<T: Real, K: Kernel> EllipticDropResult<T, K> {
    /// |major / exact - 1| at the last sample.
    pub fn major_axis_error(&self) -> f64 {
        self.axes
            .last()
            .map(|s| (s.major / s.exact_major - 1.0).abs())
            .unwrap_or(f64::NAN)
    }
    /// The largest |major / exact - 1| over the run.
    pub fn max_major_axis_error(&self) -> f64 {
        self.axes
            .iter()
            .map(|s| (s.major / s.exact_major - 1.0).abs())
            .fold(0.0, f64::max)
    }
}

/// Runs the drop to `opts.t_end`, sampling its semi-axes `samples` times.
///
/// The semi-axes come from the second moments: a uniform ellipse of semi-axes (a, b) has
/// mean x^2 = a^2 / 4, and the straining flow maps every lattice point as it maps the
/// ellipse, so major(t) = R sqrt(<y^2>(t) / <y^2>(0)) is exact for the lattice's circle
/// too, whatever its ragged edge.
pub fn run_elliptic_drop<T: Real, K: Kernel>(
    setup: &EllipticDropSetup,
    opts: &RunOptions,
    samples: usize,
) -> Result<EllipticDropResult<T, K>> {
    let mut drop = setup.build::<T, K>()?;
    let fluid = drop.fluid;
    let (mx0, my0) = second_moments(&drop.scene, fluid);
    let spacing = setup.spacing();
    let mut axes = Vec::new();
    let mut min_distance = f64::INFINITY;
    let mut min_strained = f64::INFINITY;
    let mut probe = Every::new(
        opts.t_end / samples.max(1) as f64,
        |scene: &Scene<T, 2, K>, state: &RunState| {
            let (mx, my) = second_moments(scene, fluid);
            let (exact_major, exact_minor) = setup.exact_axes(state.t);
            let minor = setup.radius * (mx / mx0).sqrt();
            axes.push(AxesSample {
                t: state.t,
                major: setup.radius * (my / my0).sqrt(),
                minor,
                exact_major,
                exact_minor,
            });
            let d = min_pair_distance(scene, fluid, spacing);
            min_distance = min_distance.min(d);
            min_strained = min_strained.min(d * setup.radius / minor);
            Ok(())
        },
    );
    let step = StepSize::cfl(opts.cfl);
    let stats = run_scene(&mut drop.scene, opts, step, &mut probe)?;
    Ok(EllipticDropResult {
        drop,
        stats,
        axes,
        min_pair_distance: min_distance,
        min_pair_distance_strained: min_strained,
    })
}
