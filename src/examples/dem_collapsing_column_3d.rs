//! A column of grains (discrete elements, 3D) released on a floor, collapsing into a heap.
//! Writes the VTK series (`grains.pvd`, `walls.pvd`), `energy.csv`, `heap_surface.csv`
//! (the final heap's height against the distance from its axis) and `summary.json` with
//! the heap's `angle_of_repose_degrees` and the grains' `mean_grain_speed` and
//! `largest_grain_speed` at the end (how fast the heap still creeps).

use super::Summary;
use crate::cli::Precision;
use crate::methods::kernels::WendlandC2;
use crate::scenes::granular::grain_speeds;
use crate::scenes::granular_cases::{
    angle_of_repose, heap_surface, run_example, ColumnSetup, DemArgs,
};
use crate::{Real, Result};
use clap::Parser;

#[derive(Parser, Debug, Clone)]
#[command(
    name = "dem_collapsing_column_3d",
    about = "3D column of grains (DEM) collapsing into a heap",
    long_about = None,
    args_override_self = true
)]
pub struct Cli {
    /// Radius of the column (m).
    #[arg(long, default_value_t = 0.06)]
    pub column_radius: f64,
    /// Height of the column (m).
    #[arg(long, default_value_t = 0.06)]
    pub column_height: f64,
    #[command(flatten)]
    pub dem: DemArgs,
}

entry_points!("dem_collapsing_column_3d");

pub fn run(cli: &Cli) -> Result<Summary> {
    match cli.dem.run.precision() {
        Precision::F64 => run_with::<f64>(cli),
        Precision::F32 => run_with::<f32>(cli),
    }
}

fn run_with<T: Real>(cli: &Cli) -> Result<Summary> {
    cli.dem.check()?;
    let mut setup = ColumnSetup {
        column_radius: cli.column_radius,
        column_height: cli.column_height,
        ..ColumnSetup::default()
    };
    setup.material = cli.dem.material(setup.material)?;
    let case = setup.build::<T, WendlandC2>()?;
    let out = cli.dem.run.out_or("dem_collapsing_column_3d");
    run_example(&cli.dem, case, "dem_collapsing_column_3d", 1.0, |c| {
        let rows: Vec<Vec<f64>> = heap_surface(c.grains())
            .into_iter()
            .map(|(r, z)| vec![r, z])
            .collect();
        let written = crate::summary::write_csv(&out.join("heap_surface.csv"), "r,height", &rows);
        if let Err(e) = written {
            eprintln!("warning: heap_surface.csv not written: {e}");
        }
        let (mean, largest) = grain_speeds(c.grains());
        vec![
            ("angle_of_repose_degrees", angle_of_repose(c.grains())),
            ("mean_grain_speed", mean),
            ("largest_grain_speed", largest),
        ]
    })
}
