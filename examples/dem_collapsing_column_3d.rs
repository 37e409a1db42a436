//! A column of grains (discrete elements, 3D) released on a floor, collapsing into a heap.
//! Writes the VTK series (`grains.pvd`, `walls.pvd`), `energy.csv`, `heap_surface.csv`
//! (the final heap's height against the distance from its axis) and `summary.json` with
//! the heap's `angle_of_repose_degrees`.

use clap::Parser;
use sph::cli::Precision;
use sph::methods::kernels::WendlandC2;
use sph::scenes::granular_cases::{
    angle_of_repose, heap_surface, run_example, ColumnSetup, DemArgs,
};
use sph::Real;

#[derive(Parser, Debug)]
#[command(about = "3D column of grains (DEM) collapsing into a heap", long_about = None)]
struct Cli {
    /// Radius of the column (m).
    #[arg(long, default_value_t = 0.06)]
    column_radius: f64,
    /// Height of the column (m).
    #[arg(long, default_value_t = 0.06)]
    column_height: f64,
    #[command(flatten)]
    dem: DemArgs,
}

fn run<T: Real>(cli: &Cli) -> sph::Result<()> {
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
        let written = sph::summary::write_csv(&out.join("heap_surface.csv"), "r,height", &rows);
        if let Err(e) = written {
            eprintln!("warning: heap_surface.csv not written: {e}");
        }
        vec![("angle_of_repose_degrees", angle_of_repose(c.grains()))]
    })
}

fn main() {
    let cli = Cli::parse();
    sph::cli::exit_on_error(match cli.dem.run.precision() {
        Precision::F64 => run::<f64>(&cli),
        Precision::F32 => run::<f32>(&cli),
    });
}
