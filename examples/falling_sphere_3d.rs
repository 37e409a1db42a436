//! An elastic ball (TLSPH, 900 kg/m^3, E = 1e6 Pa) dropped into a square tank of water
//! (WCSPH), coupled both ways. Writes the VTK series of fluid, wall and sphere,
//! `centre.csv` and `summary.json`.

use clap::Parser;
use sph::scenes::falling_sphere::{run_example, FallingSphereArgs, FallingSphereSetup};
use sph::{Kernel, Real};

#[derive(Parser, Debug)]
#[command(about = "3D elastic ball falling into water (TLSPH + WCSPH)", long_about = None)]
struct Cli {
    #[command(flatten)]
    args: FallingSphereArgs,
}

fn run<T: Real, K: Kernel>(cli: &Cli) -> sph::Result<()> {
    // A smaller tank than in 2D, so that the default run finishes in minutes.
    let mut setup = FallingSphereSetup::new(0.03);
    setup.tank_width = 0.6;
    setup.tank_height = 0.7;
    setup.water_depth = 0.3;
    setup.radius = 0.09;
    setup.drop_height = 0.5;
    run_example::<T, 3, K>(&cli.args, setup, "falling_sphere_3d")
}

fn main() {
    let cli = Cli::parse();
    sph::cli::exit_on_error(sph::dispatch!(cli.args.run, WendlandC2, run(&cli)));
}
