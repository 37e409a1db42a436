//! 2D Taylor-Green vortex, Re = 100 on the periodic unit square: EDAC with the transport
//! velocity and Adami's viscosity by default (Ramachandran & Puri 2019), WCSPH with
//! `--scheme wcsph`. Writes `decay.csv` (time, max_velocity, exact), the VTK series
//! (`fluid.pvd`) and `summary.json` with the L1 velocity error against the exact solution
//! at the end and the fitted decay rate of the peak velocity.

use clap::Parser;
use serde_json::json;
use sph::cli::{FlowArgs, RunArgs};
use sph::scenes::cases::RunOptions;
use sph::scenes::taylor_green::{run_taylor_green, TaylorGreenSetup};
use sph::{Kernel, Real};

#[derive(Parser, Debug)]
#[command(about = "2D Taylor-Green vortex (periodic, EDAC or WCSPH)", long_about = None)]
struct Cli {
    #[command(flatten)]
    flow: FlowArgs,
    #[command(flatten)]
    run: RunArgs,
}

fn run<T: Real, K: Kernel>(cli: &Cli) -> sph::Result<()> {
    let a = &cli.run;
    let mut setup = TaylorGreenSetup::new(cli.flow.particles_per_side);
    let flow = cli.flow.parse()?;
    setup.reynolds = cli.flow.reynolds;
    setup.scheme = flow.scheme;
    setup.viscosity = flow.viscosity;
    setup.transport_velocity = flow.transport_velocity;
    setup.average_pressure = flow.average_pressure;
    setup.edac_alpha = cli.flow.edac_alpha;
    setup.smoothing_factor = a.smoothing_length.unwrap_or(setup.smoothing_factor);
    let out = a.out_or("taylor_green_vortex_2d");
    let t_end = a.t_end.unwrap_or(2.0);
    let opts = RunOptions {
        t_end,
        integrator: a.integrator()?,
        cfl: a.cfl()?,
        vtk: Some((out.clone(), a.output_interval.unwrap_or(t_end / 50.0))),
        quiet: a.quiet,
        backend: a.backend(),
    };
    let threads = a.threads()?;
    let result = a
        .pool()?
        .install(|| run_taylor_green::<T, K>(&setup, &opts, 200))?;
    let rows: Vec<Vec<f64>> = result.decay.iter().map(|d| vec![d.0, d.1, d.2]).collect();
    sph::summary::write_csv(&out.join("decay.csv"), "time,max_velocity,exact", &rows)?;

    let t = result.stats.t;
    let l1 = result.tgv.velocity_l1_error(t);
    let rate = result.fitted_decay_rate();
    let exact_rate = setup.decay_rate();
    let rate_error = (rate - exact_rate).abs() / exact_rate.abs();
    let mut s = sph::summary::summary(
        &result.tgv.scene,
        &result.stats,
        threads,
        opts.integrator.name(),
        opts.backend,
    );
    s.insert(
        "errors".into(),
        json!({ "velocity_l1": l1, "decay_rate": rate_error }),
    );
    s.insert("scheme".into(), json!(setup.scheme.name()));
    s.insert("viscosity".into(), json!(setup.viscosity.name()));
    s.insert("transport_velocity".into(), json!(setup.transport_velocity));
    s.insert("average_pressure".into(), json!(setup.average_pressure));
    s.insert("reynolds".into(), json!(setup.reynolds));
    s.insert("particles_per_side".into(), json!(setup.particles_per_side));
    s.insert("particle_spacing".into(), json!(setup.spacing()));
    s.insert("fitted_decay_rate".into(), json!(rate));
    s.insert("exact_decay_rate".into(), json!(exact_rate));
    s.insert(
        "min_pair_distance_over_spacing".into(),
        json!(result.min_pair_distance),
    );
    sph::summary::write(&out.join("summary.json"), &s)?;
    eprintln!(
        "Taylor-Green at t = {t:.3}: L1 velocity error {:.2} %, decay rate {rate:.4} (exact {exact_rate:.4}, {:.2} % off), \
         smallest pair distance {:.2} dp",
        l1 * 100.0,
        rate_error * 100.0,
        result.min_pair_distance
    );
    eprintln!(
        "{} particles, {} steps, {:.1} s wall, {:.2} M particle-steps/s; output in {}",
        result.tgv.scene.particles(),
        result.stats.time_steps,
        result.stats.wall_seconds,
        s["particle_steps_per_second"].as_f64().unwrap_or(0.0) / 1e6,
        out.display()
    );
    Ok(())
}

fn main() {
    let cli = Cli::parse();
    sph::cli::exit_on_error(sph::dispatch!(cli.run, QuinticSpline, run(&cli)));
}
