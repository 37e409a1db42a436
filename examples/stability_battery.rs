//! The stability battery: the cases that break SPH codes (a column at rest for 20 s, the
//! dam break through its impacts, the step size at its limit, high Reynolds numbers, a
//! long elastic oscillation, a dense granular pile), each with criteria, on the CPU (f64)
//! and the GPU (f32). Prints each check as it is made and writes `battery.csv`,
//! `battery.md`, the wall pressure plots and each run's own output under `--out`.

use clap::Parser;
use sph::battery::{run, BatteryOptions, Status};
use sph::study::Backends;
use std::path::PathBuf;

#[derive(Parser, Debug)]
#[command(
    name = "stability_battery",
    about = "Runs the stability battery and writes battery.csv and battery.md",
    long_about = None
)]
struct Cli {
    /// Output folder.
    #[arg(long, default_value = "out/stability_battery")]
    out: PathBuf,
    /// Coarse and short: the variant `cargo test` runs.
    #[arg(long)]
    quick: bool,
    /// Where the runs compute: cpu, gpu, or both (the GPU where an adapter exists).
    #[arg(long, value_enum, default_value_t = Backends::Both)]
    backend: Backends,
    /// Only these cases (comma-separated) [default: all].
    #[arg(long, value_delimiter = ',')]
    cases: Vec<String>,
    /// Worker threads per run [default: all cores].
    #[arg(long)]
    threads: Option<usize>,
    /// No progress from the runs themselves.
    #[arg(long)]
    quiet: bool,
}

fn main() {
    let cli = Cli::parse();
    let opts = BatteryOptions {
        out: cli.out.clone(),
        cases: cli.cases,
        quick: cli.quick,
        backends: cli.backend,
        threads: cli.threads,
        quiet: cli.quiet,
    };
    sph::cli::exit_on_error(run(&opts).map(|rows| {
        let fails = rows.iter().filter(|r| r.status == Status::Fail).count();
        eprintln!(
            "{} checks, {fails} FAIL; table in {}",
            rows.len(),
            cli.out.join("battery.md").display()
        );
    }));
}
