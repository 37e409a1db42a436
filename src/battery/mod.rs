//! The stability battery: the cases that break SPH codes, run long enough to break them,
//! each with criteria, through the examples' own code (`examples::run_example`), on the
//! CPU (f64) and the GPU (f32). Every bound is justified where the case is declared
//! (`cases.rs`); a FAIL is reported, never hidden.

pub mod cases;

use crate::examples::{run_example, Summary};
use crate::study::Backends;
use crate::{input, Result};
use cases::{Bound, Case, Outcome};
use serde::Serialize;
use std::path::{Path, PathBuf};
use std::time::Instant;

#[derive(Clone, Debug)]
pub struct BatteryOptions {
    pub out: PathBuf,
    /// The cases to run (all when empty).
    pub cases: Vec<String>,
    pub quick: bool,
    pub backends: Backends,
    pub threads: Option<usize>,
    pub quiet: bool,
}

/// One line of the table: a check of one run.
#[derive(Clone, Debug, Serialize)]
pub struct Row {
    pub case: String,
    pub backend: String,
    pub precision: String,
    pub check: String,
    pub bound: String,
    pub measured: String,
    pub status: Status,
    pub wall_seconds: f64,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
pub enum Status {
    #[serde(rename = "PASS")]
    Pass,
    #[serde(rename = "FAIL")]
    Fail,
    /// Measured and shown, with no bound (a known drift the case reports).
    #[serde(rename = "INFO")]
    Info,
}

impl Status {
    pub fn name(&self) -> &'static str {
        match self {
            Status::Pass => "PASS",
            Status::Fail => "FAIL",
            Status::Info => "INFO",
        }
    }
}

/// Runs the chosen cases and writes `battery.csv`, `battery.md` and the sensor plots;
/// returns the rows.
pub fn run(opts: &BatteryOptions) -> Result<Vec<Row>> {
    let all = cases::cases();
    for c in &opts.cases {
        if !all.iter().any(|k| k.name == c.as_str()) {
            return input(format!(
                "no battery case `{c}`: use one of {}",
                all.iter().map(|k| k.name).collect::<Vec<_>>().join(", ")
            ));
        }
    }
    let gpu = opts
        .backends
        .gpu("no GPU adapter: the battery runs on the CPU only")?;
    let cpu = opts.backends != Backends::Gpu;
    // In the order `--cases` names them, or as declared.
    let chosen: Vec<&Case> = if opts.cases.is_empty() {
        all.iter().collect()
    } else {
        opts.cases
            .iter()
            .filter_map(|n| all.iter().find(|c| c.name == n.as_str()))
            .collect()
    };
    let chosen: Vec<&Case> = chosen
        .into_iter()
        .filter(|c| !opts.quick || c.in_quick())
        .collect();
    let mut runs: Vec<(&Case, bool)> = Vec::new();
    for c in &chosen {
        if cpu {
            runs.push((c, false));
        }
        if gpu && c.on_gpu(opts.quick) {
            runs.push((c, true));
        }
    }
    let mut rows = Vec::new();
    let start = Instant::now();
    for (k, (case, on_gpu)) in runs.iter().enumerate() {
        let backend = if *on_gpu { "gpu" } else { "cpu" };
        let dir = opts.out.join(case.name).join(backend);
        let mut flags = case.flags(opts.quick, *on_gpu);
        flags.extend(["--out".into(), dir.display().to_string()]);
        flags.extend(["--output-interval".into(), "0".into()]);
        if opts.quiet {
            flags.push("--quiet".into());
        }
        if let Some(t) = opts.threads {
            flags.extend(["--threads".into(), t.to_string()]);
        }
        eprintln!(
            "[{}/{}] {} on the {backend}: {} {}",
            k + 1,
            runs.len(),
            case.name,
            case.example,
            flags.join(" ")
        );
        let t0 = Instant::now();
        let result = run_example(case.example, &flags);
        let wall = t0.elapsed().as_secs_f64();
        let precision = if *on_gpu { "f32" } else { "f64" };
        let new = check(case, &result, backend, precision, wall);
        for r in &new {
            eprintln!(
                "    {} {}: {} (bound {})",
                r.status.name(),
                r.check,
                r.measured,
                r.bound
            );
        }
        rows.extend(new);
        write_tables(&opts.out, &rows, opts.quick)?;
        eprintln!(
            "    {:.0} s; {:.0} s so far",
            wall,
            start.elapsed().as_secs_f64()
        );
    }
    sensor_plots(&opts.out)?;
    Ok(rows)
}

/// The rows of one run: each check against its bound, or the error (expected or not).
fn check(
    case: &Case,
    result: &Result<Summary>,
    backend: &str,
    precision: &str,
    wall: f64,
) -> Vec<Row> {
    let row = |check: &str, bound: String, measured: String, status: Status| Row {
        case: case.name.into(),
        backend: backend.into(),
        precision: precision.into(),
        check: check.into(),
        bound,
        measured,
        status,
        wall_seconds: wall,
    };
    match (&case.outcome, result) {
        (Outcome::StopsOrFlagged(words, _), Err(e)) => {
            let msg = e.to_string();
            let named = words.iter().any(|w| msg.contains(w));
            vec![row(
                "stopped or flagged",
                format!("an error naming {}, or a failed check", words.join(" or ")),
                short(&msg),
                if named { Status::Pass } else { Status::Fail },
            )]
        }
        (Outcome::StopsOrFlagged(words, checks), Ok(s)) => {
            let failed: Vec<String> = checks
                .iter()
                .filter_map(|c| {
                    let v = (c.value)(s)?;
                    (!c.bound.holds(v))
                        .then(|| format!("{} = {v:.4} ({})", c.what, c.bound.describe()))
                })
                .collect();
            vec![row(
                "stopped or flagged",
                format!("an error naming {}, or a failed check", words.join(" or ")),
                if failed.is_empty() {
                    "ran to the end and passed every check".into()
                } else {
                    format!("ran to the end, flagged: {}", failed.join("; "))
                },
                if failed.is_empty() {
                    Status::Fail
                } else {
                    Status::Pass
                },
            )]
        }
        (Outcome::Runs(_), Err(e)) => vec![row(
            "runs to the end",
            "no error".into(),
            short(&e.to_string()),
            Status::Fail,
        )],
        (Outcome::Runs(checks), Ok(s)) => checks
            .iter()
            .map(|c| {
                let value = (c.value)(s);
                let (status, measured) = match value {
                    None => (Status::Fail, "not in summary.json".to_string()),
                    Some(v) => (
                        match c.bound {
                            Bound::Report => Status::Info,
                            b if b.holds(v) => Status::Pass,
                            _ => Status::Fail,
                        },
                        format!("{v:.4}"),
                    ),
                };
                row(c.what, c.bound.describe(), measured, status)
            })
            .collect(),
    }
}

fn short(msg: &str) -> String {
    let m: String = msg.chars().take(160).collect();
    if m.len() < msg.len() {
        format!("{m}...")
    } else {
        m
    }
}

/// `battery.csv` and `battery.md`, rewritten (atomically) after every run.
fn write_tables(out: &Path, rows: &[Row], quick: bool) -> Result<()> {
    let mut w = csv::Writer::from_writer(Vec::new());
    for r in rows {
        w.serialize(r)
            .map_err(|e| crate::Error::Input(format!("battery.csv: {e}")))?;
    }
    let bytes = w
        .into_inner()
        .map_err(|e| crate::Error::Input(format!("battery.csv: {e}")))?;
    crate::vtk::write_atomic(&out.join("battery.csv"), &bytes)?;
    let mut md = String::from("# Stability battery\n\n");
    md.push_str(if quick {
        "The quick battery (coarse, short: what `cargo test` runs).\n\n"
    } else {
        "The full battery (`cargo run --release --example stability_battery`).\n\n"
    });
    let (pass, fail) = (
        rows.iter().filter(|r| r.status == Status::Pass).count(),
        rows.iter().filter(|r| r.status == Status::Fail).count(),
    );
    md.push_str(&format!(
        "{pass} PASS, {fail} FAIL, {} INFO.\n\n",
        rows.len() - pass - fail
    ));
    md.push_str("| case | backend | precision | check | bound | measured | status | wall (s) |\n");
    md.push_str("|---|---|---|---|---|---|---|---|\n");
    for r in rows {
        md.push_str(&format!(
            "| {} | {} | {} | {} | {} | {} | {} | {:.0} |\n",
            r.case,
            r.backend,
            r.precision,
            r.check,
            r.bound,
            r.measured.replace('|', "/"),
            r.status.name(),
            r.wall_seconds
        ));
    }
    md.push_str("\n## The cases\n\n");
    for c in cases::cases() {
        if rows.iter().any(|r| r.case == c.name) {
            md.push_str(&format!(
                "- `{}`: {} (`{} {}`).\n",
                c.name,
                c.about,
                c.example,
                c.flags(quick, false).join(" ")
            ));
        }
    }
    md.push_str("\nWhy each bound is what it is: the comments in `src/battery/cases.rs`.\n");
    crate::vtk::write_atomic(&out.join("battery.md"), md.as_bytes())
}

/// P1 and P2 of the dam breaks against time (`pressure_sensors_P1.svg`, `..._P2.svg`), one
/// curve per run that wrote `pressure_sensors.csv`.
fn sensor_plots(out: &Path) -> Result<()> {
    let mut runs: Vec<(String, Vec<Vec<f64>>)> = Vec::new();
    for case in cases::cases()
        .iter()
        .filter(|c| c.example == "dam_break_2d")
    {
        for backend in ["cpu", "gpu"] {
            let path = out
                .join(case.name)
                .join(backend)
                .join("pressure_sensors.csv");
            let Ok(text) = std::fs::read_to_string(&path) else {
                continue;
            };
            let rows = crate::scenes::cases::reference_rows(&text, 5);
            if !rows.is_empty() {
                runs.push((format!("{} ({backend})", case.name), rows));
            }
        }
    }
    if runs.is_empty() {
        return Ok(());
    }
    // TrixiParticles' dam break: H = 0.6 m, g = 9.81.
    let (h, g, rho0): (f64, f64, f64) = (0.6, 9.81, 1000.0);
    let time_scale = (h / g).sqrt();
    for (k, sensor) in ["P1", "P2"].iter().enumerate() {
        let mut plot = crate::plot::Plot::new(
            &format!("dam break: pressure at {sensor} on the right wall"),
            "t sqrt(g / H)",
            "p / (rho0 g H)",
        );
        for (i, (name, rows)) in runs.iter().enumerate() {
            plot.series.push(crate::plot::Series {
                label: name.clone(),
                rgb: crate::plot::COLOURS[i % crate::plot::COLOURS.len()],
                points: rows
                    .iter()
                    .map(|r| (r[0] / time_scale, r[k + 1] / (rho0 * g * h)))
                    .collect(),
                style: crate::plot::Style::Line,
            });
        }
        plot.write_svg(&out.join(format!("pressure_sensors_{sensor}.svg")))?;
    }
    Ok(())
}
