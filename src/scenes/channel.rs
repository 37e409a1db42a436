//! Poiseuille flow driven by a body force: a channel of width W between no-slip
//! dummy-particle walls, periodic along x, started from rest. The velocity is
//! u(y, t) = g / (2 nu) y (W - y) - sum over odd n of 4 g W^2 / (nu pi^3 n^3)
//! sin(n pi y / W) exp(-n^2 pi^2 nu t / W^2): the steady parabola less a transient that
//! has decayed to 0.7 % of the peak by nu t / W^2 = 0.5 (the default end).

use super::cases::{run_scene, RunOptions};
pub use super::fluid::FlowModel;
use super::fluid::{add_viscous_fluid, check_viscous_flow, ViscousFluid};
use crate::callbacks::{Every, RunState};
use crate::integrators::{RunStats, StepSize};
use crate::methods::wcsph::TaitFluid;
use crate::{input, Kernel, Real, Result, Scene, Vector};
use std::f64::consts::PI;

/// Channel width, peak velocity of the steady profile, density.
pub const WIDTH: f64 = 1.0;
pub const U_MAX: f64 = 1.0;
pub const RHO0: f64 = 1.0;

#[derive(Clone, Debug)]
pub struct ChannelSetup {
    /// Fluid particles across the width (the resolution).
    pub particles_across: usize,
    /// U_MAX W / nu.
    pub reynolds: f64,
    pub smoothing_factor: f64,
    pub model: FlowModel,
}

impl ChannelSetup {
    /// Re = 10, the flow model of the cavity (EDAC, transport velocity, Adami viscosity).
    pub fn new(particles_across: usize) -> Self {
        ChannelSetup {
            particles_across,
            reynolds: 10.0,
            smoothing_factor: 1.0,
            model: FlowModel::default(),
        }
    }
    pub fn spacing(&self) -> f64 {
        WIDTH / self.particles_across as f64
    }
    pub fn smoothing_length(&self) -> f64 {
        self.smoothing_factor * self.spacing()
    }
    pub fn nu(&self) -> f64 {
        U_MAX * WIDTH / self.reynolds
    }
    /// The body force that drives the steady peak velocity U_MAX: g = 8 nu U_MAX / W^2.
    pub fn body_force(&self) -> f64 {
        8.0 * self.nu() * U_MAX / (WIDTH * WIDTH)
    }
    /// c0 = 10 U_MAX: Mach 0.1.
    pub fn sound_speed(&self) -> f64 {
        10.0 * U_MAX
    }
    /// The end time by default: nu t / W^2 = 0.5.
    pub fn default_end_time(&self) -> f64 {
        0.5 * WIDTH * WIDTH / self.nu()
    }

    /// The exact velocity at height y (0 at the lower wall) and time t.
    pub fn velocity(&self, y: f64, t: f64) -> f64 {
        let (g, nu, w) = (self.body_force(), self.nu(), WIDTH);
        let steady = g / (2.0 * nu) * y * (w - y);
        let transient: f64 = (0..200)
            .map(|k| (2 * k + 1) as f64)
            .map(|n| {
                4.0 * g * w * w / (nu * PI.powi(3) * n.powi(3))
                    * (n * PI * y / w).sin()
                    * (-n * n * PI * PI * nu * t / (w * w)).exp()
            })
            .sum();
        steady - transient
    }

    pub fn build<T: Real, K: Kernel>(&self) -> Result<ChannelScene<T, K>> {
        check_viscous_flow(self.particles_across, self.reynolds, self.smoothing_factor)?;
        let dp = self.spacing();
        let h = self.smoothing_length();
        let radius = K::SUPPORT * h;
        // Periodic along x: the box must be three support radii long; the flow does not
        // depend on x, so no longer.
        let nx = ((3.05 * radius / dp).ceil() as usize).max(4);
        let length = nx as f64 * dp;
        let ny = self.particles_across;
        let layers = (radius / dp).ceil() as usize;
        let at = |i: usize, j: i64| {
            Vector::<T, 2>::new(T::of((i as f64 + 0.5) * dp), T::of((j as f64 + 0.5) * dp))
        };
        let fluid_x: Vec<Vector<T, 2>> = (0..ny as i64)
            .flat_map(|j| (0..nx).map(move |i| (i, j)))
            .map(|(i, j)| at(i, j))
            .collect();
        let wall_rows = (-(layers as i64)..0).chain(ny as i64..(ny + layers) as i64);
        let wall_x: Vec<Vector<T, 2>> = wall_rows
            .flat_map(|j| (0..nx).map(move |i| (i, j)))
            .map(|(i, j)| at(i, j))
            .collect();
        if fluid_x.is_empty() {
            return input("the channel holds no fluid particle");
        }
        let g = self.body_force();
        let c0 = self.sound_speed();
        let mut scene = Scene::<T, 2, K>::new(h)?;
        // The walls extrapolate the pressure with the body force, as with gravity.
        let mut wall = wall_of(c0).walls(wall_x, dp * dp, Vector::<T, 2>::new(T::of(g), T::zero()));
        wall.v_wall = vec![Vector::zeros(); wall.x.len()];
        let w = scene.add("wall", wall);
        let terms = self.model.terms(true, true);
        let viscous = ViscousFluid {
            spacing: dp,
            rho0: RHO0,
            h,
            c0,
            u_max: U_MAX,
            nu: self.nu(),
            edac_alpha: self.model.edac_alpha,
            body_force: [g, 0.0, 0.0],
        };
        let count = fluid_x.len();
        let fluid = add_viscous_fluid(
            &mut scene,
            &viscous,
            fluid_x,
            vec![Vector::zeros(); count],
            &vec![0.0; count],
            Some(w),
            &terms,
        );
        let top = (ny + layers) as f64 * dp;
        scene.set_periodic([0.0, -top], [length, 2.0 * top], &[0])?;
        scene.prepare()?;
        Ok(ChannelScene {
            scene,
            fluid,
            length,
            setup: self.clone(),
        })
    }
}

/// The equation of state the channels' walls extrapolate with: linear (gamma 1) at RHO0.
pub fn wall_of(c0: f64) -> TaitFluid {
    TaitFluid {
        rho0: RHO0,
        c0,
        gamma: 1.0,
    }
}

pub struct ChannelScene<T: Real, K: Kernel> {
    pub scene: Scene<T, 2, K>,
    pub fluid: usize,
    /// The periodic length along x.
    pub length: f64,
    pub setup: ChannelSetup,
}

impl<T: Real, K: Kernel> ChannelScene<T, K> {
    /// (y, u) of every fluid particle.
    pub fn profile(&self) -> Vec<(f64, f64)> {
        let x = self.scene.positions(self.fluid);
        let v = self
            .scene
            .field(self.fluid, "v")
            .expect("a fluid has a velocity");
        x.iter()
            .enumerate()
            .map(|(i, p)| (p[1].f64(), v.get(i, 0).f64()))
            .collect()
    }

    /// The relative L2 error of u over the particles against the exact u at time t.
    pub fn velocity_l2_error(&self, t: f64) -> f64 {
        let (mut num, mut den) = (0.0, 0.0);
        for (y, u) in self.profile() {
            let e = self.setup.velocity(y, t);
            num += (u - e) * (u - e);
            den += e * e;
        }
        (num / den).sqrt()
    }

    /// The mean velocity over the particles against the exact one at time t (the flow
    /// rate's error, signed: positive when the flow is too fast).
    pub fn flow_rate_error(&self, t: f64) -> f64 {
        let (mean, exact) = mean_velocity(&self.scene, self.fluid, &self.setup, t);
        (mean - exact) / exact
    }
}

/// The fluid's mean u at time t, and the exact one at the particles' heights.
fn mean_velocity<T: Real, K: Kernel>(
    scene: &Scene<T, 2, K>,
    fluid: usize,
    setup: &ChannelSetup,
    t: f64,
) -> (f64, f64) {
    let x = scene.positions(fluid);
    let v = scene.field(fluid, "v").expect("a fluid has a velocity");
    let n = x.len().max(1) as f64;
    let mean = (0..x.len()).map(|i| v.get(i, 0).f64()).sum::<f64>() / n;
    let exact = x.iter().map(|p| setup.velocity(p[1].f64(), t)).sum::<f64>() / n;
    (mean, exact)
}

pub struct ChannelResult<T: Real, K: Kernel> {
    pub channel: ChannelScene<T, K>,
    pub stats: RunStats,
    /// (t, mean u, exact mean u) at 100 times.
    pub history: Vec<(f64, f64, f64)>,
}

pub fn run_channel<T: Real, K: Kernel>(
    setup: &ChannelSetup,
    opts: &RunOptions,
) -> Result<ChannelResult<T, K>> {
    let mut channel = setup.build::<T, K>()?;
    let fluid = channel.fluid;
    let mut history = Vec::new();
    let s = setup.clone();
    let mut probe = Every::new(
        opts.t_end / 100.0,
        |scene: &Scene<T, 2, K>, st: &RunState| {
            let (mean, exact) = mean_velocity(scene, fluid, &s, st.t);
            history.push((st.t, mean, exact));
            Ok(())
        },
    );
    let stats = run_scene(
        &mut channel.scene,
        opts,
        StepSize::cfl(opts.cfl),
        &mut probe,
    )?;
    Ok(ChannelResult {
        channel,
        stats,
        history,
    })
}
