//! A 2D channel with open ends: fluid between no-slip dummy-particle walls from x = 0 to
//! x = L, an inflow zone behind x = 0 and an outflow zone beyond x = L (WCSPH, the method
//! of characteristics). Two inflows:
//!
//! - `Inflow::Parabolic` (Poiseuille): the steady profile u(y) = 4 U y (W - y) / W^2 comes
//!   in, against the pressure drop G = 8 nu U / W^2 per unit length that drives it (the
//!   inflow's pressure reference G L, the outflow's 0); fluid starts on that steady state,
//!   so what the run shows is whether the open ends keep it;
//! - `Inflow::Uniform` (pipe flow): a uniform velocity U comes in; the fluid starts at U,
//!   the walls slow it, and the profile develops towards the parabola of the same flow rate
//!   (peak 1.5 U) while the mass in the channel settles.
//!
//! W = 1, rho0 = 1, c0 = 10 times the peak speed, the quintic spline at h = dp; WCSPH
//! (summation density, by default) or EDAC, Adami's viscosity and no-slip walls.

use super::cases::{run_scene, RunOptions};
use super::channel::wall_of;
use super::fluid::ViscousFluid;
use super::open_flow::{add_open_flow, zone_layers, FluidStart, OpenZone, VelocityProfile};
use crate::callbacks::{Every, RunState};
use crate::integrators::{RunStats, StepSize};
use crate::methods::fluid::{
    DensityDiffusion, DensityModel, FluidTerms, PhysicalViscosity, Scheme, ShiftingModel,
};
use crate::methods::open_boundary::BoundaryModel;
use crate::open_boundary::{BoundaryZone, ZoneKind};
use crate::{input, Kernel, Real, Result, Scene, Vector};
use std::sync::Arc;

pub const WIDTH: f64 = 1.0;
pub const RHO0: f64 = 1.0;
/// EDAC's pressure damping coefficient (Ramachandran & Puri 2019's 0.5).
pub const EDAC_ALPHA: f64 = 0.5;

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Inflow {
    /// The steady Poiseuille profile of peak U.
    Parabolic,
    /// A uniform velocity U.
    Uniform,
}

#[derive(Clone, Debug)]
pub struct OpenChannelSetup {
    pub inflow: Inflow,
    /// Fluid particles across the width (the resolution).
    pub particles_across: usize,
    /// The inflow's speed U (the peak of the parabola, or the uniform velocity).
    pub speed: f64,
    /// U W / nu.
    pub reynolds: f64,
    /// The channel's length L in widths.
    pub length: f64,
    pub smoothing_factor: f64,
    /// WCSPH (the default) or EDAC.
    pub scheme: Scheme,
    /// WCSPH: summation density (the default: the particles' crowding shows in the pressure) or
    /// the continuity equation.
    pub density: DensityModel,
    /// Density diffusion coefficient (Molteni-Colagrossi; with the continuity equation).
    pub delta: f64,
    /// The most fluid particles the run may hold (0: twice the initial count).
    pub capacity: usize,
    /// A cylinder in the flow (the vortex street); the Reynolds number is then U D / nu.
    pub cylinder: Option<Cylinder>,
    /// No-slip walls at y = 0 and y = W (true), or a domain periodic across (false).
    pub side_walls: bool,
    /// The outflow leaves its velocity free (the fluid's Shepard average around each zone
    /// particle, the default) or prescribes the developed profile. (The inflow prescribes
    /// all three: with its pressure free, J3 = -rho c (v - v_ref).n feeds back and the
    /// runs here blew up.)
    pub free_outflow_velocity: bool,
    /// The zone at x = L: an outflow (the default), or bidirectional (fluid may come back
    /// in through it, and the zone refills what does).
    pub outflow_kind: ZoneKind,
    /// How the zone particles take their state: the method of characteristics (the
    /// default) or mirroring (the inflow then takes its pressure and density from the
    /// fluid, the outflow its velocity, as Tafuni's).
    pub model: BoundaryModel,
    /// The transport velocity (Adami et al. 2013: background pressure c0^2 rho0, over the
    /// step of CFL 0.25), which keeps the particles spread.
    pub transport_velocity: bool,
}

/// A circular cylinder of no-slip wall particles: its centre's distance from the inflow
/// face and its diameter, in widths; it sits at mid-height.
#[derive(Clone, Copy, Debug)]
pub struct Cylinder {
    pub centre: f64,
    pub diameter: f64,
}

impl OpenChannelSetup {
    pub fn new(inflow: Inflow, particles_across: usize) -> Self {
        OpenChannelSetup {
            inflow,
            particles_across,
            speed: 1.0,
            reynolds: 10.0,
            length: 2.0,
            smoothing_factor: 1.0,
            scheme: Scheme::Wcsph,
            density: DensityModel::Summation,
            delta: 0.1,
            capacity: 0,
            cylinder: None,
            side_walls: true,
            free_outflow_velocity: true,
            outflow_kind: ZoneKind::Outflow,
            model: BoundaryModel::Characteristics,
            transport_velocity: false,
        }
    }

    /// The vortex street: a uniform inflow past a cylinder of diameter W / 8 at 3 W / 8 from
    /// the inflow, in a domain 1.5 W long, periodic across (a row of cylinders 8 D apart:
    /// blockage 1/8), Re = U D / nu = 100; EDAC, zeroth-order mirroring and the transport
    /// velocity (without it the domain drains).
    pub fn vortex_street(particles_across: usize) -> Self {
        let mut s = Self::new(Inflow::Uniform, particles_across);
        s.cylinder = Some(Cylinder {
            centre: 0.375,
            diameter: 0.125,
        });
        s.side_walls = false;
        s.reynolds = 100.0;
        s.length = 1.5;
        s.scheme = Scheme::Edac;
        s.model = BoundaryModel::MirroringZerothOrder;
        s.transport_velocity = true;
        s
    }

    /// The length the Reynolds number is of: the cylinder's diameter, or the width.
    pub fn reference_length(&self) -> f64 {
        self.cylinder.map_or(WIDTH, |c| c.diameter * WIDTH)
    }
    pub fn spacing(&self) -> f64 {
        WIDTH / self.particles_across as f64
    }
    pub fn nu(&self) -> f64 {
        self.speed * self.reference_length() / self.reynolds
    }
    /// The peak speed: U, or 1.5 U once a uniform inflow has developed (or around a
    /// cylinder).
    pub fn peak_speed(&self) -> f64 {
        match self.inflow {
            Inflow::Parabolic => self.speed,
            Inflow::Uniform => 1.5 * self.speed,
        }
    }
    pub fn sound_speed(&self) -> f64 {
        10.0 * self.peak_speed()
    }
    /// The pressure gradient of the developed flow: G = 8 nu U_peak / W^2 (times rho0)
    /// between walls, none in a domain periodic across.
    pub fn pressure_gradient(&self) -> f64 {
        if !self.side_walls {
            return 0.0;
        }
        8.0 * self.nu() * self.peak_speed() / (WIDTH * WIDTH) * RHO0
    }
    /// The developed velocity at height y: Poiseuille's between walls, U without them.
    pub fn developed_velocity(&self, y: f64) -> f64 {
        if !self.side_walls {
            return self.speed;
        }
        4.0 * self.peak_speed() * y * (WIDTH - y) / (WIDTH * WIDTH)
    }
    /// The inflow's velocity at height y.
    pub fn inflow_velocity(&self, y: f64) -> f64 {
        match self.inflow {
            Inflow::Parabolic => self.developed_velocity(y),
            Inflow::Uniform => self.speed,
        }
    }
    /// The flow rate per unit depth the inflow brings: 2/3 U W, or U W.
    pub fn flow_rate(&self) -> f64 {
        match self.inflow {
            Inflow::Parabolic => 2.0 / 3.0 * self.speed * WIDTH,
            Inflow::Uniform => self.speed * WIDTH,
        }
    }
    /// Where the profile is compared with the developed one, in a channel of fluid length
    /// `length`: the middle half of a Poiseuille channel (away from both ends), the last
    /// quarter of a pipe (where the profile has developed).
    pub fn profile_window(&self, length: f64) -> (f64, f64) {
        match self.inflow {
            Inflow::Parabolic => (0.25 * length, 0.75 * length),
            Inflow::Uniform => (0.75 * length, length),
        }
    }
    /// A flow-through time L / U_mean.
    pub fn flow_through_time(&self) -> f64 {
        self.length * WIDTH * WIDTH / self.flow_rate()
    }
    /// The end by default: three flow-through times (and at least nu t / W^2 = 0.5, the
    /// viscous time a profile takes to settle); past a cylinder, 60 D / U (the wake sheds
    /// after 20 to 30, then a dozen periods).
    pub fn default_end_time(&self) -> f64 {
        if let Some(c) = self.cylinder {
            return 60.0 * c.diameter * WIDTH / self.speed;
        }
        (3.0 * self.flow_through_time()).max(0.5 * WIDTH * WIDTH / self.nu())
    }

    pub fn build<T: Real, K: Kernel>(&self) -> Result<OpenChannelScene<T, K>> {
        if self.particles_across < 4 {
            return input(format!(
                "--particles-across must be at least 4, got {}",
                self.particles_across
            ));
        }
        for (name, v) in [
            ("speed", self.speed),
            ("Reynolds number", self.reynolds),
            ("length", self.length),
            ("smoothing length factor", self.smoothing_factor),
        ] {
            if !(v > 0.0 && v.is_finite()) {
                return input(format!("the {name} must be positive, got {v}"));
            }
        }
        let dp = self.spacing();
        let h = self.smoothing_factor * dp;
        let ny = self.particles_across;
        let nx = (self.length * WIDTH / dp).round() as usize;
        let length = nx as f64 * dp;
        // A zone at least one support deep, so the fluid at the face sees a full support.
        let layers = zone_layers::<K>(h, dp);
        let depth = layers as f64 * dp;
        let at = |i: i64, j: i64| {
            Vector::<T, 2>::new(T::of((i as f64 + 0.5) * dp), T::of((j as f64 + 0.5) * dp))
        };
        let lattice = |i0: i64, i1: i64, j0: i64, j1: i64| -> Vec<Vector<T, 2>> {
            (j0..j1)
                .flat_map(|j| (i0..i1).map(move |i| at(i, j)))
                .collect()
        };
        let (nx, ny_i, l) = (nx as i64, ny as i64, layers as i64);
        let mut fluid_x = lattice(0, nx, 0, ny_i);
        let inflow_x = lattice(-l, 0, 0, ny_i);
        let outflow_x = lattice(nx, nx + l, 0, ny_i);
        let mut wall_x = Vec::new();
        if self.side_walls {
            wall_x.extend(lattice(-l, nx + l, -l, 0));
            wall_x.extend(lattice(-l, nx + l, ny_i, ny_i + l));
        }
        if let Some(c) = self.cylinder {
            // The lattice points inside the circle are the cylinder's (a solid disc: the
            // fluid beside it sees full wall layers).
            let centre = [c.centre * WIDTH, 0.5 * WIDTH];
            let r = 0.5 * c.diameter * WIDTH;
            if !(r > dp && centre[0] - r > 0.0 && centre[0] + r < length) {
                return input(format!(
                    "the cylinder (diameter {} W at {} W) must lie inside the channel and span more than a particle spacing",
                    c.diameter, c.centre
                ));
            }
            let inside =
                |p: &Vector<T, 2>| (p[0].f64() - centre[0]).hypot(p[1].f64() - centre[1]) < r;
            wall_x.extend(fluid_x.iter().filter(|p| inside(p)).copied());
            fluid_x.retain(|p| !inside(p));
        }

        let c0 = self.sound_speed();
        let g = self.pressure_gradient();
        let mut scene = Scene::<T, 2, K>::new(h)?;
        let mut wall = wall_of(c0).walls(wall_x, dp * dp, Vector::zeros());
        wall.v_wall = vec![Vector::zeros(); wall.x.len()];
        let w = scene.add("wall", wall);

        // The initial pressure and the inflow's reference: the developed flow's drop, G
        // per unit length to 0 at the outflow (the pipe's entrance adds a little more).
        let p_at = |x: f64| g * (length - x);
        let terms = FluidTerms {
            scheme: self.scheme,
            density: self.density,
            diffusion: DensityDiffusion::MolteniColagrossi.unless_zero(self.delta),
            artificial_viscosity: false,
            viscosity: PhysicalViscosity::Adami,
            transport_velocity: self.transport_velocity,
            shifting: ShiftingModel::None,
            average_pressure: false,
            no_slip: true,
            gravity: false,
            clip_negative_wall_pressure: false,
        };
        let s = self.clone();
        let velocity: VelocityProfile<2> =
            Arc::new(move |x: &[f64; 2]| [s.inflow_velocity(x[1]), 0.0]);
        // The outflow takes its velocity from the fluid unless told to prescribe it;
        // mirroring's inflow takes its density and pressure from the fluid (Tafuni's).
        let zone = |name: &str, zone, x, pressure| OpenZone {
            name: name.into(),
            zone,
            x,
            velocity: velocity.clone(),
            pressure,
            free_velocity: name == "outflow" && self.free_outflow_velocity,
            free_pressure: name == "inflow" && self.model != BoundaryModel::Characteristics,
        };
        let zones = vec![
            zone(
                "inflow",
                BoundaryZone::new(
                    ZoneKind::Inflow,
                    [[0.0, 0.0], [0.0, WIDTH]],
                    [1.0, 0.0],
                    depth,
                )?,
                inflow_x,
                p_at(0.0),
            ),
            zone(
                "outflow",
                BoundaryZone::new(
                    self.outflow_kind,
                    [[length, 0.0], [length, WIDTH]],
                    [-1.0, 0.0],
                    depth,
                )?,
                outflow_x,
                0.0,
            ),
        ];
        let start = FluidStart {
            v: fluid_x
                .iter()
                .map(|x| velocity(&[x[0].f64(), x[1].f64()]))
                .map(|u| Vector::<T, 2>::new(T::of(u[0]), T::of(u[1])))
                .collect(),
            p: fluid_x
                .iter()
                .map(|x| p_at(x[0].f64().clamp(0.0, length)))
                .collect(),
            x: fluid_x,
        };
        let fluid_model = ViscousFluid {
            spacing: dp,
            rho0: RHO0,
            h,
            c0,
            u_max: self.peak_speed(),
            nu: self.nu(),
            edac_alpha: EDAC_ALPHA,
            body_force: [0.0; 3],
        };
        let systems = add_open_flow(
            &mut scene,
            &fluid_model,
            self.delta,
            start,
            zones,
            Some(w),
            self.model,
            &terms,
        )?;
        let fluid = systems.fluid;
        if self.capacity > 0 {
            scene.set_capacity(fluid, self.capacity);
        }
        if !self.side_walls {
            let margin = depth + WIDTH;
            scene.set_periodic([-margin, 0.0], [length + margin, WIDTH], &[1])?;
        }
        scene.prepare()?;
        // The wake's probe: a disc of a quarter diameter two diameters behind the cylinder.
        let probe = self.cylinder.map(|c| {
            let d = c.diameter * WIDTH;
            ([c.centre * WIDTH + 2.0 * d, 0.5 * WIDTH], 0.25 * d)
        });
        Ok(OpenChannelScene {
            scene,
            fluid,
            length,
            probe,
            setup: self.clone(),
        })
    }
}

pub struct OpenChannelScene<T: Real, K: Kernel> {
    pub scene: Scene<T, 2, K>,
    pub fluid: usize,
    /// The fluid's length along x (the lattice's: L rounded to whole spacings).
    pub length: f64,
    /// Where the wake's transverse velocity is sampled (centre, radius), past a cylinder.
    pub probe: Option<([f64; 2], f64)>,
    pub setup: OpenChannelSetup,
}

/// A run's errors against the developed flow, each over its last third: the means of the
/// samples there, since one instant's swings by half its value in the pipe as particles
/// cross the window's edges (6.1 or 12.3 % at 20 across, ten flow-through times, by
/// whether the output's times cut the steps).
#[derive(Clone, Copy, Debug)]
pub struct ChannelErrors {
    /// The relative L2 error of u against the developed profile in the profile window.
    pub velocity_l2: f64,
    /// The mean u in the window times W over the inflow's flow rate, minus 1 (signed).
    pub flow_rate: f64,
    /// The mass that came in and went out over the last third, and (in - out) / in.
    pub mass_in: f64,
    pub mass_out: f64,
    pub mass_balance: f64,
    /// The change of the mass in the channel over the last third, relative.
    pub mass_change: f64,
    /// The velocity L2 error at the end alone.
    pub velocity_l2_at_end: f64,
    /// The profile window the errors are over (`OpenChannelSetup::profile_window`).
    pub window: (f64, f64),
}

/// What the channel holds at one time.
#[derive(Clone, Copy, Debug, Default)]
pub struct ChannelSample {
    pub t: f64,
    pub fluid_particles: usize,
    /// The mass in the channel (the fluid's), and what came in and went out so far.
    pub mass: f64,
    pub mass_in: f64,
    pub mass_out: f64,
    /// The mean u of the fluid in the middle half of the channel, and in its last quarter.
    pub mean_u_middle: f64,
    pub mean_u_outlet: f64,
    /// The relative L2 error of u against the developed profile in the profile window.
    pub profile_l2: f64,
    /// The mean transverse velocity in the wake's probe (0 without a cylinder).
    pub wake_v: f64,
}

impl<T: Real, K: Kernel> OpenChannelScene<T, K> {
    /// (x, y, u) of every fluid particle.
    pub fn particles(&self) -> Vec<(f64, f64, f64)> {
        particles(&self.scene, self.fluid)
    }

    /// The relative L2 error of u against the developed profile, over the fluid in
    /// x0 <= x < x1.
    pub fn velocity_l2_error(&self, x0: f64, x1: f64) -> f64 {
        profile_l2(&self.setup, &self.particles(), (x0, x1))
    }

    pub fn sample(&self, t: f64) -> ChannelSample {
        sample(&self.scene, self.sampling(), t)
    }

    fn sampling(&self) -> Sampling<'_> {
        Sampling {
            setup: &self.setup,
            fluid: self.fluid,
            length: self.length,
            probe: self.probe,
        }
    }
}

fn profile_l2(
    setup: &OpenChannelSetup,
    particles: &[(f64, f64, f64)],
    (x0, x1): (f64, f64),
) -> f64 {
    let (mut num, mut den) = (0.0, 0.0);
    for &(x, y, u) in particles {
        if x < x0 || x >= x1 {
            continue;
        }
        let e = setup.developed_velocity(y);
        num += (u - e) * (u - e);
        den += e * e;
    }
    (num / den).sqrt()
}

fn particles<T: Real, K: Kernel>(scene: &Scene<T, 2, K>, fluid: usize) -> Vec<(f64, f64, f64)> {
    let x = scene.positions(fluid);
    let v = scene.field(fluid, "v").expect("a fluid has a velocity");
    x.iter()
        .enumerate()
        .map(|(i, p)| (p[0].f64(), p[1].f64(), v.get(i, 0).f64()))
        .collect()
}

/// Where a channel's samples look: its fluid system, its length, its wake's probe.
#[derive(Clone, Copy)]
struct Sampling<'a> {
    setup: &'a OpenChannelSetup,
    fluid: usize,
    length: f64,
    probe: Option<([f64; 2], f64)>,
}

fn sample<T: Real, K: Kernel>(scene: &Scene<T, 2, K>, at: Sampling, t: f64) -> ChannelSample {
    let (fluid, length, probe) = (at.fluid, at.length, at.probe);
    let m = scene.field(fluid, "m").expect("a fluid has masses");
    let mass = (0..m.len()).map(|i| m.get(i, 0).f64()).sum();
    let (mut mass_in, mut mass_out) = (0.0, 0.0);
    for b in 0..scene.open_boundary_count() {
        let f = scene.flux(b);
        mass_in += f.mass_in;
        mass_out += f.mass_out;
    }
    let fluid_particles = particles(scene, fluid);
    let mean = |x0: f64, x1: f64| {
        let u: Vec<f64> = fluid_particles
            .iter()
            .filter(|p| p.0 >= x0 && p.0 < x1)
            .map(|p| p.2)
            .collect();
        u.iter().sum::<f64>() / u.len().max(1) as f64
    };
    let wake_v = probe.map_or(0.0, |(c, r)| {
        let x = scene.positions(fluid);
        let v = scene.field(fluid, "v").expect("a fluid has a velocity");
        let inside: Vec<f64> = (0..x.len())
            .filter(|&i| (x[i][0].f64() - c[0]).hypot(x[i][1].f64() - c[1]) < r)
            .map(|i| v.get(i, 1).f64())
            .collect();
        inside.iter().sum::<f64>() / inside.len().max(1) as f64
    });
    ChannelSample {
        t,
        wake_v,
        fluid_particles: m.len(),
        mass,
        mass_in,
        mass_out,
        mean_u_middle: mean(0.25 * length, 0.75 * length),
        mean_u_outlet: mean(0.75 * length, length),
        profile_l2: profile_l2(at.setup, &fluid_particles, at.setup.profile_window(length)),
    }
}

pub struct OpenChannelResult<T: Real, K: Kernel> {
    pub channel: OpenChannelScene<T, K>,
    pub stats: RunStats,
    /// The samples over the run, the first at t = 0.
    pub history: Vec<ChannelSample>,
}

impl<T: Real, K: Kernel> OpenChannelResult<T, K> {
    /// The run's errors over its last third (`ChannelErrors`).
    pub fn errors(&self) -> ChannelErrors {
        let h = &self.history;
        let (third, end) = (h[h.len() * 2 / 3], h[h.len() - 1]);
        let last = &h[h.len() * 2 / 3..];
        let mean =
            |f: &dyn Fn(&ChannelSample) -> f64| last.iter().map(f).sum::<f64>() / last.len() as f64;
        let s = &self.channel.setup;
        let mean_u = mean(&|c| match s.inflow {
            Inflow::Parabolic => c.mean_u_middle,
            Inflow::Uniform => c.mean_u_outlet,
        });
        let (came, went) = (end.mass_in - third.mass_in, end.mass_out - third.mass_out);
        let window = s.profile_window(self.channel.length);
        ChannelErrors {
            velocity_l2: mean(&|c| c.profile_l2),
            flow_rate: mean_u * WIDTH / s.flow_rate() - 1.0,
            mass_in: came,
            mass_out: went,
            mass_balance: (came - went) / came.max(f64::MIN_POSITIVE),
            mass_change: (end.mass - third.mass) / third.mass,
            velocity_l2_at_end: self.channel.velocity_l2_error(window.0, window.1),
            window,
        }
    }
}

/// Runs the channel, sampling it `samples` times (and at t = 0).
pub fn run_open_channel<T: Real, K: Kernel>(
    setup: &OpenChannelSetup,
    opts: &RunOptions,
    samples: usize,
) -> Result<OpenChannelResult<T, K>> {
    let mut channel = setup.build::<T, K>()?;
    let at = Sampling {
        setup,
        fluid: channel.fluid,
        length: channel.length,
        probe: channel.probe,
    };
    let mut history = vec![channel.sample(0.0)];
    let mut probe = Every::new(
        opts.t_end / samples.max(1) as f64,
        |scene: &Scene<T, 2, K>, st: &RunState| {
            history.push(sample(scene, at, st.t));
            Ok(())
        },
    );
    let stats = run_scene(
        &mut channel.scene,
        opts,
        StepSize::cfl(opts.cfl),
        &mut probe,
    )?;
    Ok(OpenChannelResult {
        channel,
        stats,
        history,
    })
}
