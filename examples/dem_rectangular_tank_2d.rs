//! Rocks of random sizes (discrete elements, 2D) falling into a rectangular tank and
//! settling. Writes the VTK series of rocks and walls (`grains.pvd`, `walls.pvd`; show the
//! rocks in ParaView with a Glyph filter scaled by `radius`), `energy.csv` and
//! `summary.json`.

use clap::Parser;
use sph::cli::Precision;
use sph::methods::kernels::WendlandC2;
use sph::scenes::granular_cases::{run_example, DemArgs, RockTankSetup};
use sph::Real;

#[derive(Parser, Debug)]
#[command(about = "2D rocks (DEM) falling into a tank and settling", long_about = None)]
struct Cli {
    /// Columns and rows of rocks in the starting lattice.
    #[arg(long, default_value_t = 20)]
    columns: usize,
    #[arg(long, default_value_t = 15)]
    rows: usize,
    #[command(flatten)]
    dem: DemArgs,
}

fn run<T: Real>(cli: &Cli) -> sph::Result<()> {
    cli.dem.check()?;
    let mut setup = RockTankSetup {
        columns: cli.columns,
        rows: cli.rows,
        ..RockTankSetup::default()
    };
    setup.material = cli.dem.material(setup.material)?;
    let case = setup.build::<T, WendlandC2>()?;
    run_example(&cli.dem, case, "dem_rectangular_tank_2d", 2.0, |_| vec![])
}

fn main() {
    let cli = Cli::parse();
    sph::cli::exit_on_error(match cli.dem.run.precision() {
        Precision::F64 => run::<f64>(&cli),
        Precision::F32 => run::<f32>(&cli),
    });
}
