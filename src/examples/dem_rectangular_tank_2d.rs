//! Rocks of random sizes (discrete elements, 2D) falling into a rectangular tank and
//! settling. Writes the VTK series of rocks and walls (`grains.pvd`, `walls.pvd`; show the
//! rocks in ParaView with a Glyph filter scaled by `radius`), `energy.csv` and
//! `summary.json`.

use super::Summary;
use crate::cli::Precision;
use crate::methods::kernels::WendlandC2;
use crate::scenes::granular_cases::{run_example, DemArgs, RockTankSetup};
use crate::{Real, Result};
use clap::Parser;

#[derive(Parser, Debug, Clone)]
#[command(
    name = "dem_rectangular_tank_2d",
    about = "2D rocks (DEM) falling into a tank and settling",
    long_about = None,
    args_override_self = true
)]
pub struct Cli {
    /// Columns and rows of rocks in the starting lattice.
    #[arg(long, default_value_t = 20)]
    pub columns: usize,
    #[arg(long, default_value_t = 15)]
    pub rows: usize,
    /// Smallest and largest rock radius (m) [default: 0.006 and 0.01].
    #[arg(long, num_args = 2, value_names = ["MIN", "MAX"])]
    pub radii: Option<Vec<f64>>,
    #[command(flatten)]
    pub dem: DemArgs,
}

entry_points!("dem_rectangular_tank_2d");

pub fn run(cli: &Cli) -> Result<Summary> {
    match cli.dem.run.precision() {
        Precision::F64 => run_with::<f64>(cli),
        Precision::F32 => run_with::<f32>(cli),
    }
}

fn run_with<T: Real>(cli: &Cli) -> Result<Summary> {
    cli.dem.check()?;
    let mut setup = RockTankSetup {
        columns: cli.columns,
        rows: cli.rows,
        ..RockTankSetup::default()
    };
    if let Some(r) = &cli.radii {
        setup.radius_range = [r[0], r[1]];
    }
    setup.material = cli.dem.material(setup.material)?;
    let case = setup.build::<T, WendlandC2>()?;
    run_example(&cli.dem, case, "dem_rectangular_tank_2d", 2.0, |_| vec![])
}
