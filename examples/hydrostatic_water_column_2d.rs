//! A water column at rest in a tank with dummy-particle walls. After settling, the
//! pressure should be rho0 g (H - y). Writes `pressure_profile.csv` (fluid particles:
//! y, p, p_exact), the VTK series and `summary.json` (with the relative L2 pressure error).

use clap::Parser;
use serde_json::json;
use sph::cli::TankArgs;
use sph::scenes::cases::{pressure_l2_error, pressure_profile, run_tank, RunOptions};
use sph::scenes::tank::TankSetup;
use sph::{Kernel, Real};

#[derive(Parser, Debug)]
#[command(about = "2D hydrostatic water column (WCSPH or EDAC, dummy-particle walls)", long_about = None)]
struct Cli {
    #[command(flatten)]
    tank: TankArgs,
}

fn run<T: Real, K: Kernel>(cli: &Cli) -> sph::Result<()> {
    let a = &cli.tank;
    let setup = a.apply(TankSetup::hydrostatic(a.particles_per_height))?;
    let t_end = a.run.t_end.unwrap_or(1.0);
    let out = a.run.out_or("hydrostatic_water_column_2d");
    let opts = RunOptions {
        t_end,
        integrator: a.run.integrator()?,
        cfl: a.run.cfl()?,
        vtk: Some((out.clone(), a.run.output_interval.unwrap_or(0.05))),
        quiet: a.run.quiet,
        backend: a.run.backend(),
    };
    let threads = a.run.threads()?;
    let result = a.run.pool()?.install(|| run_tank::<T, K>(&setup, &opts))?;
    let profile = pressure_profile(&result.tank);
    let rows: Vec<Vec<f64>> = profile.iter().map(|(y, p, e)| vec![*y, *p, *e]).collect();
    sph::summary::write_csv(&out.join("pressure_profile.csv"), "y,p,p_exact", &rows)?;
    let l2 = pressure_l2_error(&profile);
    let mut s = sph::summary::summary(
        &result.tank.scene,
        &result.stats,
        threads,
        opts.integrator.name(),
        opts.backend,
    );
    s.insert("errors".into(), json!({ "pressure_l2": l2 }));
    s.insert("escaped_particles".into(), json!(result.max_escaped));
    sph::summary::write(&out.join("summary.json"), &s)?;
    eprintln!(
        "pressure: relative L2 error {:.2} % against rho0 g (H - y); output in {}",
        l2 * 100.0,
        out.display()
    );
    Ok(())
}

fn main() {
    let cli = Cli::parse();
    sph::cli::exit_on_error(sph::dispatch!(cli.tank.run, WendlandC2, run(&cli)));
}
