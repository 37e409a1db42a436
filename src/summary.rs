//! `summary.json`: the same keys for every example, so other tools read them alike.

use crate::examples::Settings;
use crate::integrators::RunStats;
use crate::{Kernel, Real, Result, Scene};
use serde::Serialize;
use serde_json::{Map, Value};
use std::collections::BTreeMap;
use std::path::Path;

/// The keys every example's `summary.json` has (`summary` fills them; the examples add
/// their own beside them, and their errors against references under `errors`).
#[derive(Serialize)]
pub struct RunSummary<'a> {
    pub particles: usize,
    pub time_steps: u64,
    pub rhs_evaluations: u64,
    pub wall_seconds: f64,
    pub particle_steps_per_second: f64,
    pub particle_rhs_per_second: f64,
    pub threads: usize,
    pub precision: &'static str,
    pub backend: &'static str,
    /// The CPU's model, or the GPU adapter's name (absent where no adapter answers).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub device: Option<String>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub device_software: Option<bool>,
    pub terms: Vec<&'static str>,
    pub passes: Vec<String>,
    pub kernel: &'static str,
    pub smoothing_length: f64,
    /// Per system, where the systems' smoothing lengths differ (`Scene::set_smoothing_length`).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub smoothing_lengths: Option<std::collections::BTreeMap<String, f64>>,
    /// Per system, where the systems' kernels differ (`Scene::set_kernel`).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub kernels: Option<std::collections::BTreeMap<String, &'static str>>,
    pub integrator: Option<&'a String>,
    pub settings: &'a Settings,
    pub simulated_time: f64,
    pub min_dt: f64,
    pub max_dt: f64,
    pub bytes_per_particle: f64,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub energy: Option<EnergySummary>,
    /// Relative errors against references, by name (the examples fill it).
    pub errors: Map<String, Value>,
}

/// The energy budget in brief: each form at the start and the end, the energy exchanged
/// between forms, and the total's drift, largest rise and largest deviation relative to it
/// (`energy.csv` has the series).
#[derive(Serialize)]
pub struct EnergySummary {
    pub initial: BTreeMap<String, f64>,
    #[serde(rename = "final")]
    pub last: BTreeMap<String, f64>,
    pub exchanged: f64,
    pub drift_relative: f64,
    pub max_rise_relative: f64,
    pub max_deviation_relative: f64,
    pub samples: usize,
    pub not_counted: &'static str,
}

/// The common keys of a run's summary, with its resolved `settings`, as a map the example
/// adds its own keys to.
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
    let (device, device_software) = if backend == crate::integrators::Backend::Gpu {
        match crate::gpu::gpu() {
            Ok(gpu) => (Some(gpu.describe()), Some(gpu.is_software())),
            Err(_) => (None, None),
        }
    } else {
        (Some(cpu_model()), Some(false))
    };
    let s = RunSummary {
        particles,
        time_steps: stats.time_steps,
        rhs_evaluations: stats.rhs_evaluations,
        wall_seconds: stats.wall_seconds,
        particle_steps_per_second: per_second(stats.time_steps),
        particle_rhs_per_second: per_second(stats.rhs_evaluations),
        threads,
        precision: T::NAME,
        backend: backend.name(),
        device,
        device_software,
        terms: scene.terms(),
        passes: scene.describe(),
        kernel: K::NAME,
        smoothing_length: scene.kernel().h.f64(),
        smoothing_lengths: {
            let h: std::collections::BTreeMap<String, f64> = (0..scene.system_count())
                .map(|i| (scene.name(i).to_string(), scene.smoothing_length(i)))
                .collect();
            let default = scene.kernel().h.f64();
            h.values().any(|&v| v != default).then_some(h)
        },
        kernels: {
            let k: std::collections::BTreeMap<String, &'static str> = (0..scene.system_count())
                .map(|i| (scene.name(i).to_string(), scene.kernel_of(i).name))
                .collect();
            k.values().any(|&n| n != K::NAME).then_some(k)
        },
        integrator: settings.get("integrator"),
        settings,
        simulated_time: stats.t,
        min_dt: stats.min_dt,
        max_dt: stats.max_dt,
        bytes_per_particle: scene.bytes() as f64 / particles.max(1) as f64,
        energy: stats.energy.as_ref().map(energy_summary),
        errors: Map::new(),
    };
    match serde_json::to_value(s) {
        Ok(Value::Object(m)) => m,
        _ => unreachable!("a struct serialises to a JSON object"),
    }
}

pub fn energy_summary(e: &crate::energy::EnergyLog) -> EnergySummary {
    let at = |row: Option<&Vec<f64>>| {
        let mut m = BTreeMap::new();
        if let Some(r) = row {
            for (k, name) in e.names.iter().enumerate() {
                m.insert((*name).to_string(), r[k + 1]);
            }
            if let Some(&total) = r.last() {
                m.insert("total".into(), total);
            }
        }
        m
    };
    EnergySummary {
        initial: at(e.rows.first()),
        last: at(e.rows.last()),
        exchanged: e.exchanged(),
        drift_relative: e.drift(),
        max_rise_relative: e.max_rise(),
        max_deviation_relative: e.max_deviation(),
        samples: e.rows.len(),
        not_counted: "the work of viscosity, density diffusion and damping, and the DEM contacts' elastic energy",
    }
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

/// Writes a CSV file (header plus rows) atomically, each number in the fewest digits that
/// read back to it (`sph::probes::write_table`).
pub fn write_csv(path: &Path, header: &str, rows: &[Vec<f64>]) -> Result<()> {
    crate::probes::write_table(path, &[header.to_string()], rows)
}
