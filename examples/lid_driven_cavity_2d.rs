//! 2D lid-driven cavity: the unit square in no-slip walls, the lid sliding at U = 1,
//! Re = 100 by default (`--reynolds 1000` too), run to a steady state. EDAC with the
//! transport velocity and Adami's viscosity by default, WCSPH with `--scheme wcsph`.
//! Writes `centerline_u.csv` (y, u along the vertical centre line), `centerline_v.csv`
//! (x, v along the horizontal one), `kinetic_energy.csv`, the VTK series (`fluid.pvd`,
//! `wall.pvd`) and `summary.json` with the difference from Ghia, Ghia & Shin (1982).

use clap::Parser;
use serde_json::json;
use sph::cli::{FlowArgs, RunArgs};
use sph::scenes::cases::RunOptions;
use sph::scenes::cavity::{run_cavity, CavitySetup, GHIA_RE100_U};
use sph::{Kernel, Real};

#[derive(Parser, Debug)]
#[command(about = "2D lid-driven cavity (EDAC or WCSPH, no-slip walls)", long_about = None)]
struct Cli {
    #[command(flatten)]
    flow: FlowArgs,
    #[command(flatten)]
    run: RunArgs,
}

fn run<T: Real, K: Kernel>(cli: &Cli) -> sph::Result<()> {
    let a = &cli.run;
    let mut setup = CavitySetup::new(cli.flow.particles_per_side);
    let flow = cli.flow.parse()?;
    setup.reynolds = cli.flow.reynolds;
    setup.scheme = flow.scheme;
    setup.viscosity = flow.viscosity;
    setup.transport_velocity = flow.transport_velocity;
    setup.average_pressure = flow.average_pressure;
    setup.edac_alpha = cli.flow.edac_alpha;
    setup.smoothing_factor = a.smoothing_length.unwrap_or(setup.smoothing_factor);
    let out = a.out_or("lid_driven_cavity_2d");
    // Time to a steady state: about 10 s at Re = 100, longer as Re grows.
    let t_end = a.t_end.unwrap_or((setup.reynolds / 10.0).max(10.0));
    let opts = RunOptions {
        t_end,
        integrator: a.integrator()?,
        cfl: a.cfl()?,
        vtk: Some((out.clone(), a.output_interval.unwrap_or(t_end / 50.0))),
        quiet: a.quiet,
        backend: a.backend(),
    };
    let threads = a.threads()?;
    let result = a.pool()?.install(|| run_cavity::<T, K>(&setup, &opts))?;
    let c = &result.cavity;
    let line: Vec<f64> = (0..=100).map(|i| i as f64 / 100.0).collect();
    let u = c.centerline_u(&line);
    let v = c.centerline_v(&line);
    let rows = |vals: &[f64]| -> Vec<Vec<f64>> {
        line.iter().zip(vals).map(|(p, q)| vec![*p, *q]).collect()
    };
    sph::summary::write_csv(&out.join("centerline_u.csv"), "y,u", &rows(&u))?;
    sph::summary::write_csv(&out.join("centerline_v.csv"), "x,v", &rows(&v))?;
    let ke: Vec<Vec<f64>> = result.energy.iter().map(|e| vec![e.0, e.1]).collect();
    sph::summary::write_csv(&out.join("kinetic_energy.csv"), "time,kinetic_energy", &ke)?;

    let mut s = sph::summary::summary(
        &c.scene,
        &result.stats,
        threads,
        opts.integrator.name(),
        opts.backend,
    );
    let unsteady = result.unsteadiness();
    match c.ghia_errors() {
        Some((max, mean)) => {
            s.insert(
                "errors".into(),
                json!({ "centerline_u_max": max, "centerline_u_mean": mean }),
            );
            let ys: Vec<f64> = GHIA_RE100_U.iter().map(|g| g.0).collect();
            let us = c.centerline_u(&ys);
            s.insert(
                "centerline_u_comparison".into(),
                json!(GHIA_RE100_U
                    .iter()
                    .zip(&us)
                    .map(|(g, u)| json!({"y": g.0, "u_ghia": g.1, "u_simulated": u}))
                    .collect::<Vec<_>>()),
            );
            eprintln!(
                "centre-line u vs Ghia et al. (Re = 100): max difference {:.3} U, mean {:.3} U",
                max, mean
            );
        }
        None => eprintln!(
            "no reference is stored for Re = {}: summary.json holds no error",
            setup.reynolds
        ),
    }
    s.insert("scheme".into(), json!(setup.scheme.name()));
    s.insert("viscosity".into(), json!(setup.viscosity.name()));
    s.insert("transport_velocity".into(), json!(setup.transport_velocity));
    s.insert("average_pressure".into(), json!(setup.average_pressure));
    s.insert("reynolds".into(), json!(setup.reynolds));
    s.insert("particles_per_side".into(), json!(setup.particles_per_side));
    s.insert("particle_spacing".into(), json!(setup.spacing()));
    s.insert("kinetic_energy_change_last_tenth".into(), json!(unsteady));
    sph::summary::write(&out.join("summary.json"), &s)?;
    eprintln!(
        "kinetic energy changed {:.2} % over the last tenth of the run (steady state: small)",
        unsteady * 100.0
    );
    eprintln!(
        "{} particles, {} steps, {:.1} s wall, {:.2} M particle-steps/s; output in {}",
        c.scene.particles(),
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
