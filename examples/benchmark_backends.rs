//! Throughput of the 2D dam break (TrixiParticles' geometry) on the CPU with 1 and 2
//! threads and on the GPU: particle-steps per second, and where a step's time goes
//! (neighbour search, interactions, integration). Figures, not assertions: machines are
//! shared and noisy.
//!
//! `cargo run --release --example benchmark_backends -- --particles-per-height 200,400`

use clap::Parser;
use serde_json::json;
use sph::gpu::{gpu, DeviceScene};
use sph::integrators::{Backend, Integrator, StepSize};
use sph::methods::kernels::WendlandC2;
use sph::scene::PhaseTimes;
use sph::scenes::tank::{TankScene, TankSetup};
use std::time::Instant;

#[derive(Parser, Debug)]
#[command(about = "Particle-steps per second of the 2D dam break on CPU and GPU", long_about = None)]
struct Cli {
    /// Resolutions to run (fluid particles per column height).
    #[arg(long, value_delimiter = ',', default_value = "200,400")]
    particles_per_height: Vec<usize>,
    /// Timed steps per run (after one untimed warm-up step).
    #[arg(long, default_value_t = 20)]
    steps: usize,
    /// CPU thread counts to run.
    #[arg(long, value_delimiter = ',', default_value = "1,2")]
    threads: Vec<usize>,
    /// Leave the GPU out.
    #[arg(long)]
    no_gpu: bool,
    /// Sort the storage by cell every this many steps, on both backends (0: never;
    /// `Scene::set_cell_sort`).
    #[arg(long, default_value_t = sph::scene::DEFAULT_CELL_SORT)]
    cell_sort: usize,
    /// Create the fluid's particles in a random order (what a long run's mixing does to
    /// memory order): shows what the cell sort recovers.
    #[arg(long)]
    shuffle: bool,
    /// Also write the figures as JSON here.
    #[arg(long)]
    out: Option<std::path::PathBuf>,
}

struct Row {
    backend: String,
    pph: usize,
    particles: usize,
    steps: usize,
    seconds: f64,
    phases: PhaseTimes,
}

impl Row {
    fn rate(&self) -> f64 {
        self.particles as f64 * self.steps as f64 / self.seconds
    }
    fn print(&self) {
        let p = &self.phases;
        let total = p.total().max(1e-300);
        println!(
            "{:>5} pph {:>8} particles  {:<28} {:>7.3} M particle-steps/s   search {:>4.1} %  interactions {:>4.1} %  integration {:>4.1} %  cell sort {:>4.1} %",
            self.pph,
            self.particles,
            self.backend,
            self.rate() / 1e6,
            100.0 * p.neighbor_search / total,
            100.0 * p.interactions / total,
            100.0 * p.integration / total,
            100.0 * p.sorting / total,
        );
    }
}

fn step_size() -> StepSize {
    StepSize::cfl(Integrator::CarpenterKennedy2N54.default_cfl())
}

/// The dam break as the command line asks: its cell-sort interval, its fluid shuffled.
fn tank(setup: &TankSetup, cli: &Cli) -> sph::Result<TankScene<f32, WendlandC2>> {
    let mut tank = setup.build::<f32, WendlandC2>()?;
    tank.scene.set_cell_sort(cli.cell_sort);
    if cli.shuffle {
        tank.shuffle_fluid(1);
    }
    Ok(tank)
}

fn cpu(setup: &TankSetup, cli: &Cli, pph: usize, threads: usize) -> sph::Result<Row> {
    let steps = cli.steps;
    let pool = sph::rayon_pool::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .map_err(|e| sph::Error::Input(format!("cannot start {threads} threads: {e}")))?;
    pool.install(|| {
        let mut tank = tank(setup, cli)?;
        let seconds = sph::driver::time_steps(
            Backend::Cpu,
            &mut tank.scene,
            Integrator::CarpenterKennedy2N54,
            &step_size(),
            steps,
        )?;
        Ok(Row {
            backend: format!(
                "cpu f32, {threads} thread{}",
                if threads > 1 { "s" } else { "" }
            ),
            pph,
            particles: tank.scene.particles(),
            steps,
            seconds,
            phases: tank.scene.times(),
        })
    })
}

fn gpu_row(setup: &TankSetup, cli: &Cli, pph: usize) -> sph::Result<Row> {
    let steps = cli.steps;
    let device = gpu()?;
    let mut tank = tank(setup, cli)?;
    let rule = step_size();
    let mut dev = DeviceScene::new(device, &mut tank.scene, Integrator::CarpenterKennedy2N54)?;
    dev.run_steps(&rule, 1)?;
    let start = Instant::now();
    dev.run_steps(&rule, steps)?;
    let seconds = start.elapsed().as_secs_f64();
    // The breakdown waits after every phase, so it comes from separate steps.
    let phases = dev.profile(&rule, steps.clamp(1, 5));
    Ok(Row {
        backend: format!("gpu {}", device.info.name),
        pph,
        particles: tank.scene.particles(),
        steps,
        seconds,
        phases,
    })
}

fn run(cli: &Cli) -> sph::Result<()> {
    if cli.steps == 0 {
        return sph::input("--steps must be at least 1");
    }
    let mut rows = Vec::new();
    for &pph in &cli.particles_per_height {
        if pph < 2 {
            return sph::input(format!(
                "--particles-per-height must be at least 2, got {pph}"
            ));
        }
        let setup = TankSetup::dam_break(pph);
        for &t in &cli.threads {
            let row = cpu(&setup, cli, pph, t)?;
            row.print();
            rows.push(row);
        }
        if !cli.no_gpu {
            let row = gpu_row(&setup, cli, pph)?;
            row.print();
            rows.push(row);
        }
    }
    if let Some(dir) = &cli.out {
        let v: Vec<_> = rows
            .iter()
            .map(|r| {
                json!({
                    "backend": r.backend, "particles_per_height": r.pph, "particles": r.particles,
                    "steps": r.steps, "wall_seconds": r.seconds, "particle_steps_per_second": r.rate(),
                    "neighbor_search_seconds": r.phases.neighbor_search,
                    "interactions_seconds": r.phases.interactions,
                    "integration_seconds": r.phases.integration,
                    "cell_sort_seconds": r.phases.sorting,
                })
            })
            .collect();
        let mut m = serde_json::Map::new();
        m.insert("runs".into(), json!(v));
        sph::summary::write(&dir.join("benchmark.json"), &m)?;
    }
    Ok(())
}

fn main() {
    let cli = Cli::parse();
    sph::cli::exit_on_error(run(&cli));
}
