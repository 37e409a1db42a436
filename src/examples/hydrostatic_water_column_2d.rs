//! A water column at rest in a tank with dummy-particle walls. After settling, the
//! pressure should be rho0 g (H - y). Writes `pressure_profile.csv` (fluid particles:
//! y, p, p_exact), the VTK series and `summary.json` with the relative L2 pressure error
//! and, for comparison with PySPH's figure, the mean error in units of rho0 g H. The
//! kernel is the quintic spline by default (the accuracy-cost study's choice).

use super::{report_speed, Summary};
use crate::cli::TankArgs;
use crate::scenes::cases::{
    pressure_l2_error, pressure_mean_error_over_rho_g_h, pressure_profile, run_tank,
};
use crate::scenes::tank::TankSetup;
use crate::{Kernel, Real, Result};
use clap::Parser;
use serde_json::json;

#[derive(Parser, Debug, Clone)]
#[command(
    name = "hydrostatic_water_column_2d",
    about = "2D hydrostatic water column (WCSPH or EDAC, dummy-particle walls)",
    long_about = None,
    args_override_self = true
)]
pub struct Cli {
    #[command(flatten)]
    pub tank: TankArgs,
}

entry_points!("hydrostatic_water_column_2d");

/// The quintic spline (support 3 dp at h = dp) by default: the accuracy-cost study found
/// it the cheapest way to 1 % at every resolution (0.43 % at 10 particles per height in
/// 0.5 s), where Wendland C2 at h = dp, the dam break's kernel, was at 2 to 4.5 % up to
/// 20 particles per height (the first study, 2026-12-16; docs/accuracy_cost/report.md
/// holds the rerun).
pub fn run(cli: &Cli) -> Result<Summary> {
    crate::dispatch!(cli.tank.run, QuinticSpline, run_with(cli))
}

fn run_with<T: Real, K: Kernel>(cli: &Cli) -> Result<Summary> {
    let a = &cli.tank;
    let setup = a.apply(TankSetup::hydrostatic(a.particles_per_height))?;
    let t_end = a.run.t_end.unwrap_or(1.0);
    let out = a.run.out_or("hydrostatic_water_column_2d");
    let integrator = a.run.integrator()?;
    let cfl = a.run.cfl()?;
    let mut settings = a.run.settings(
        Some((K::NAME, setup.smoothing_factor)),
        integrator,
        Some(cfl),
        t_end,
    );
    a.add_settings(&setup, &mut settings);
    crate::study::expect("hydrostatic_water_column_2d", &settings, a.run.quiet);
    let opts = a.run.options(t_end, integrator, cfl, Some((&out, 0.05)));
    let threads = a.run.threads()?;
    let result = a.run.pool()?.install(|| run_tank::<T, K>(&setup, &opts))?;
    let profile = pressure_profile(&result.tank);
    let rows: Vec<Vec<f64>> = profile.iter().map(|(y, p, e)| vec![*y, *p, *e]).collect();
    crate::summary::write_csv(&out.join("pressure_profile.csv"), "y,p,p_exact", &rows)?;
    let l2 = pressure_l2_error(&profile);
    let mean = pressure_mean_error_over_rho_g_h(&profile, &setup);
    let mut s = crate::summary::summary(
        &result.tank.scene,
        &result.stats,
        threads,
        &settings,
        opts.backend,
    );
    s.insert(
        "errors".into(),
        json!({ "pressure_l2": l2, "pressure_mean_over_rho_g_h": mean }),
    );
    s.insert("particle_spacing".into(), json!(setup.spacing));
    s.insert("escaped_particles".into(), json!(result.max_escaped));
    let wave_speed = (setup.gravity * setup.fluid_size[1]).sqrt();
    s.insert(
        "max_speed_over_sqrt_gh".into(),
        json!(result.max_speed / wave_speed),
    );
    // The error once the start's acoustic transient has passed (t = 1 s, or the end of a
    // shorter run), and at the end: a column at rest keeps it.
    let settled = result
        .pressure_l2
        .iter()
        .find(|(t, _)| *t >= 1.0f64.min(t_end) - 1e-9)
        .map(|p| p.1);
    s.insert("pressure_l2_at_1s".into(), json!(settled));
    let rows: Vec<Vec<f64>> = result
        .pressure_l2
        .iter()
        .map(|(t, e)| vec![*t, *e])
        .collect();
    crate::summary::write_csv(&out.join("pressure_l2.csv"), "time,pressure_l2", &rows)?;
    crate::summary::write(&out.join("summary.json"), &s)?;
    eprintln!(
        "pressure: relative L2 error {:.2} % against rho0 g (H - y); mean error {:.2} % of rho0 g H",
        l2 * 100.0,
        mean * 100.0
    );
    report_speed(&s, &out);
    Ok(s)
}
