//! `vortex_street_2d`: flow past a circular cylinder at Re = U D / nu = 100 between an
//! inflow and an outflow zone, in a domain periodic across (a row of cylinders 8 D apart:
//! blockage D / H = 1/8). By default EDAC with zeroth-order mirroring and the transport
//! velocity (whose background pressure reaches over the zone particles), as
//! TrixiParticles' vortex street. The wake sheds vortices; the Strouhal number
//! St = f D / U comes from the transverse velocity two diameters behind the cylinder, over
//! the second half of the run, against Williamson (1996): St = 0.165 at Re = 100 for a
//! cylinder alone (the blockage of 1/8 raises it; no reference for this periodic row is
//! at hand, so the blockage is reported beside it). Writes `wake.csv` (time, transverse
//! velocity in the probe, fluid particles), the VTK series and `summary.json`
//! (`strouhal`, `errors.strouhal`, `shedding_periods`, `fluid_particle_change`).
//!
//! Without the transport velocity the domain loses its fluid (a tenth per 12 D / U, with
//! either boundary model), and the example warns when the count drifts by over 5 %.

use super::{report_speed, Summary};
use crate::cli::RunArgs;
use crate::methods::fluid::{DensityModel, Scheme};
use crate::methods::open_boundary::BoundaryModel;
use crate::scenes::open_channel::{run_open_channel, OpenChannelSetup, WIDTH};
use crate::{Kernel, Real, Result};
use clap::Parser;
use serde_json::json;

/// Williamson (1996), a cylinder alone at Re = 100 (REFERENCES.md).
pub const STROUHAL_RE100: f64 = 0.165;

#[derive(Parser, Debug, Clone)]
#[command(
    name = "vortex_street_2d",
    about = "2D flow past a cylinder at Re = 100 between open ends: the Strouhal number of the wake",
    long_about = None,
    args_override_self = true
)]
pub struct Cli {
    /// Fluid particles across the domain (8 cylinder diameters): 80 gives 10 per diameter.
    #[arg(long, default_value_t = 80)]
    pub particles_across: usize,
    /// Reynolds number U D / nu.
    #[arg(long, default_value_t = 100.0)]
    pub reynolds: f64,
    /// The fluid's scheme: EDAC or WCSPH.
    #[arg(long, value_parser = crate::cli::named::<Scheme>(), default_value = "edac")]
    pub scheme: Scheme,
    /// WCSPH's density: summation (the kernel sum) or continuity.
    #[arg(long, value_parser = crate::cli::named::<DensityModel>(), default_value = "summation")]
    pub density: DensityModel,
    /// No-slip walls at the top and the bottom instead of a domain periodic across.
    #[arg(long)]
    pub side_walls: bool,
    /// How the zone particles take their state from the fluid: the method of
    /// characteristics, or mirroring (Tafuni et al. 2018), first or zeroth order.
    #[arg(long, value_parser = crate::cli::named::<BoundaryModel>(), default_value = "mirroring-zeroth-order")]
    pub boundary_model: BoundaryModel,
    /// The transport velocity (Adami et al. 2013), which keeps the particles spread (its
    /// background pressure over the zone particles too): on or off.
    #[arg(long, value_parser = crate::cli::named::<bool>(), default_value = "on", action = clap::ArgAction::Set)]
    pub transport_velocity: bool,
    #[command(flatten)]
    pub run: RunArgs,
}

entry_points!("vortex_street_2d");

pub fn run(cli: &Cli) -> Result<Summary> {
    crate::dispatch!(cli.run, QuinticSpline, run_with(cli))
}

/// The frequency of a signal from its upward zero crossings (about its mean) after
/// `t_from`: (crossings - 1) over the time between the first and the last; `None` with
/// fewer than three crossings.
pub fn frequency(samples: &[(f64, f64)], t_from: f64) -> Option<(f64, usize)> {
    let late: Vec<(f64, f64)> = samples.iter().copied().filter(|s| s.0 >= t_from).collect();
    let mean = late.iter().map(|s| s.1).sum::<f64>() / late.len().max(1) as f64;
    let crossings: Vec<f64> = late
        .windows(2)
        .filter(|w| w[0].1 < mean && w[1].1 >= mean)
        .map(|w| w[0].0 + (mean - w[0].1) / (w[1].1 - w[0].1) * (w[1].0 - w[0].0))
        .collect();
    (crossings.len() >= 3).then(|| {
        let periods = crossings.len() - 1;
        (
            periods as f64 / (crossings[periods] - crossings[0]),
            periods,
        )
    })
}

/// The channel the flags describe.
pub fn setup(cli: &Cli) -> OpenChannelSetup {
    let mut setup = OpenChannelSetup::vortex_street(cli.particles_across);
    setup.reynolds = cli.reynolds;
    setup.scheme = cli.scheme;
    setup.density = cli.density;
    setup.side_walls = cli.side_walls;
    setup.model = cli.boundary_model;
    setup.transport_velocity = cli.transport_velocity;
    setup.smoothing_factor = cli.run.smoothing_length.unwrap_or(setup.smoothing_factor);
    setup
}

fn run_with<T: Real, K: Kernel>(cli: &Cli) -> Result<Summary> {
    let a = &cli.run;
    let setup = setup(cli);
    let out = a.out_or("vortex_street_2d");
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
        "scheme".into(),
        crate::Named::name(&setup.scheme).to_string(),
    );
    settings.insert(
        "boundary_model".into(),
        crate::Named::name(&setup.model).to_string(),
    );
    settings.insert(
        "transport_velocity".into(),
        crate::Named::name(&setup.transport_velocity).to_string(),
    );
    let opts = a.options(t_end, integrator, cfl, Some((&out, t_end / 50.0)));
    let threads = a.threads()?;
    // Twenty samples a shedding period at least (St ~ 0.2: a period is 5 D / U).
    let d = setup.reference_length();
    let samples = ((t_end / (0.25 * d / setup.speed)).ceil() as usize).max(100);
    let r = a
        .pool()?
        .install(|| run_open_channel::<T, K>(&setup, &opts, samples))?;
    let rows: Vec<Vec<f64>> = r
        .history
        .iter()
        .map(|h| vec![h.t, h.wake_v, h.fluid_particles as f64])
        .collect();
    crate::summary::write_csv(&out.join("wake.csv"), "time,wake_v,fluid_particles", &rows)?;
    let signal: Vec<(f64, f64)> = r.history.iter().map(|h| (h.t, h.wake_v)).collect();
    let shedding = frequency(&signal, 0.5 * r.stats.t);
    let strouhal = shedding.map(|(f, _)| f * d / setup.speed);
    let mut s =
        crate::summary::summary(&r.channel.scene, &r.stats, threads, &settings, opts.backend);
    if let Some(st) = strouhal {
        s.insert(
            "errors".into(),
            json!({ "strouhal": (st - STROUHAL_RE100).abs() / STROUHAL_RE100 }),
        );
    }
    s.insert("strouhal".into(), json!(strouhal));
    s.insert("strouhal_reference".into(), json!(STROUHAL_RE100));
    s.insert("shedding_periods".into(), json!(shedding.map(|x| x.1)));
    s.insert("blockage".into(), json!(d / WIDTH));
    s.insert("particles_per_diameter".into(), json!(d / setup.spacing()));
    // The domain should hold its fluid: a count that drifts says the open ends do not
    // balance, and the frequency is then that of a draining wake.
    let (first, last) = (
        r.history[0].fluid_particles,
        r.history.last().map_or(0, |h| h.fluid_particles),
    );
    let drift = last as f64 / first.max(1) as f64 - 1.0;
    s.insert("fluid_particle_change".into(), json!(drift));
    crate::summary::write(&out.join("summary.json"), &s)?;
    if drift.abs() > 0.05 {
        eprintln!(
            "warning: the fluid went from {first} to {last} particles ({:+.1} %): the open ends do not balance here, so the Strouhal number below is not a validation",
            drift * 100.0
        );
    }
    match strouhal {
        Some(st) => eprintln!(
            "vortex street at t = {:.2} s: St = {st:.4} over {} periods (Williamson 1996, a cylinder alone at Re 100: {STROUHAL_RE100}; blockage 1/8)",
            r.stats.t,
            shedding.map_or(0, |x| x.1)
        ),
        None => eprintln!(
            "vortex street at t = {:.2} s: no shedding in the second half of the run (fewer than three periods in the wake's probe); run longer (--t-end) or finer (--particles-across)",
            r.stats.t
        ),
    }
    report_speed(&s, &out);
    Ok(s)
}
