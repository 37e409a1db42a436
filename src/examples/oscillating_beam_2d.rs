//! Turek & Hron's CSM3 benchmark: an elastic beam (0.35 x 0.02 m, rho = 1000, E = 1.4e6,
//! nu = 0.4) clamped in a cylinder of radius 0.05 m oscillates under gravity 2 m/s^2
//! (TLSPH). Writes `tip_displacement.csv` (time,ux,uy), the VTK series (`beam.pvd`) and
//! `summary.json` with the amplitude and period of uy and their errors against the
//! finite-element reference over the simulated time. `--plot 3,5,9` runs those resolutions
//! (each in `out/across_N/`) and draws their tip curves against the reference in
//! `out/tip_uy.svg`.

use super::Summary;
use crate::cli::RunArgs;
use crate::plot::{Plot, Series, Style, COLOURS};
use crate::scenes::beam::{compare_with_reference, run_beam, turek_hron_reference, BeamSetup};
use crate::{input, Kernel, Real, Result};
use clap::Parser;
use serde_json::json;
use std::path::Path;

#[derive(Parser, Debug, Clone)]
#[command(
    name = "oscillating_beam_2d",
    about = "2D oscillating beam (Turek & Hron CSM3, TLSPH)",
    long_about = None,
    args_override_self = true
)]
pub struct Cli {
    /// Particles across the beam's thickness (3, 5, 9, 17 are the interesting ones).
    #[arg(long, default_value_t = 5)]
    pub particles_across: usize,
    /// Run these resolutions (comma-separated particles across) and plot their tip uy
    /// against the reference in `tip_uy.svg`.
    #[arg(long, value_delimiter = ',')]
    pub plot: Vec<usize>,
    /// Hourglass penalty coefficient (Ganzenmueller 2015; 0 = none).
    #[arg(long, default_value_t = 0.0)]
    pub hourglass: f64,
    #[command(flatten)]
    pub run: RunArgs,
}

entry_points!("oscillating_beam_2d");

/// Runs one resolution, or with `--plot` several (the summary is then the last one's).
pub fn run(cli: &Cli) -> Result<Summary> {
    crate::dispatch!(cli.run, WendlandC2, run_with(cli))
}

/// One resolution: runs it, writes its files into `out`, returns its summary and tip curve.
fn run_one<T: Real, K: Kernel>(
    cli: &Cli,
    across: usize,
    out: &Path,
) -> Result<(Summary, Vec<(f64, f64)>)> {
    let a = &cli.run;
    let mut setup = BeamSetup::new(across);
    setup.hourglass = cli.hourglass;
    setup.smoothing_factor = a.smoothing_length.unwrap_or(setup.smoothing_factor);
    let t_end = a.t_end.unwrap_or(10.0);
    // Carpenter-Kennedy 2N54 by default: the accuracy-cost study measured the same tip
    // amplitude as dp54 (3.64 % off at 5 across) in a third of the time.
    let integrator = a.integrator()?;
    let cfl = a.cfl_for(integrator)?;
    let mut settings = a.settings(
        Some((K::NAME, setup.smoothing_factor)),
        integrator,
        Some(cfl),
        t_end,
    );
    settings.insert("particles_across".into(), across.to_string());
    settings.insert("hourglass".into(), crate::cli::number(setup.hourglass));
    crate::study::expect("oscillating_beam_2d", &settings, a.quiet);
    let opts = a.options(t_end, integrator, cfl, Some((out, t_end / 100.0)));
    let threads = a.threads()?;
    let r = a.pool()?.install(|| run_beam::<T, K>(&setup, &opts))?;
    let rows: Vec<Vec<f64>> = r.tip.iter().map(|t| vec![t.0, t.1, t.2]).collect();
    crate::summary::write_csv(&out.join("tip_displacement.csv"), "time,ux,uy", &rows)?;
    let mut s = crate::summary::summary(&r.beam.scene, &r.stats, threads, &settings, opts.backend);
    s.insert("particles_across".into(), json!(across));
    s.insert("particle_spacing".into(), json!(setup.spacing()));
    s.insert("hourglass".into(), json!(setup.hourglass));
    s.insert("max_displacement".into(), json!(r.beam.max_displacement()));
    match compare_with_reference(&r.tip) {
        Some((ours, theirs, rms)) => {
            let rel = |a: f64, b: f64| (a - b).abs() / b.abs();
            s.insert(
                "uy".into(),
                json!({ "mean": ours.mean, "amplitude": ours.amplitude, "period": ours.period }),
            );
            s.insert(
                "reference_uy".into(),
                json!({ "mean": theirs.mean, "amplitude": theirs.amplitude, "period": theirs.period }),
            );
            s.insert(
                "errors".into(),
                json!({
                    "uy_amplitude": rel(ours.amplitude, theirs.amplitude),
                    "uy_period": rel(ours.period, theirs.period),
                    "uy_rms_over_amplitude": rms / theirs.amplitude,
                }),
            );
            eprintln!(
                "{across} across: uy = {:.2} +- {:.2} mm, period {:.4} s (reference {:.2} +- {:.2} mm, {:.4} s): \
                 amplitude {:.2} % off, period {:.2} % off",
                ours.mean * 1e3,
                ours.amplitude * 1e3,
                ours.period,
                theirs.mean * 1e3,
                theirs.amplitude * 1e3,
                theirs.period,
                rel(ours.amplitude, theirs.amplitude) * 100.0,
                rel(ours.period, theirs.period) * 100.0
            );
        }
        None => eprintln!(
            "{across} across: no full oscillation within {t_end} s, so no amplitude or period"
        ),
    }
    crate::summary::write(&out.join("summary.json"), &s)?;
    eprintln!(
        "{} particles, {} steps, {:.1} s wall; output in {}",
        r.beam.scene.particles(),
        r.stats.time_steps,
        r.stats.wall_seconds,
        out.display()
    );
    Ok((s, r.tip.iter().map(|t| (t.0, t.2)).collect()))
}

fn run_with<T: Real, K: Kernel>(cli: &Cli) -> Result<Summary> {
    let out = cli.run.out_or("oscillating_beam_2d");
    if cli.plot.is_empty() {
        return Ok(run_one::<T, K>(cli, cli.particles_across, &out)?.0);
    }
    if let Some(bad) = cli.plot.iter().find(|&&n| n < 2) {
        return input(format!(
            "--plot needs at least 2 particles across, got {bad}"
        ));
    }
    let t_end = cli.run.t_end.unwrap_or(10.0);
    let mut plot = Plot::new(
        "Turek and Hron CSM3: tip displacement uy",
        "time (s)",
        "uy (m)",
    );
    plot.series.push(Series {
        label: "Turek and Hron (FEM)".into(),
        rgb: [0, 0, 0],
        points: turek_hron_reference()
            .into_iter()
            .filter(|r| r.0 <= t_end + 1e-9)
            .map(|r| (r.0, r.2))
            .collect(),
        style: Style::Dashed,
    });
    let mut last = None;
    for (i, &n) in cli.plot.iter().enumerate() {
        let (s, curve) = run_one::<T, K>(cli, n, &out.join(format!("across_{n}")))?;
        plot.series.push(Series {
            label: format!("TLSPH, {n} across"),
            rgb: COLOURS[(i + 1) % COLOURS.len()],
            points: curve,
            style: Style::Line,
        });
        last = Some(s);
    }
    let svg = out.join("tip_uy.svg");
    plot.write_svg(&svg)?;
    eprintln!("plot in {}", svg.display());
    Ok(last.expect("--plot names at least one resolution"))
}
