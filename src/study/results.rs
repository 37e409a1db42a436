//! `results.csv`: one row per run, every setting, every error and what the run cost. Rows
//! are read back to resume a study (a run whose key is there is not run again) and to
//! answer "what should I run?".

use super::grid::RunSpec;
use crate::examples::Summary;
use crate::Result;
use serde_json::Value;
use std::collections::{BTreeMap, BTreeSet};
use std::path::Path;

/// One run's row: column -> text (empty where a column does not apply).
pub type Row = BTreeMap<String, String>;

/// The summary keys a row copies as they are: what the run cost and where it ran.
const FROM_SUMMARY: &[&str] = &[
    "wall_seconds",
    "particles",
    "time_steps",
    "rhs_evaluations",
    "particle_steps_per_second",
    "particle_rhs_per_second",
    "bytes_per_particle",
    "threads",
    "backend",
    "device",
    "device_software",
];

/// The columns that come first, in this order: the run and its headline error,
/// `FROM_SUMMARY`, then the rest of the run's own; settings and errors (`error_<name>`)
/// follow, sorted.
pub fn leading_columns() -> Vec<&'static str> {
    [
        "case",
        "example",
        "axis",
        "variation",
        "level",
        "status",
        "error",
    ]
    .into_iter()
    .chain(FROM_SUMMARY.iter().copied())
    .chain([
        "spacing",
        "other_load",
        "finished_at",
        "key",
        "command",
        "settings",
    ])
    .collect()
}

/// Settings as one text (`k=v` in the order given, key order for a `Settings` map):
/// what a run and an example's own settings are matched by.
pub fn settings_text<'a>(pairs: impl IntoIterator<Item = (&'a str, &'a str)>) -> String {
    pairs
        .into_iter()
        .map(|(k, v)| format!("{k}={v}"))
        .collect::<Vec<_>>()
        .join(" ")
}

fn text(v: &Value) -> String {
    match v {
        Value::String(s) => s.clone(),
        Value::Null => String::new(),
        other => other.to_string(),
    }
}

/// The row of a finished run: its spec, the summary's costs, settings and errors.
pub fn row_of(
    spec: &RunSpec,
    headline: &str,
    spacing_key: &str,
    summary: &Summary,
    other_load: f64,
) -> Row {
    let mut r = spec_row(spec);
    r.insert("status".into(), "ok".into());
    for &k in FROM_SUMMARY {
        r.insert(k.into(), summary.get(k).map(text).unwrap_or_default());
    }
    r.insert(
        "spacing".into(),
        summary.get(spacing_key).map(text).unwrap_or_default(),
    );
    let settings: Vec<(&str, String)> = summary
        .get("settings")
        .and_then(Value::as_object)
        .map(|m| m.iter().map(|(k, v)| (k.as_str(), text(v))).collect())
        .unwrap_or_default();
    r.insert(
        "settings".into(),
        settings_text(settings.iter().map(|(k, v)| (*k, v.as_str()))),
    );
    for (k, v) in settings {
        r.insert(k.into(), v);
    }
    if let Some(e) = summary.get("errors").and_then(Value::as_object) {
        for (k, v) in e {
            r.insert(format!("error_{k}"), text(v));
        }
        r.insert(
            "error".into(),
            e.get(headline).map(text).unwrap_or_default(),
        );
    }
    r.insert("other_load".into(), format!("{other_load:.3}"));
    r
}

/// The row of a run that failed: its spec and the message.
pub fn failed_row(spec: &RunSpec, message: &str, wall: f64) -> Row {
    let mut r = spec_row(spec);
    let one_line = message.replace(['\n', '\r'], " ");
    r.insert("status".into(), format!("failed: {one_line}"));
    r.insert("wall_seconds".into(), format!("{wall:.3}"));
    r
}

fn spec_row(spec: &RunSpec) -> Row {
    let mut r = Row::new();
    r.insert("case".into(), spec.case.clone());
    r.insert("example".into(), spec.example.clone());
    r.insert("axis".into(), spec.axis.clone());
    r.insert("variation".into(), spec.variation.clone());
    r.insert("level".into(), crate::cli::number(spec.level));
    r.insert("key".into(), spec.key());
    r.insert(
        "command".into(),
        format!(
            "cargo run --release --example {} -- {}",
            spec.example,
            spec.flags.join(" ")
        ),
    );
    r.insert("finished_at".into(), now());
    r
}

/// Seconds since the Unix epoch (the row's time; enough to order runs and spot overlap).
fn now() -> String {
    std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .map(|d| d.as_secs().to_string())
        .unwrap_or_default()
}

/// Reads `results.csv` (no file: no rows).
pub fn read(path: &Path) -> Result<Vec<Row>> {
    if !path.exists() {
        return Ok(Vec::new());
    }
    let bad = |e: csv::Error| crate::Error::Input(format!("{}: {e}", path.display()));
    let mut reader = csv::Reader::from_path(path).map_err(bad)?;
    parse(&mut reader).map_err(bad)
}

/// Reads rows from CSV text (the shipped study, compiled in).
pub fn read_text(text: &str) -> Result<Vec<Row>> {
    let mut reader = csv::Reader::from_reader(text.as_bytes());
    parse(&mut reader).map_err(|e| crate::Error::Input(format!("results: {e}")))
}

fn parse<R: std::io::Read>(
    reader: &mut csv::Reader<R>,
) -> std::result::Result<Vec<Row>, csv::Error> {
    let headers = reader.headers()?.clone();
    reader
        .records()
        .map(|rec| {
            let rec = rec?;
            Ok(headers
                .iter()
                .zip(rec.iter())
                .filter(|(_, v)| !v.is_empty())
                .map(|(h, v)| (h.to_string(), v.to_string()))
                .collect())
        })
        .collect()
}

/// Writes every row under one header (the leading columns, then the rest sorted),
/// through a temporary file and a rename.
pub fn write(path: &Path, rows: &[Row]) -> Result<()> {
    let leading = leading_columns();
    let rest: BTreeSet<&String> = rows
        .iter()
        .flat_map(|r| r.keys())
        .filter(|k| !leading.contains(&k.as_str()))
        .collect();
    let header: Vec<String> = leading
        .iter()
        .map(|s| s.to_string())
        .chain(rest.into_iter().cloned())
        .collect();
    let mut w = csv::Writer::from_writer(Vec::new());
    let io = |e: csv::Error| crate::Error::Input(format!("{}: {e}", path.display()));
    w.write_record(&header).map_err(io)?;
    for r in rows {
        w.write_record(
            header
                .iter()
                .map(|h| r.get(h).map(String::as_str).unwrap_or("")),
        )
        .map_err(io)?;
    }
    let bytes = w
        .into_inner()
        .map_err(|e| crate::Error::Input(format!("{}: {e}", path.display())))?;
    crate::vtk::write_atomic(path, &bytes)
}

/// A number of a row's column (None when absent or not a number).
pub fn num(r: &Row, column: &str) -> Option<f64> {
    r.get(column).and_then(|v| v.parse().ok())
}

/// A finished run whose timing counts: status ok, a finite headline error, and not on a
/// software GPU (lavapipe's times say nothing of a GPU's, so they are never mixed in).
pub fn counts(r: &Row) -> bool {
    r.get("status").map(String::as_str) == Some("ok")
        && num(r, "error").is_some_and(f64::is_finite)
        && num(r, "wall_seconds").is_some_and(|w| w > 0.0)
        && r.get("device_software").map(String::as_str) != Some("true")
}
