//! An elastic disc (TLSPH, 900 kg/m^3, E = 1e6 Pa) dropped into a tank of water (WCSPH),
//! coupled both ways. Writes the VTK series of fluid, wall and sphere (`fluid.pvd`,
//! `wall.pvd`, `sphere.pvd`), `centre.csv` and `summary.json`.

use clap::Parser;
use sph::scenes::falling_sphere::{run_example, FallingSphereArgs, FallingSphereSetup};
use sph::{Kernel, Real};

#[derive(Parser, Debug)]
#[command(about = "2D elastic disc falling into water (TLSPH + WCSPH)", long_about = None)]
struct Cli {
    #[command(flatten)]
    args: FallingSphereArgs,
}

fn run<T: Real, K: Kernel>(cli: &Cli) -> sph::Result<()> {
    run_example::<T, 2, K>(
        &cli.args,
        FallingSphereSetup::new(0.02),
        "falling_sphere_2d",
    )
}

fn main() {
    let cli = Cli::parse();
    sph::cli::exit_on_error(sph::dispatch!(cli.args.run, WendlandC2, run(&cli)));
}
