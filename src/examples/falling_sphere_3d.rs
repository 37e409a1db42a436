//! An elastic ball (TLSPH, 900 kg/m^3, E = 1e6 Pa) dropped into a square tank of water
//! (WCSPH), coupled both ways. Writes the VTK series of fluid, wall and sphere,
//! `centre.csv` and `summary.json`.

use super::Summary;
use crate::scenes::falling_sphere::{run_example, FallingSphereArgs, FallingSphereSetup};
use crate::{Kernel, Real, Result};
use clap::Parser;

#[derive(Parser, Debug, Clone)]
#[command(
    name = "falling_sphere_3d",
    about = "3D elastic ball falling into water (TLSPH + WCSPH)",
    long_about = None,
    args_override_self = true
)]
pub struct Cli {
    #[command(flatten)]
    pub args: FallingSphereArgs,
}

entry_points!("falling_sphere_3d");

pub fn run(cli: &Cli) -> Result<Summary> {
    crate::dispatch!(cli.args.run, WendlandC2, run_with(cli))
}

fn run_with<T: Real, K: Kernel>(cli: &Cli) -> Result<Summary> {
    // A smaller tank than in 2D, so that the default run finishes in minutes.
    let mut setup = FallingSphereSetup::new(0.03);
    setup.tank_width = 0.6;
    setup.tank_height = 0.7;
    setup.water_depth = 0.3;
    setup.radius = 0.09;
    setup.drop_height = 0.5;
    run_example::<T, 3, K>(&cli.args, setup, "falling_sphere_3d")
}
