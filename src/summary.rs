//! `summary.json`: the same keys for every example, so other tools read them alike.

use crate::examples::Settings;
use crate::integrators::RunStats;
use crate::{Kernel, Real, Result, Scene};
use serde_json::{json, Map, Value};
use std::path::Path;

/// The common keys of a run's summary, with its resolved `settings`; add case-specific
/// keys, and named errors against references (relative) to `errors`.
pub fn summary<T: Real, const D: usize, K: Kernel>(
    scene: &Scene<T, D, K>,
    stats: &RunStats,
    threads: usize,
    settings: &Settings,
    backend: crate::integrators::Backend,
) -> Map<String, Value> {
    let particles = scene.particles();
    let per_second = |n: u64| {
        if stats.wall_seconds > 0.0 {
            particles as f64 * n as f64 / stats.wall_seconds
        } else {
            0.0
        }
    };
    let mut m = Map::new();
    m.insert("particles".into(), json!(particles));
    m.insert("time_steps".into(), json!(stats.time_steps));
    m.insert("rhs_evaluations".into(), json!(stats.rhs_evaluations));
    m.insert("wall_seconds".into(), json!(stats.wall_seconds));
    m.insert(
        "particle_steps_per_second".into(),
        json!(per_second(stats.time_steps)),
    );
    m.insert(
        "particle_rhs_per_second".into(),
        json!(per_second(stats.rhs_evaluations)),
    );
    m.insert("threads".into(), json!(threads));
    m.insert("precision".into(), json!(T::NAME));
    m.insert("backend".into(), json!(backend.name()));
    if backend == crate::integrators::Backend::Gpu {
        if let Ok(gpu) = crate::gpu::gpu() {
            m.insert("device".into(), json!(gpu.describe()));
            m.insert("device_software".into(), json!(gpu.is_software()));
        }
    } else {
        m.insert("device".into(), json!(cpu_model()));
        m.insert("device_software".into(), json!(false));
    }
    m.insert("terms".into(), json!(scene.terms()));
    m.insert("passes".into(), json!(scene.describe()));
    m.insert("kernel".into(), json!(K::NAME));
    m.insert("smoothing_length".into(), json!(scene.kernel().h.f64()));
    m.insert("integrator".into(), json!(settings.get("integrator")));
    m.insert("settings".into(), json!(settings));
    m.insert("simulated_time".into(), json!(stats.t));
    m.insert("min_dt".into(), json!(stats.min_dt));
    m.insert("max_dt".into(), json!(stats.max_dt));
    m.insert(
        "bytes_per_particle".into(),
        json!(scene.bytes() as f64 / particles.max(1) as f64),
    );
    if let Some(e) = &stats.energy {
        m.insert("energy".into(), energy_summary(e));
    }
    m.insert("errors".into(), json!({}));
    m
}

/// The energy budget in brief: each form at the start and the end, the energy exchanged
/// between forms, and the total's drift, largest rise and largest deviation relative to it
/// (`energy.csv` has the series).
pub fn energy_summary(e: &crate::energy::EnergyLog) -> Value {
    let at = |row: Option<&Vec<f64>>| {
        let mut m = Map::new();
        if let Some(r) = row {
            for (k, name) in e.names.iter().enumerate() {
                m.insert((*name).into(), json!(r[k + 1]));
            }
            m.insert("total".into(), json!(r.last()));
        }
        Value::Object(m)
    };
    json!({
        "initial": at(e.rows.first()),
        "final": at(e.rows.last()),
        "exchanged": e.exchanged(),
        "drift_relative": e.drift(),
        "max_rise_relative": e.max_rise(),
        "max_deviation_relative": e.max_deviation(),
        "samples": e.rows.len(),
        "not_counted": "the work of viscosity, density diffusion and damping, and the DEM contacts' elastic energy",
    })
}

/// The CPU's model name (Linux), or "cpu".
pub fn cpu_model() -> String {
    std::fs::read_to_string("/proc/cpuinfo")
        .ok()
        .and_then(|t| {
            t.lines()
                .find(|l| l.starts_with("model name"))
                .and_then(|l| l.split(':').nth(1))
                .map(|m| m.trim().to_string())
        })
        .unwrap_or_else(|| "cpu".into())
}

pub fn write(path: &Path, summary: &Map<String, Value>) -> Result<()> {
    let text = serde_json::to_string_pretty(summary).expect("a JSON map always serialises");
    crate::vtk::write_atomic(path, format!("{text}\n").as_bytes())
}

/// Writes a CSV file (header plus rows) atomically.
pub fn write_csv(path: &Path, header: &str, rows: &[Vec<f64>]) -> Result<()> {
    let mut s = String::with_capacity(rows.len() * 40 + header.len() + 1);
    s.push_str(header);
    s.push('\n');
    for r in rows {
        let line: Vec<String> = r.iter().map(|v| format!("{v:.9e}")).collect();
        s.push_str(&line.join(","));
        s.push('\n');
    }
    crate::vtk::write_atomic(path, s.as_bytes())
}
