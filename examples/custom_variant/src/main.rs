//! `cargo run --release -- --out DIR --t-end T --backend cpu|gpu` in this folder.

use clap::Parser;
use custom_variant::{dam_break, front, step_size, H};
use sph::callbacks::{Callback, Progress, SaveSolution};
use sph::integrators::{run_on, Backend, Integrator};
use sph::Real;
use std::path::PathBuf;

#[derive(Parser)]
#[command(about = "Dam break with a user-written SPH variant (WCSPH + XSPH + Morris viscosity)")]
struct Cli {
    #[arg(long, default_value = "out/custom_variant")]
    out: PathBuf,
    /// Simulated time (s).
    #[arg(long, default_value_t = 1.0)]
    t_end: f64,
    /// cpu (rayon, f64) or gpu (wgpu, f32).
    #[arg(long, value_parser = sph::cli::named::<Backend>(), default_value = "cpu")]
    backend: Backend,
    #[arg(long, default_value_t = 40)]
    particles_per_height: usize,
    /// Seconds of simulated time between VTK outputs.
    #[arg(long, default_value_t = 0.02)]
    output_interval: f64,
}

fn run<T: Real>(cli: &Cli, backend: Backend) -> sph::Result<()> {
    let mut case = dam_break::<T>(cli.particles_per_height)?;
    let step = step_size();
    let mut save = SaveSolution::new(&cli.out, cli.output_interval);
    let mut progress = Progress::new(false);
    let callbacks: &mut [&mut dyn Callback<T, 2, _>] = &mut [&mut save, &mut progress];
    let stats = run_on(
        backend,
        &mut case.scene,
        Integrator::CarpenterKennedy2N54,
        step,
        cli.t_end,
        callbacks,
    )?;
    println!(
        "{} particles, {} steps in {:.1} s: at t = {:.3} s the surge front is at x = {:.3} m ({:.2} H); VTK in {}",
        case.scene.particles(),
        stats.time_steps,
        stats.wall_seconds,
        stats.t,
        front(&case),
        front(&case) / H,
        cli.out.display()
    );
    Ok(())
}

fn main() {
    let cli = Cli::parse();
    let result = match cli.backend {
        Backend::Cpu => run::<f64>(&cli, Backend::Cpu),
        Backend::Gpu => run::<f32>(&cli, Backend::Gpu),
    };
    sph::cli::exit_on_error(result);
}
