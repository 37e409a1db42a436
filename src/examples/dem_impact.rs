//! One grain meeting a floor head-on at 0.5 m/s, without gravity (DEM): a disc for the
//! linear law, a sphere for Hertz's. Its rebound speed over the impact speed against the
//! coefficient of restitution, and the time it touches against the closed form (the
//! linear law's pi / (omega0 sqrt(1 - zeta^2)); Hertz's 2.868 (m^2 / (R E*^2 v))^(1/5),
//! exact when elastic: run Hertz with `--restitution 1` to compare it). Writes
//! `track.csv` (time, height) and `summary.json`.

use super::Summary;
use crate::integrators::Integrator;
use crate::methods::kernels::WendlandC2;
use crate::scenes::granular::ContactLaw;
use crate::scenes::granular_cases::{DemArgs, ImpactSetup};
use crate::{Real, Result};
use clap::Parser;
use serde_json::json;

#[derive(Parser, Debug, Clone)]
#[command(
    name = "dem_impact",
    about = "A grain meets a floor (DEM): restitution and contact time against closed forms",
    long_about = None,
    args_override_self = true
)]
pub struct Cli {
    /// Impact speed (m/s).
    #[arg(long, default_value_t = 0.5)]
    pub speed: f64,
    #[command(flatten)]
    pub dem: DemArgs,
}

entry_points!("dem_impact");

pub fn run(cli: &Cli) -> Result<Summary> {
    use crate::cli::Precision;
    cli.dem.check()?;
    if cli.dem.write_grains.is_some() {
        return crate::input("--write-grains writes the grains of dem_rectangular_tank_2d and dem_collapsing_column_3d; dem_impact has a single grain, placed by its flags");
    }
    let hertz = cli.dem.contact == crate::scenes::granular::ContactKind::Hertz;
    match (cli.dem.run.precision(), hertz) {
        (Precision::F64, false) => run_with::<f64, 2>(cli),
        (Precision::F32, false) => run_with::<f32, 2>(cli),
        (Precision::F64, true) => run_with::<f64, 3>(cli),
        (Precision::F32, true) => run_with::<f32, 3>(cli),
    }
}

/// The impact the flags describe.
pub fn setup(cli: &Cli) -> Result<ImpactSetup> {
    let mut setup = ImpactSetup {
        speed: cli.speed,
        ..ImpactSetup::default()
    };
    setup.material = cli.dem.material(setup.material)?;
    Ok(setup)
}

fn run_with<T: Real, const D: usize>(cli: &Cli) -> Result<Summary> {
    let args = &cli.dem;
    let a = &args.run;
    if !(cli.speed > 0.0 && cli.speed.is_finite()) {
        return crate::input(format!("--speed must be positive, got {}", cli.speed));
    }
    let setup = setup(cli)?;
    let out = a.out_or("dem_impact");
    let integrator = a.integrator_or(Integrator::VerletKdk)?;
    let t_end = a.t_end.unwrap_or(f64::INFINITY);
    let mut settings = a.settings(None, integrator, None, t_end);
    args.add_settings(&mut settings);
    settings.insert("speed".into(), crate::cli::number(cli.speed));
    crate::study::expect("dem_impact", &settings, a.quiet);
    let opts = a.options(t_end, integrator, a.cfl_for(integrator)?, None);
    let threads = a.threads()?;
    let r = a
        .pool()?
        .install(|| setup.run::<T, D, WendlandC2>(&opts, args.steps_per_contact))?;
    let rows: Vec<Vec<f64>> = r.track.iter().map(|t| vec![t.0, t.1]).collect();
    crate::summary::write_csv(&out.join("track.csv"), "time,height", &rows)?;
    let e = setup.material.restitution;
    let restitution_error = (r.restitution - e).abs() / e;
    let contact_error = (r.contact_time - r.analytic_contact_time).abs() / r.analytic_contact_time;
    let elastic_or_linear = matches!(setup.material.law, ContactLaw::Linear { .. }) || e == 1.0;
    let mut s = crate::summary::summary(&r.scene, &r.stats, threads, &settings, opts.backend);
    let mut errors = serde_json::Map::new();
    errors.insert("restitution".into(), json!(restitution_error));
    if elastic_or_linear {
        errors.insert("contact_time".into(), json!(contact_error));
    }
    s.insert("errors".into(), json!(errors));
    s.insert("measured_restitution".into(), json!(r.restitution));
    s.insert("contact_time".into(), json!(r.contact_time));
    s.insert(
        "analytic_contact_time".into(),
        json!(r.analytic_contact_time),
    );
    s.insert(
        "step_over_contact_time".into(),
        json!(1.0 / args.steps_per_contact),
    );
    crate::summary::write(&out.join("summary.json"), &s)?;
    eprintln!(
        "{} impact at {} m/s: restitution {:.4} for e = {e} ({:.2} % off); contact {:.4e} s against {:.4e} s ({:.2} % off{}); {} steps, {:.3} s wall",
        setup.material.law.name(),
        cli.speed,
        r.restitution,
        100.0 * restitution_error,
        r.contact_time,
        r.analytic_contact_time,
        100.0 * contact_error,
        if elastic_or_linear { "" } else { "; Hertz's closed form holds for e = 1 only" },
        r.stats.time_steps,
        r.stats.wall_seconds
    );
    Ok(s)
}
