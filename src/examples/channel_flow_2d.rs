//! 2D channel flow driven by a body force (Poiseuille): periodic along x, no-slip
//! dummy-particle walls, started from rest, Re = 10 by default. Writes
//! `velocity_profile.csv` (y, u, u_exact of every fluid particle at the end),
//! `mean_velocity.csv` (time, mean u, exact), the VTK series and `summary.json` with the
//! relative L2 velocity error and the flow rate's error against the exact solution.

use super::{report_speed, Summary};
use crate::cli::{FlowModelArgs, RunArgs};
use crate::scenes::channel::{run_channel, ChannelSetup};
use crate::{Kernel, Real, Result};
use clap::Parser;
use serde_json::json;

#[derive(Parser, Debug, Clone)]
#[command(
    name = "channel_flow_2d",
    about = "2D Poiseuille flow driven by a body force (periodic, no-slip walls)",
    long_about = None,
    args_override_self = true
)]
pub struct Cli {
    /// Fluid particles across the channel's width.
    #[arg(long, default_value_t = 20)]
    pub particles_across: usize,
    /// Reynolds number U_max W / nu of the steady flow.
    #[arg(long, default_value_t = 10.0)]
    pub reynolds: f64,
    #[command(flatten)]
    pub model: FlowModelArgs,
    #[command(flatten)]
    pub run: RunArgs,
}

entry_points!("channel_flow_2d");

pub fn run(cli: &Cli) -> Result<Summary> {
    crate::dispatch!(cli.run, QuinticSpline, run_with(cli))
}

fn run_with<T: Real, K: Kernel>(cli: &Cli) -> Result<Summary> {
    let a = &cli.run;
    let flow = cli.model.parse()?;
    let mut setup = ChannelSetup::new(cli.particles_across);
    setup.reynolds = cli.reynolds;
    setup.model = flow;
    setup.smoothing_factor = a.smoothing_length.unwrap_or(setup.smoothing_factor);
    let out = a.out_or("channel_flow_2d");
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
    crate::cli::add_flow_settings(&flow, &mut settings);
    crate::study::expect("channel_flow_2d", &settings, a.quiet);
    let opts = a.options(t_end, integrator, cfl, Some((&out, t_end / 50.0)));
    let threads = a.threads()?;
    let r = a.pool()?.install(|| run_channel::<T, K>(&setup, &opts))?;
    let t = r.stats.t;
    let c = &r.channel;
    let rows: Vec<Vec<f64>> = c
        .profile()
        .into_iter()
        .map(|(y, u)| vec![y, u, setup.velocity(y, t)])
        .collect();
    crate::summary::write_csv(&out.join("velocity_profile.csv"), "y,u,u_exact", &rows)?;
    let rows: Vec<Vec<f64>> = r.history.iter().map(|h| vec![h.0, h.1, h.2]).collect();
    crate::summary::write_csv(&out.join("mean_velocity.csv"), "time,mean_u,exact", &rows)?;
    let l2 = c.velocity_l2_error(t);
    let flow_rate = c.flow_rate_error(t);
    let mut s = crate::summary::summary(&c.scene, &r.stats, threads, &settings, opts.backend);
    s.insert(
        "errors".into(),
        json!({ "velocity_l2": l2, "flow_rate": flow_rate.abs() }),
    );
    s.insert("flow_rate_signed_error".into(), json!(flow_rate));
    s.insert("particle_spacing".into(), json!(setup.spacing()));
    s.insert("channel_length".into(), json!(c.length));
    s.insert("body_force".into(), json!(setup.body_force()));
    s.insert("viscosity_nu".into(), json!(setup.nu()));
    crate::summary::write(&out.join("summary.json"), &s)?;
    eprintln!(
        "channel at t = {t:.3} s: velocity L2 error {:.2} %, flow rate {:+.2} % against the exact solution",
        l2 * 100.0,
        flow_rate * 100.0
    );
    report_speed(&s, &out);
    Ok(s)
}
