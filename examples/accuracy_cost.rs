//! The accuracy-cost study: every validation case over its resolutions and one setting
//! at a time, error against wall time. Writes `results.csv` (one row per run, resumed when
//! run again), per case a Pareto plot and a convergence plot (SVG) and `report.md`. With
//! `--target-error E --case NAME` it reads `results.csv` and prints the cheapest setting
//! that reached E, and its time at `--particles N`.

use clap::Parser;
use sph::study::grid::{Grid, SHIPPED_GRID};
use sph::study::{Backends, StudyOptions};
use std::path::PathBuf;

#[derive(Parser, Debug)]
#[command(
    about = "What accuracy costs: runs the study's grid, draws the Pareto fronts, answers what to run",
    long_about = None
)]
struct Cli {
    /// Output folder: results.csv, report.md, the plots, runs/ (each run's own output).
    #[arg(long, default_value = "out/accuracy_cost")]
    out: PathBuf,
    /// The grid (TOML) [default: the shipped docs/accuracy_cost/grid.toml].
    #[arg(long)]
    grid: Option<PathBuf>,
    /// Cases to run, comma-separated [default: all in the grid].
    #[arg(long, value_delimiter = ',')]
    cases: Vec<String>,
    /// The grid's quick settings: two coarse levels, short runs, one variation (seconds).
    #[arg(long)]
    quick: bool,
    /// Which backends' runs to make (GPU runs need an adapter; lavapipe's are marked software).
    #[arg(long, value_enum, default_value_t = Backends::Both)]
    backend: Backends,
    /// A run that takes longer than this (wall seconds) stops and is recorded as failed.
    #[arg(long, default_value_t = 300.0)]
    wall_limit: f64,
    /// Worker threads of each run [default: all cores].
    #[arg(long)]
    threads: Option<usize>,
    /// Only rewrite report.md and the plots from the existing results.csv.
    #[arg(long)]
    report_only: bool,
    /// "What should I run?": the largest acceptable headline error (a fraction: 0.05 is 5 %);
    /// reads results.csv in --out (or --results) and runs nothing. Needs --case.
    #[arg(long)]
    target_error: Option<f64>,
    /// The case of --target-error.
    #[arg(long)]
    case: Option<String>,
    /// With --target-error: the particle count to predict the wall time at.
    #[arg(long)]
    particles: Option<f64>,
    /// With --target-error: the results to read [default: OUT/results.csv].
    #[arg(long)]
    results: Option<PathBuf>,
    /// No progress lines.
    #[arg(long)]
    quiet: bool,
}

fn main() {
    let cli = Cli::parse();
    sph::cli::exit_on_error(run(&cli));
}

fn run(cli: &Cli) -> sph::Result<()> {
    let grid = match &cli.grid {
        Some(path) => {
            let text = std::fs::read_to_string(path).map_err(|e| {
                sph::Error::Input(format!("cannot read the grid {}: {e}", path.display()))
            })?;
            Grid::parse(&text, &path.display().to_string())?
        }
        None => Grid::parse(SHIPPED_GRID, "docs/accuracy_cost/grid.toml")?,
    };
    if let Some(target) = cli.target_error {
        let Some(case) = &cli.case else {
            return sph::input("--target-error needs --case NAME");
        };
        let path = cli
            .results
            .clone()
            .unwrap_or_else(|| cli.out.join("results.csv"));
        if !path.exists() {
            return sph::input(format!(
                "{} does not exist: run the study first, or point --results at a results.csv \
                 (the shipped one is docs/accuracy_cost/results.csv)",
                path.display()
            ));
        }
        let rows = sph::study::results::read(&path)?;
        print!(
            "{}",
            sph::study::what_should_i_run(&rows, &grid, case, target, cli.particles)?
        );
        return Ok(());
    }
    if cli.report_only {
        let rows = sph::study::results::read(&cli.out.join("results.csv"))?;
        sph::study::write_report(&cli.out, &grid, &rows, 0.0)?;
        eprintln!("report in {}", cli.out.join("report.md").display());
        return Ok(());
    }
    if !(cli.wall_limit > 0.0 && cli.wall_limit.is_finite()) {
        return sph::input(format!(
            "--wall-limit must be positive, got {}",
            cli.wall_limit
        ));
    }
    let opts = StudyOptions {
        out: cli.out.clone(),
        grid,
        cases: cli.cases.clone(),
        quick: cli.quick,
        backends: cli.backend,
        wall_limit: cli.wall_limit,
        threads: cli.threads,
        quiet: cli.quiet,
    };
    let o = sph::study::run(&opts)?;
    eprintln!(
        "{} runs made ({} failed), {} kept from before, {} of the other backend left out; report in {}",
        o.ran,
        o.failed,
        o.kept,
        o.left_out,
        cli.out.join("report.md").display()
    );
    Ok(())
}
