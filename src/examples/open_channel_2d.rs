//! The open-channel examples: `poiseuille_flow_2d` (the steady parabola in, a prescribed
//! pressure out) and `pipe_flow_2d` (a uniform velocity in, the profile develops). Both
//! write `velocity_profile.csv` (x, y, u, the developed u of every fluid particle at the
//! end), `history.csv` (time, fluid particles, mass in the channel, mass in and out so
//! far, mean u in the middle and at the outlet, the profile's L2 error), the VTK series
//! (fluid and zones, with particle ids) and `summary.json` with the errors against the
//! developed profile over the last third of the run (`velocity_l2_at_end`: at the end).

use super::{parse_flags, report_speed, Summary};
use crate::cli::RunArgs;
use crate::methods::fluid::{DensityModel, Scheme};
use crate::methods::open_boundary::BoundaryModel;
use crate::open_boundary::ZoneKind;
use crate::scenes::open_channel::{run_open_channel, Inflow, OpenChannelSetup};
use crate::{Kernel, Real, Result};
use clap::Parser;
use serde_json::json;

#[derive(Parser, Debug, Clone)]
pub struct ChannelArgs {
    /// Fluid particles across the channel's width.
    #[arg(long, default_value_t = 20)]
    pub particles_across: usize,
    /// Reynolds number U W / nu (U: the inflow's peak, or uniform, speed).
    #[arg(long, default_value_t = 10.0)]
    pub reynolds: f64,
    /// The channel's length in widths.
    #[arg(long, default_value_t = 2.0)]
    pub length: f64,
    /// The fluid's scheme: WCSPH or EDAC.
    #[arg(long, value_parser = crate::cli::named::<Scheme>(), default_value = "wcsph")]
    pub scheme: Scheme,
    /// WCSPH's density: summation (the kernel sum) or continuity.
    #[arg(long, value_parser = crate::cli::named::<DensityModel>(), default_value = "summation")]
    pub density: DensityModel,
    /// Density diffusion coefficient (Molteni-Colagrossi, with --density continuity; 0: none).
    #[arg(long, default_value_t = 0.1)]
    pub delta: f64,
    /// Prescribe the outflow's velocity (the developed profile) instead of taking it from
    /// the fluid.
    #[arg(long)]
    pub prescribe_outflow_velocity: bool,
    /// How the zone particles take their state from the fluid: the method of
    /// characteristics, or mirroring (Tafuni et al. 2018), first or zeroth order.
    #[arg(long, value_parser = crate::cli::named::<BoundaryModel>(), default_value = "characteristics")]
    pub boundary_model: BoundaryModel,
    /// The transport velocity (Adami et al. 2013), which keeps the particles spread (its
    /// background pressure over the zone particles too): on or off.
    #[arg(long, value_parser = crate::cli::named::<bool>(), default_value = "off", action = clap::ArgAction::Set)]
    pub transport_velocity: bool,
    /// Make the zone at the outlet bidirectional (fluid may flow back in through it)
    /// instead of an outflow.
    #[arg(long)]
    pub bidirectional_outflow: bool,
    /// The most fluid particles the run may hold [default: twice the initial count].
    #[arg(long)]
    pub capacity: Option<usize>,
    #[command(flatten)]
    pub run: RunArgs,
}

pub fn run(inflow: Inflow, name: &str, cli: &ChannelArgs) -> Result<Summary> {
    crate::dispatch!(cli.run, QuinticSpline, run_with(inflow, name, cli))
}

impl ChannelArgs {
    /// The channel these flags describe, with this inflow.
    pub fn setup(&self, inflow: Inflow) -> OpenChannelSetup {
        let mut setup = OpenChannelSetup::new(inflow, self.particles_across);
        setup.reynolds = self.reynolds;
        setup.length = self.length;
        setup.delta = self.delta;
        setup.density = self.density;
        setup.scheme = self.scheme;
        setup.free_outflow_velocity = !self.prescribe_outflow_velocity;
        setup.model = self.boundary_model;
        setup.transport_velocity = self.transport_velocity;
        if self.bidirectional_outflow {
            setup.outflow_kind = ZoneKind::Bidirectional;
        }
        setup.capacity = self.capacity.unwrap_or(0);
        setup.smoothing_factor = self.run.smoothing_length.unwrap_or(setup.smoothing_factor);
        setup
    }
}

fn run_with<T: Real, K: Kernel>(inflow: Inflow, name: &str, cli: &ChannelArgs) -> Result<Summary> {
    let a = &cli.run;
    let setup = cli.setup(inflow);
    let out = a.out_or(name);
    let t_end = a.t_end.unwrap_or(setup.default_end_time());
    let integrator = a.integrator()?;
    let cfl = a.cfl()?;
    let mut settings = a.settings(
        Some((K::NAME, setup.smoothing_factor)),
        integrator,
        Some(cfl),
        t_end,
    );
    settings.insert(
        "particles_across".into(),
        setup.particles_across.to_string(),
    );
    settings.insert("reynolds".into(), crate::cli::number(setup.reynolds));
    settings.insert(
        "boundary_model".into(),
        crate::Named::name(&setup.model).to_string(),
    );
    settings.insert(
        "transport_velocity".into(),
        crate::Named::name(&setup.transport_velocity).to_string(),
    );
    settings.insert(
        "outflow".into(),
        format!("{:?}", setup.outflow_kind).to_lowercase(),
    );
    settings.insert(
        "scheme".into(),
        format!("{:?}", setup.scheme).to_lowercase(),
    );
    let opts = a.options(t_end, integrator, cfl, Some((&out, t_end / 50.0)));
    let threads = a.threads()?;
    let r = a
        .pool()?
        .install(|| run_open_channel::<T, K>(&setup, &opts, 100))?;
    let c = &r.channel;
    let l = c.length;
    let rows: Vec<Vec<f64>> = c
        .particles()
        .into_iter()
        .map(|(x, y, u)| vec![x, y, u, setup.developed_velocity(y)])
        .collect();
    crate::summary::write_csv(
        &out.join("velocity_profile.csv"),
        "x,y,u,u_developed",
        &rows,
    )?;
    let rows: Vec<Vec<f64>> = r
        .history
        .iter()
        .map(|h| {
            vec![
                h.t,
                h.fluid_particles as f64,
                h.mass,
                h.mass_in,
                h.mass_out,
                h.mean_u_middle,
                h.mean_u_outlet,
                h.profile_l2,
            ]
        })
        .collect();
    crate::summary::write_csv(
        &out.join("history.csv"),
        "time,fluid_particles,mass,mass_in,mass_out,mean_u_middle,mean_u_outlet,profile_l2",
        &rows,
    )?;
    // The errors over the last third: of the profile where the flow is developed (the
    // middle half of a Poiseuille channel, the last quarter of a pipe), of the mean
    // velocity there against the inflow's flow rate, and of the mass balance.
    let e = r.errors();
    let (x0, x1) = e.window;
    let end = r.history.last().copied().unwrap_or_default();
    let mut s = crate::summary::summary(&c.scene, &r.stats, threads, &settings, opts.backend);
    s.insert(
        "errors".into(),
        json!({
            "velocity_l2": e.velocity_l2,
            "flow_rate": e.flow_rate.abs(),
            "mass_balance": e.mass_balance.abs(),
        }),
    );
    s.insert("flow_rate_signed_error".into(), json!(e.flow_rate));
    s.insert("velocity_l2_at_end".into(), json!(e.velocity_l2_at_end));
    s.insert("mass_change_last_third".into(), json!(e.mass_change));
    s.insert("mass_in_last_third".into(), json!(e.mass_in));
    s.insert("mass_out_last_third".into(), json!(e.mass_out));
    s.insert("fluid_particles_end".into(), json!(end.fluid_particles));
    s.insert("particle_spacing".into(), json!(setup.spacing()));
    s.insert("channel_length".into(), json!(l));
    s.insert("viscosity_nu".into(), json!(setup.nu()));
    s.insert("profile_window".into(), json!([x0, x1]));
    crate::summary::write(&out.join("summary.json"), &s)?;
    eprintln!(
        "{name} at t = {:.3} s, over the last third: velocity L2 error {:.2} % against the developed profile in x = [{x0:.2}, {x1:.2}), \
         flow rate {:+.2} %, mass in {:.4}, out {:.4} ({:+.2} %), mass in the channel {:+.2} %",
        r.stats.t,
        e.velocity_l2 * 100.0,
        e.flow_rate * 100.0,
        e.mass_in,
        e.mass_out,
        e.mass_balance * 100.0,
        e.mass_change * 100.0
    );
    report_speed(&s, &out);
    Ok(s)
}

/// `poiseuille_flow_2d`: the steady parabola in, the pressure drop that drives it.
pub mod poiseuille_flow_2d {
    use super::*;

    #[derive(Parser, Debug, Clone)]
    #[command(
        name = "poiseuille_flow_2d",
        about = "2D Poiseuille flow between open ends: the parabolic profile in, a prescribed pressure out",
        long_about = None,
        args_override_self = true
    )]
    pub struct Cli {
        #[command(flatten)]
        pub channel: ChannelArgs,
    }

    entry_points!("poiseuille_flow_2d");

    pub fn run(cli: &Cli) -> Result<Summary> {
        super::run(Inflow::Parabolic, "poiseuille_flow_2d", &cli.channel)
    }
}

/// `pipe_flow_2d`: a uniform velocity in, the profile develops along the channel.
pub mod pipe_flow_2d {
    use super::*;

    #[derive(Parser, Debug, Clone)]
    #[command(
        name = "pipe_flow_2d",
        about = "2D channel flow between open ends: a uniform velocity in, the profile develops, the mass settles",
        long_about = None,
        args_override_self = true
    )]
    pub struct Cli {
        #[command(flatten)]
        pub channel: ChannelArgs,
    }

    entry_points!("pipe_flow_2d");

    pub fn run(cli: &Cli) -> Result<Summary> {
        super::run(Inflow::Uniform, "pipe_flow_2d", &cli.channel)
    }
}
