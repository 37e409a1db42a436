//! `report.md` and the plots: per case, the Pareto front (error against wall time), the
//! observed convergence orders, the cheapest setting per error level and the cost of
//! halving the error.

use super::analysis::{cheapest, halvings, order, pareto_front};
use super::grid::{CaseGrid, Grid};
use super::results::{num, Row};
use crate::plot::{Plot, Series, Style, COLOURS};
use crate::Result;
use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::path::Path;

/// The error levels the report names the cheapest setting for.
pub const TARGETS: [f64; 3] = [0.10, 0.03, 0.01];

fn pct(e: f64) -> String {
    if e >= 0.1 {
        format!("{:.1} %", 100.0 * e)
    } else if e >= 0.001 {
        format!("{:.2} %", 100.0 * e)
    } else {
        format!("{:.2e}", e)
    }
}

fn secs(w: f64) -> String {
    if w >= 10.0 {
        format!("{w:.0} s")
    } else if w >= 0.1 {
        format!("{w:.2} s")
    } else {
        format!("{:.1} ms", 1e3 * w)
    }
}

/// A run's short label: its variation (or "defaults") at its level.
pub fn label(r: &Row) -> String {
    let v = r.get("variation").map(String::as_str).unwrap_or("");
    let v = if v.is_empty() {
        "defaults".to_string()
    } else {
        v.replace("--", "")
    };
    format!(
        "{v} @ {}",
        r.get("level").map(String::as_str).unwrap_or("?")
    )
}

/// The rows of one case.
pub fn case_rows<'a>(rows: &'a [Row], case: &str) -> Vec<&'a Row> {
    rows.iter()
        .filter(|r| r.get("case").map(String::as_str) == Some(case))
        .collect()
}

/// The runs of one variation over the levels (same axis and flags), coarse to fine.
pub fn family<'a>(rows: &[&'a Row], axis: &str, variation: &str) -> Vec<&'a Row> {
    let field = |r: &Row, k: &str| r.get(k).cloned().unwrap_or_default();
    let mut f: Vec<&Row> = rows
        .iter()
        .filter(|r| field(r, "axis") == axis && field(r, "variation") == variation)
        .copied()
        .collect();
    f.sort_by(|a, b| {
        num(a, "level")
            .unwrap_or(0.0)
            .total_cmp(&num(b, "level").unwrap_or(0.0))
    });
    f
}

/// The variations of a case in the order the grid lists them: defaults first.
fn variations(rows: &[&Row]) -> Vec<(String, String)> {
    let mut seen: Vec<(String, String)> = Vec::new();
    for r in rows {
        let k = (
            r.get("axis").cloned().unwrap_or_default(),
            r.get("variation").cloned().unwrap_or_default(),
        );
        if !seen.contains(&k) {
            seen.push(k);
        }
    }
    seen.sort_by_key(|k| k.0 != "default");
    seen
}

/// The axis the convergence plot draws one line per value of: the kernel where the
/// case varies it, else the integrator.
fn convergence_axis(case: &CaseGrid) -> &'static str {
    if case.vary.contains_key("kernel") {
        "kernel"
    } else {
        "integrator"
    }
}

/// Writes `report.md` and each case's `CASE_pareto.svg` and `CASE_convergence.svg` into `dir`.
pub fn write(dir: &Path, grid: &Grid, rows: &[Row], header: &str) -> Result<()> {
    let mut md = String::new();
    let _ = writeln!(md, "# What accuracy costs: the accuracy-cost study\n");
    let _ = writeln!(md, "{header}\n");
    let _ = writeln!(
        md,
        "Each case runs its resolution levels (about twice the particles from one to the next) \
         with the defaults, and with one setting changed at a time. The error is the example's \
         own (its `summary.json`), relative; the time is the run's wall time on the machine \
         above. Runs on a software GPU (lavapipe) are shown as hollow points and are never \
         on a front or in a table of times: their times say nothing of a GPU's. \
         `results.csv` holds every run, with its command line.\n"
    );
    for case in &grid.cases {
        let rows = case_rows(rows, &case.name);
        if rows.is_empty() {
            continue;
        }
        write_case(dir, case, &rows, &mut md)?;
    }
    crate::vtk::write_atomic(&dir.join("report.md"), md.as_bytes())
}

fn write_case(dir: &Path, case: &CaseGrid, rows: &[&Row], md: &mut String) -> Result<()> {
    let failed: Vec<&Row> = rows
        .iter()
        .filter(|r| r.get("status").is_some_and(|s| s.starts_with("failed")))
        .copied()
        .collect();
    let total: f64 = rows.iter().filter_map(|r| num(r, "wall_seconds")).sum();
    let _ = writeln!(md, "## `{}`: {}\n", case.name, case.description);
    let _ = writeln!(
        md,
        "`{}`, headline error `{}`; {} runs ({} failed), {} of wall time in all.",
        case.example,
        case.error,
        rows.len(),
        failed.len(),
        secs(total)
    );
    if !case.not_applicable.is_empty() {
        let na: Vec<String> = case
            .not_applicable
            .iter()
            .map(|(k, v)| format!("{k} ({v})"))
            .collect();
        let _ = writeln!(md, "Axes that do not apply: {}.", na.join("; "));
    }
    let pareto = format!("{}_pareto.svg", case.name);
    let convergence = format!("{}_convergence.svg", case.name);
    let _ = writeln!(
        md,
        "\n![{0} Pareto front]({pareto}) ![{0} convergence]({convergence})\n",
        case.name
    );

    let front = pareto_front(rows);
    let _ = writeln!(md, "### Pareto front (fastest first)\n");
    let _ = writeln!(
        md,
        "| wall | {} | setting | particles | steps |",
        case.error
    );
    let _ = writeln!(md, "|---|---|---|---|---|");
    for r in &front {
        let _ = writeln!(
            md,
            "| {} | {} | `{}` | {} | {} |",
            secs(num(r, "wall_seconds").unwrap()),
            pct(num(r, "error").unwrap()),
            label(r),
            r.get("particles").map(String::as_str).unwrap_or(""),
            r.get("time_steps").map(String::as_str).unwrap_or("")
        );
    }

    let _ = writeln!(md, "\n### Cheapest setting that reaches an error\n");
    let _ = writeln!(md, "| target | setting | {} | wall |", case.error);
    let _ = writeln!(md, "|---|---|---|---|");
    for t in TARGETS {
        match cheapest(rows, t) {
            Some(r) => {
                let _ = writeln!(
                    md,
                    "| {} | `{}` | {} | {} |",
                    pct(t),
                    label(r),
                    pct(num(r, "error").unwrap()),
                    secs(num(r, "wall_seconds").unwrap())
                );
            }
            None => {
                let _ = writeln!(md, "| {} | not reached within the grid | | |", pct(t));
            }
        }
    }

    let h = halvings(&front);
    let _ = writeln!(
        md,
        "\n### What each halving of the error costs (along the front)\n"
    );
    if h.is_empty() {
        let _ = writeln!(md, "The front holds no halving of the fastest run's error.");
    } else {
        let _ = writeln!(
            md,
            "| error from | to | wall from | wall to | time factor |"
        );
        // Each row: from a run on the front to the cheapest one with half its error or less.
        let _ = writeln!(md, "|---|---|---|---|---|");
        for (e0, e1, w0, w1) in h {
            let _ = writeln!(
                md,
                "| {} | {} | {} | {} | {:.1}x |",
                pct(e0),
                pct(e1),
                secs(w0),
                secs(w1),
                w1 / w0
            );
        }
    }

    let _ = writeln!(
        md,
        "\n### Observed order of convergence (error ~ {}^p over the levels)\n",
        case.spacing_label
    );
    let _ = writeln!(md, "| variation | p | levels | errors, coarse to fine |");
    let _ = writeln!(md, "|---|---|---|---|");
    for (axis, variation) in variations(rows) {
        let fam = family(rows, &axis, &variation);
        let name = if axis == "default" {
            "defaults".to_string()
        } else {
            format!("`{variation}`")
        };
        let errs: Vec<String> = fam
            .iter()
            .map(|r| match num(r, "error") {
                Some(e) if r.get("status").map(String::as_str) == Some("ok") => pct(e),
                _ => "failed".into(),
            })
            .collect();
        let p = order(&fam)
            .map(|(p, n)| format!("{p:.2} | {n}"))
            .unwrap_or_else(|| "- | -".into());
        let _ = writeln!(md, "| {name} | {p} | {} |", errs.join(", "));
    }
    if !failed.is_empty() {
        let _ = writeln!(md, "\n### Runs that failed\n");
        for r in &failed {
            let _ = writeln!(
                md,
                "- `{}`: {}",
                label(r),
                r.get("status")
                    .map(String::as_str)
                    .unwrap_or("")
                    .trim_start_matches("failed: ")
            );
        }
    }
    let loaded: Vec<&Row> = rows
        .iter()
        .filter(|r| num(r, "other_load").is_some_and(|l| l > 0.1))
        .copied()
        .collect();
    if !loaded.is_empty() {
        let _ = writeln!(
            md,
            "\n{} runs shared the machine with other load (more than 10 % of its cores busy with other processes): {}.",
            loaded.len(),
            loaded.iter().map(|r| format!("`{}`", label(r))).collect::<Vec<_>>().join(", ")
        );
    }
    let _ = writeln!(md);
    pareto_plot(case, rows, &front).write_svg(&dir.join(pareto))?;
    convergence_plot(case, rows).write_svg(&dir.join(convergence))?;
    Ok(())
}

fn pareto_plot(case: &CaseGrid, rows: &[&Row], front: &[&Row]) -> Plot {
    let mut plot = Plot::new(
        &format!("{}: {} against wall time", case.name, case.error),
        "wall time (s)",
        &format!("{} (relative)", case.error),
    )
    .log_log();
    let mut by_axis: BTreeMap<String, Vec<(f64, f64)>> = BTreeMap::new();
    let mut software = Vec::new();
    for r in rows
        .iter()
        .filter(|r| r.get("status").map(String::as_str) == Some("ok"))
    {
        let (Some(w), Some(e)) = (num(r, "wall_seconds"), num(r, "error")) else {
            continue;
        };
        if r.get("device_software").map(String::as_str) == Some("true") {
            software.push((w, e));
        } else {
            by_axis
                .entry(r.get("axis").cloned().unwrap_or_default())
                .or_default()
                .push((w, e));
        }
    }
    for (i, (axis, points)) in by_axis.into_iter().enumerate() {
        plot.series.push(Series {
            label: if axis == "default" {
                "defaults".into()
            } else {
                axis
            },
            rgb: COLOURS[i % COLOURS.len()],
            points,
            style: Style::Points,
        });
    }
    if !software.is_empty() {
        plot.series.push(Series {
            label: "gpu on lavapipe (software; not on the front)".into(),
            rgb: [90, 90, 90],
            points: software,
            style: Style::HollowPoints,
        });
    }
    plot.series.push(Series {
        label: "Pareto front".into(),
        rgb: [0, 0, 0],
        points: front
            .iter()
            .map(|r| (num(r, "wall_seconds").unwrap(), num(r, "error").unwrap()))
            .collect(),
        style: Style::Line,
    });
    for r in front {
        plot.notes.push((
            num(r, "wall_seconds").unwrap(),
            num(r, "error").unwrap(),
            format!("  {}", label(r)),
        ));
    }
    plot
}

fn convergence_plot(case: &CaseGrid, rows: &[&Row]) -> Plot {
    let axis = convergence_axis(case);
    let mut plot = Plot::new(
        &format!(
            "{}: {} against resolution, per {axis}",
            case.name, case.error
        ),
        &case.spacing_label,
        &format!("{} (relative)", case.error),
    )
    .log_log();
    let mut lines: BTreeMap<String, Vec<&Row>> = BTreeMap::new();
    for r in rows.iter().filter(|r| {
        r.get("status").map(String::as_str) == Some("ok")
            && matches!(r.get("axis").map(String::as_str), Some(a) if a == "default" || a == axis)
    }) {
        let name = if r.get("axis").map(String::as_str) == Some("default") {
            format!(
                "{} (defaults)",
                r.get(axis).map(String::as_str).unwrap_or("?")
            )
        } else {
            r.get("variation")
                .cloned()
                .unwrap_or_default()
                .replace("--", "")
        };
        lines.entry(name).or_default().push(r);
    }
    for (i, (name, mut fam)) in lines.into_iter().enumerate() {
        fam.sort_by(|a, b| {
            num(a, "level")
                .unwrap_or(0.0)
                .total_cmp(&num(b, "level").unwrap_or(0.0))
        });
        let p = order(&fam)
            .map(|(p, _)| format!(", order {p:.2}"))
            .unwrap_or_default();
        plot.series.push(Series {
            label: format!("{name}{p}"),
            rgb: COLOURS[i % COLOURS.len()],
            points: fam
                .iter()
                .filter_map(|r| Some((num(r, "spacing")?, num(r, "error")?)))
                .collect(),
            style: Style::LineAndPoints,
        });
    }
    plot
}
