//! An elastic disc (TLSPH, 900 kg/m^3, E = 1e6 Pa) dropped into a tank of water (WCSPH),
//! coupled both ways. Writes the VTK series of fluid, wall and sphere (`fluid.pvd`,
//! `wall.pvd`, `sphere.pvd`), `centre.csv` and `summary.json`.

use super::Summary;
use crate::scenes::falling_sphere::{run_example, FallingSphereArgs, FallingSphereSetup};
use crate::{Kernel, Real, Result};
use clap::Parser;

#[derive(Parser, Debug, Clone)]
#[command(
    name = "falling_sphere_2d",
    about = "2D elastic disc falling into water (TLSPH + WCSPH)",
    long_about = None,
    args_override_self = true
)]
pub struct Cli {
    #[command(flatten)]
    pub args: FallingSphereArgs,
}

entry_points!("falling_sphere_2d");

pub fn run(cli: &Cli) -> Result<Summary> {
    crate::dispatch!(cli.args.run, WendlandC2, run_with(cli))
}

fn run_with<T: Real, K: Kernel>(cli: &Cli) -> Result<Summary> {
    run_example::<T, 2, K>(
        &cli.args,
        FallingSphereSetup::new(0.02),
        "falling_sphere_2d",
    )
}
