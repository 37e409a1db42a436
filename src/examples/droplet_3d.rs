//! A 3D droplet without gravity: a cube of liquid (side 0.5 m) that surface tension pulls
//! into a sphere of the same volume. With `--model morris` (the continuum surface force,
//! in a periodic box of a second fluid of the same density) its pressure jump is compared
//! with Young-Laplace, 2 sigma / R; with `--model akinci` (cohesion and curvature forces,
//! a free surface) the jump gives the surface tension the coefficient stands for,
//! sigma_eff = R Delta p / 2. The flags and files are `droplet_2d`'s.

use super::droplet_2d::{run_case, Case, DropletArgs};
use super::Summary;
use crate::scenes::droplet::DropletSetup;
use crate::{Kernel, Real, Result};
use clap::Parser;

#[derive(Parser, Debug, Clone)]
#[command(
    name = "droplet_3d",
    about = "3D droplet without gravity: a cube relaxing to a sphere under surface tension (Morris's CSF or Akinci's cohesion)",
    long_about = None,
    args_override_self = true
)]
pub struct Cli {
    #[command(flatten)]
    pub droplet: DropletArgs,
}

entry_points!("droplet_3d");

pub fn run(cli: &Cli) -> Result<Summary> {
    crate::dispatch!(cli.droplet.run, QuinticSpline, run_with(cli))
}

fn run_with<T: Real, K: Kernel>(cli: &Cli) -> Result<Summary> {
    let args = &cli.droplet;
    let setup = DropletSetup::cube(args.model, args.particles_per_side.unwrap_or(10));
    run_case::<T, 3, K>(args, setup, Case::Square, "droplet_3d")
}
