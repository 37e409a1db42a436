//! The accuracy-cost study: runs each validation case over its resolutions and one
//! setting at a time (kernel, smoothing length, integrator, CFL, precision, backend,
//! physics options), through the examples' own code, and shows what each error costs in
//! wall time: `results.csv`, Pareto and convergence plots, `report.md`, and the answer to
//! "which setting reaches this error cheapest?".

pub mod analysis;
pub mod grid;
pub mod report;
pub mod results;

use crate::examples::Settings;
use crate::{input, Result};
use grid::{Grid, RunSpec};
use results::{num, Row};
use std::collections::BTreeSet;
use std::path::{Path, PathBuf};
use std::sync::OnceLock;
use std::time::Instant;

/// The shipped study's rows, compiled in: what the examples quote at start.
pub const SHIPPED_RESULTS: &str = include_str!("../../docs/accuracy_cost/results.csv");

/// Which backends' runs the study makes.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum Backends {
    Cpu,
    Gpu,
    /// The CPU's runs, and the GPU's where an adapter exists.
    Both,
}

impl Backends {
    /// Whether the GPU runs: never for `cpu`; for `gpu` an adapter is required (its absence
    /// is the error); for `both` where an adapter exists, saying `left_out` and why where
    /// none does.
    pub fn gpu(&self, left_out: &str) -> Result<bool> {
        match self {
            Backends::Cpu => Ok(false),
            Backends::Gpu => crate::gpu::gpu().map(|_| true),
            Backends::Both => match crate::gpu::gpu() {
                Ok(_) => Ok(true),
                Err(e) => {
                    eprintln!("{left_out}: {e}");
                    Ok(false)
                }
            },
        }
    }
}

#[derive(Clone, Debug)]
pub struct StudyOptions {
    pub out: PathBuf,
    pub grid: Grid,
    /// The cases to run (all when empty).
    pub cases: Vec<String>,
    pub quick: bool,
    pub backends: Backends,
    /// Each run stops with an error (a failed row) after this many wall seconds; a
    /// variation already after five times its level's default run (at least 10 s).
    pub wall_limit: f64,
    pub threads: Option<usize>,
    /// No progress lines.
    pub quiet: bool,
}

/// What one invocation did.
#[derive(Clone, Debug, Default)]
pub struct StudyOutcome {
    pub ran: usize,
    pub failed: usize,
    /// Runs already in `results.csv`, not run again.
    pub kept: usize,
    /// Runs left out by the backend choice (GPU runs without an adapter or with
    /// `--backend cpu`; CPU runs with `--backend gpu`).
    pub left_out: usize,
}

fn is_gpu(spec: &RunSpec) -> bool {
    spec.flags
        .windows(2)
        .any(|w| w[0] == "--backend" && w[1] == "gpu")
}

/// A short, stable folder name for a run's own output.
fn run_folder(spec: &RunSpec) -> String {
    // FNV-1a of the key: the same run always writes to the same folder.
    let h = spec.key().bytes().fold(0xcbf29ce484222325u64, |h, b| {
        (h ^ b as u64).wrapping_mul(0x100000001b3)
    });
    format!("{h:016x}")
}

/// CPU ticks (busy, total) of the machine and of this process, from /proc (Linux).
fn cpu_ticks() -> Option<(u64, u64, u64)> {
    let stat = std::fs::read_to_string("/proc/stat").ok()?;
    let v: Vec<u64> = stat
        .lines()
        .next()?
        .split_whitespace()
        .skip(1)
        .filter_map(|x| x.parse().ok())
        .collect();
    let total: u64 = v.iter().take(8).sum();
    let idle = v.get(3)? + v.get(4).unwrap_or(&0);
    let own = std::fs::read_to_string("/proc/self/stat").ok()?;
    // The fields after the command name (which may hold spaces) in parentheses: state,
    // ppid, pgrp, session, tty, tpgid, flags, four fault counts, utime, stime.
    let rest: Vec<&str> = own.rsplit_once(')')?.1.split_whitespace().collect();
    let tick = |i: usize| rest.get(i).and_then(|x| x.parse::<u64>().ok());
    let own_busy = tick(11)? + tick(12)?;
    Some((total - idle, total, own_busy))
}

/// The share of the machine other processes kept busy between two readings.
fn other_load(before: Option<(u64, u64, u64)>, after: Option<(u64, u64, u64)>) -> f64 {
    match (before, after) {
        // Under about half a second of two cores the tick counts are too coarse to say.
        (Some(a), Some(b)) if b.1 >= a.1 + 100 => {
            let busy = b.0.saturating_sub(a.0) as f64;
            let own = b.2.saturating_sub(a.2) as f64;
            ((busy - own) / (b.1 - a.1) as f64).max(0.0)
        }
        _ => f64::NAN,
    }
}

/// The estimated wall time of a run not yet made: the mean of the finished runs of its
/// case at its level, or the case's finest finished level scaled by 2.8 a level (twice
/// the particles and sqrt 2 the steps), or the mean of everything finished.
fn estimate(spec: &RunSpec, specs: &[RunSpec], walls: &[Option<f64>]) -> f64 {
    let done = |f: &dyn Fn(&RunSpec) -> bool| -> Vec<f64> {
        specs
            .iter()
            .zip(walls)
            .filter(|(s, w)| w.is_some() && f(s))
            .map(|(_, w)| w.unwrap())
            .collect()
    };
    let mean = |v: &[f64]| v.iter().sum::<f64>() / v.len() as f64;
    let same = done(&|s| s.case == spec.case && s.level == spec.level);
    if !same.is_empty() {
        return mean(&same);
    }
    let case_levels: Vec<f64> = specs
        .iter()
        .filter(|s| s.case == spec.case)
        .map(|s| s.level)
        .fold(Vec::new(), |mut v, l| {
            if !v.contains(&l) {
                v.push(l);
            }
            v
        });
    let idx = |l: f64| case_levels.iter().position(|x| *x == l).unwrap_or(0) as i32;
    for &l in case_levels.iter().rev() {
        let at = done(&|s| s.case == spec.case && s.level == l);
        if !at.is_empty() && idx(l) < idx(spec.level) {
            return mean(&at) * 2.8f64.powi(idx(spec.level) - idx(l));
        }
    }
    let all: Vec<f64> = walls.iter().flatten().copied().collect();
    if all.is_empty() {
        1.0
    } else {
        mean(&all)
    }
}

fn clock(s: f64) -> String {
    let s = s.max(0.0).round() as u64;
    if s >= 3600 {
        format!("{}:{:02}:{:02}", s / 3600, s / 60 % 60, s % 60)
    } else {
        format!("{}:{:02}", s / 60, s % 60)
    }
}

/// Today's date (UTC) as YYYY-MM-DD.
fn today() -> String {
    let days = std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .map(|d| d.as_secs() / 86400)
        .unwrap_or(0) as i64;
    // Civil date from days since 1970-01-01 (Howard Hinnant's algorithm).
    let z = days + 719468;
    let era = z.div_euclid(146097);
    let doe = z - era * 146097;
    let yoe = (doe - doe / 1460 + doe / 36524 - doe / 146096) / 365;
    let doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
    let mp = (5 * doy + 2) / 153;
    let d = doy - (153 * mp + 2) / 5 + 1;
    let m = if mp < 10 { mp + 3 } else { mp - 9 };
    let y = yoe + era * 400 + if m <= 2 { 1 } else { 0 };
    format!("{y:04}-{m:02}-{d:02}")
}

/// Runs the study: every run of the grid not yet in `out/results.csv`, each written to the
/// CSV as it finishes (so a stopped study resumes where it was), then the report and plots.
pub fn run(opts: &StudyOptions) -> Result<StudyOutcome> {
    let mut specs = opts.grid.runs(&opts.cases, opts.quick)?;
    let mut outcome = StudyOutcome::default();
    let gpu_runs = specs.iter().filter(|s| is_gpu(s)).count();
    let keep_gpu = gpu_runs > 0 && opts.backends.gpu("the GPU runs are left out")?;
    specs.retain(|s| {
        let keep = if is_gpu(s) {
            keep_gpu
        } else {
            opts.backends != Backends::Gpu
        };
        if !keep {
            outcome.left_out += 1;
        }
        keep
    });
    if let (true, Ok(gpu)) = (keep_gpu, crate::gpu::gpu()) {
        if gpu.is_software() && !opts.quiet {
            eprintln!(
                "the GPU is {}, a software rasteriser: its runs are marked as such and kept off the fronts",
                gpu.describe()
            );
        }
    }
    std::fs::create_dir_all(&opts.out)
        .map_err(|e| crate::Error::Input(format!("cannot create {}: {e}", opts.out.display())))?;
    let csv = opts.out.join("results.csv");
    let mut rows = results::read(&csv)?;
    let done: BTreeSet<String> = rows.iter().filter_map(|r| r.get("key").cloned()).collect();
    let mut walls: Vec<Option<f64>> = specs
        .iter()
        .map(|s| {
            rows.iter()
                .find(|r| r.get("key") == Some(&s.key()))
                .and_then(|r| num(r, "wall_seconds"))
        })
        .collect();
    let todo: Vec<usize> = (0..specs.len())
        .filter(|i| !done.contains(&specs[*i].key()))
        .collect();
    outcome.kept = specs.len() - todo.len();
    if !opts.quiet {
        eprintln!(
            "accuracy-cost study: {} runs, {} of them already in {} ({} to run)",
            specs.len(),
            outcome.kept,
            csv.display(),
            todo.len()
        );
    }
    let start = Instant::now();
    for (n, &i) in todo.iter().enumerate() {
        let spec = &specs[i];
        let case = opts
            .grid
            .case(&spec.case)
            .expect("a run's case is in its grid");
        let folder = opts
            .out
            .join("runs")
            .join(&spec.case)
            .join(run_folder(spec));
        // A variation that blows up tends to crawl rather than fail (the step collapses):
        // it stops at five times its level's default run, or 10 s, whichever is longer
        // (the costliest sound variations measured, h = 2 dp and CFL 0.5, take about 2.5
        // times the default). The software GPU is exempt: it is ten times slower.
        let default_wall = rows
            .iter()
            .find(|r| {
                r.get("case") == Some(&spec.case)
                    && r.get("axis").map(String::as_str) == Some("default")
                    && num(r, "level") == Some(spec.level)
            })
            .and_then(|r| num(r, "wall_seconds"));
        let limit = match default_wall {
            Some(w) if spec.axis != "default" && !is_gpu(spec) => {
                opts.wall_limit.min((5.0 * w).max(10.0))
            }
            _ => opts.wall_limit,
        };
        let mut flags = spec.flags.clone();
        flags.extend(
            [
                "--quiet".to_string(),
                "--output-interval".into(),
                "0".into(),
                "--wall-limit".into(),
                crate::cli::number(limit),
                "--out".into(),
                folder.display().to_string(),
            ]
            .into_iter()
            .chain(
                opts.threads
                    .iter()
                    .flat_map(|t| ["--threads".to_string(), t.to_string()]),
            ),
        );
        let before = cpu_ticks();
        let t0 = Instant::now();
        let result = crate::examples::run_example(&spec.example, &flags);
        let wall = t0.elapsed().as_secs_f64();
        let load = other_load(before, cpu_ticks());
        let row = match &result {
            Ok(summary) => results::row_of(spec, &case.error, &case.spacing, summary, load),
            Err(e) => results::failed_row(spec, &e.to_string(), wall),
        };
        walls[i] = Some(wall);
        if result.is_err() {
            outcome.failed += 1;
        }
        outcome.ran += 1;
        if !opts.quiet {
            let remaining: f64 = todo[n + 1..]
                .iter()
                .map(|&j| estimate(&specs[j], &specs, &walls))
                .sum();
            let what = match (&result, num(&row, "error")) {
                (Ok(_), Some(e)) => format!("{} {:.3} %", case.error, 100.0 * e),
                (Ok(_), None) => format!("no {}", case.error),
                (Err(e), _) => format!("FAILED: {e}"),
            };
            eprintln!(
                "[{}/{}] {} {}: {:.1} s, {what}{} | elapsed {}, about {} left",
                n + 1,
                todo.len(),
                spec.case,
                spec.label(),
                wall,
                if load > 0.1 {
                    " (other load on the machine)"
                } else {
                    ""
                },
                clock(start.elapsed().as_secs_f64()),
                clock(remaining)
            );
        }
        rows.retain(|r| r.get("key") != Some(&spec.key()));
        rows.push(row);
        results::write(&csv, &rows)?;
    }
    write_report(&opts.out, &opts.grid, &rows, start.elapsed().as_secs_f64())?;
    Ok(outcome)
}

/// Rewrites `report.md` and the plots from the rows.
pub fn write_report(out: &Path, grid: &Grid, rows: &[Row], elapsed: f64) -> Result<()> {
    let threads: BTreeSet<&str> = rows
        .iter()
        .filter_map(|r| r.get("threads").map(String::as_str))
        .collect();
    let devices: BTreeSet<&str> = rows
        .iter()
        .filter_map(|r| r.get("device").map(String::as_str))
        .collect();
    let total: f64 = rows.iter().filter_map(|r| num(r, "wall_seconds")).sum();
    let invocation = if elapsed > 0.0 {
        format!(" (this invocation took {:.1} minutes)", elapsed / 60.0)
    } else {
        String::new()
    };
    let header = format!(
        "Made on {} by `cargo run --release --example accuracy_cost`: {} runs, {:.1} minutes of run time{invocation}. \
         Devices: {}; threads: {}.",
        today(),
        rows.len(),
        total / 60.0,
        devices.into_iter().collect::<Vec<_>>().join("; "),
        threads.into_iter().collect::<Vec<_>>().join(", ")
    );
    report::write(out, grid, rows, &header)
}

/// The cheapest measured setting of `case` that reached `target`, and its wall time
/// predicted at `particles` (its own particle count when `None`), as text to print.
pub fn what_should_i_run(
    rows: &[Row],
    grid: &Grid,
    case: &str,
    target: f64,
    particles: Option<f64>,
) -> Result<String> {
    let Some(c) = grid.case(case) else {
        return input(format!(
            "no case `{case}`: use {}",
            grid.cases
                .iter()
                .map(|c| c.name.as_str())
                .collect::<Vec<_>>()
                .join(", ")
        ));
    };
    if !(target > 0.0 && target.is_finite()) {
        return input(format!(
            "--target-error must be a positive fraction (0.05 for 5 %), got {target}"
        ));
    }
    let mine = report::case_rows(rows, case);
    if mine.is_empty() {
        return input(format!(
            "the results hold no run of `{case}`: run the study for it first"
        ));
    }
    let Some(best) = analysis::cheapest(&mine, target) else {
        let least = mine
            .iter()
            .filter(|r| results::counts(r))
            .filter_map(|r| num(r, "error"))
            .fold(f64::INFINITY, f64::min);
        return input(format!(
            "no run of `{case}` reached {} {:.3} % (the best reached {:.3} %): extend the grid with finer levels",
            c.error,
            100.0 * target,
            100.0 * least
        ));
    };
    let field = |k: &str| best.get(k).cloned().unwrap_or_default();
    let fam = report::family(&mine, &field("axis"), &field("variation"));
    let n_run = num(best, "particles").unwrap_or(0.0);
    let n = particles.unwrap_or(n_run);
    // One level only: wall ~ N^1.5 in 2D (particles times CFL steps ~ N^(1/2)).
    let (wall, q, s) = analysis::predict(best, &fam, n, 1.5);
    let mut text = format!(
        "cheapest measured setting of `{case}` with {} <= {:.3} %: {}\n  {}\n  measured: {} {:.3} %, {:.2} s wall, {} particles, {} steps, {} threads on {}\n",
        c.error,
        100.0 * target,
        report::label(best),
        best.get("command").map(String::as_str).unwrap_or(""),
        c.error,
        100.0 * num(best, "error").unwrap_or(f64::NAN),
        num(best, "wall_seconds").unwrap_or(f64::NAN),
        n_run,
        best.get("time_steps").map(String::as_str).unwrap_or("?"),
        best.get("threads").map(String::as_str).unwrap_or("?"),
        best.get("device").map(String::as_str).unwrap_or("?"),
    );
    let basis = match s {
        Some(s) => format!(
            "over this setting's levels the wall time grew as N^{q:.2} and the step count as N^{s:.2}"
        ),
        None => format!("one level measured: assumed wall ~ N^{q:.2} (2D, CFL steps ~ N^0.5)"),
    };
    text.push_str(&format!(
        "  predicted at {n:.0} particles: about {wall:.1} s on the same machine ({basis}; the error at another resolution is not predicted)\n"
    ));
    Ok(text)
}

fn shipped() -> &'static [Row] {
    static ROWS: OnceLock<Vec<Row>> = OnceLock::new();
    ROWS.get_or_init(|| results::read_text(SHIPPED_RESULTS).unwrap_or_default())
}

/// What the shipped study measured for exactly these settings, if it ran them.
pub fn shipped_measurement(example: &str, settings: &Settings) -> Option<&'static Row> {
    let text = results::settings_text(settings.iter().map(|(k, v)| (k.as_str(), v.as_str())));
    shipped().iter().find(|r| {
        r.get("example").map(String::as_str) == Some(example)
            && r.get("settings") == Some(&text)
            && r.get("status").map(String::as_str) == Some("ok")
    })
}

/// Prints, at an example's start, the errors and the time the shipped study measured for
/// its settings (nothing when it did not run them, or when `quiet`).
pub fn expect(example: &str, settings: &Settings, quiet: bool) {
    if quiet {
        return;
    }
    let Some(r) = shipped_measurement(example, settings) else {
        return;
    };
    let errors: Vec<String> = r
        .iter()
        .filter_map(|(k, v)| {
            let name = k.strip_prefix("error_")?;
            let e: f64 = v.parse().ok()?;
            Some(format!("{name} {:.2} %", 100.0 * e))
        })
        .collect();
    eprintln!(
        "expect {}, about {:.1} s wall: the shipped accuracy-cost study measured these settings \
         with {} threads on {} (docs/accuracy_cost/report.md)",
        errors.join(", "),
        num(r, "wall_seconds").unwrap_or(f64::NAN),
        r.get("threads").map(String::as_str).unwrap_or("?"),
        r.get("device").map(String::as_str).unwrap_or("?")
    );
}
