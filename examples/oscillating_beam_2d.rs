//! Turek & Hron's CSM3 benchmark: an elastic beam (0.35 x 0.02 m, rho = 1000, E = 1.4e6,
//! nu = 0.4) clamped in a cylinder of radius 0.05 m oscillates under gravity 2 m/s^2
//! (TLSPH). Writes `tip_displacement.csv` (time,ux,uy), the VTK series (`beam.pvd`) and
//! `summary.json` with the amplitude and period of uy and their errors against the
//! finite-element reference over the simulated time. `--plot 3,5,9` runs those resolutions
//! (each in `out/across_N/`) and draws their tip curves against the reference in
//! `out/tip_uy.png`.

use clap::Parser;
use serde_json::json;
use sph::cli::RunArgs;
use sph::plot::{Plot, Series};
use sph::scenes::beam::{compare_with_reference, run_beam, turek_hron_reference, BeamSetup};
use sph::scenes::cases::RunOptions;
use sph::{input, Kernel, Real};
use std::path::Path;

#[derive(Parser, Debug)]
#[command(about = "2D oscillating beam (Turek & Hron CSM3, TLSPH)", long_about = None)]
struct Cli {
    /// Particles across the beam's thickness (3, 5, 9, 17 are the interesting ones).
    #[arg(long, default_value_t = 5)]
    particles_across: usize,
    /// Run these resolutions (comma-separated particles across) and plot their tip uy
    /// against the reference in `tip_uy.png`.
    #[arg(long, value_delimiter = ',')]
    plot: Vec<usize>,
    /// Hourglass penalty coefficient (Ganzenmueller 2015; 0 = none).
    #[arg(long, default_value_t = 0.0)]
    hourglass: f64,
    #[command(flatten)]
    run: RunArgs,
}

/// One resolution: runs it, writes its files into `out`, returns the tip curve.
fn run_one<T: Real, K: Kernel>(
    cli: &Cli,
    across: usize,
    out: &Path,
) -> sph::Result<Vec<(f64, f64)>> {
    let a = &cli.run;
    let mut setup = BeamSetup::new(across);
    setup.hourglass = cli.hourglass;
    setup.smoothing_factor = a.smoothing_length.unwrap_or(setup.smoothing_factor);
    let t_end = a.t_end.unwrap_or(10.0);
    let integrator = a.integrator_or("dp54")?;
    let opts = RunOptions {
        t_end,
        integrator,
        cfl: a.cfl_for(integrator)?,
        vtk: Some((
            out.to_path_buf(),
            a.output_interval.unwrap_or(t_end / 100.0),
        )),
        quiet: a.quiet,
        backend: a.backend(),
    };
    let threads = a.threads()?;
    let r = a.pool()?.install(|| run_beam::<T, K>(&setup, &opts))?;
    let rows: Vec<Vec<f64>> = r.tip.iter().map(|t| vec![t.0, t.1, t.2]).collect();
    sph::summary::write_csv(&out.join("tip_displacement.csv"), "time,ux,uy", &rows)?;
    let mut s = sph::summary::summary(
        &r.beam.scene,
        &r.stats,
        threads,
        integrator.name(),
        opts.backend,
    );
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
    sph::summary::write(&out.join("summary.json"), &s)?;
    eprintln!(
        "{} particles, {} steps, {:.1} s wall; output in {}",
        r.beam.scene.particles(),
        r.stats.time_steps,
        r.stats.wall_seconds,
        out.display()
    );
    Ok(r.tip.iter().map(|t| (t.0, t.2)).collect())
}

fn run<T: Real, K: Kernel>(cli: &Cli) -> sph::Result<()> {
    let out = cli.run.out_or("oscillating_beam_2d");
    if cli.plot.is_empty() {
        run_one::<T, K>(cli, cli.particles_across, &out)?;
        return Ok(());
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
        dashed: true,
    });
    let colours = [
        [214, 39, 40],
        [31, 119, 180],
        [44, 160, 44],
        [148, 103, 189],
        [255, 127, 14],
    ];
    for (i, &n) in cli.plot.iter().enumerate() {
        let curve = run_one::<T, K>(cli, n, &out.join(format!("across_{n}")))?;
        plot.series.push(Series {
            label: format!("TLSPH, {n} across"),
            rgb: colours[i % colours.len()],
            points: curve,
            dashed: false,
        });
    }
    let png = out.join("tip_uy.png");
    std::fs::create_dir_all(&out)
        .and_then(|_| plot.write_png(&png))
        .map_err(|e| sph::Error::Input(format!("cannot write {}: {e}", png.display())))?;
    eprintln!("plot in {}", png.display());
    Ok(())
}

fn main() {
    let cli = Cli::parse();
    sph::cli::exit_on_error(sph::dispatch!(cli.run, WendlandC2, run(&cli)));
}
