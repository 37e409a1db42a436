//! The oscillating plate of Gray, Monaghan & Swift (2001): a cantilever plate (L = 0.2 m,
//! H = 0.02 m, E = 2e6 Pa, rho = 1000 kg/m^3, nu = 0.3975) clamped over 0.06 m, started
//! with its first bending mode as a transverse velocity of tip speed V_f c (c the bulk
//! sound speed), oscillates freely (TLSPH). Writes `tip_displacement.csv` (time, uy,
//! non-affine residual), the VTK series (`plate.pvd`), `energy.csv` and `summary.json`
//! with the period and amplitude of the tip and their errors against thin-plate theory,
//! and the non-affine residual (hourglass modes) over the first and the last period.
//! `--velocity-factor 0.01,0.05,0.1` runs each (in `out/vf_V/`) and plots their tip
//! curves, scaled by theory's amplitude and period, in `out/tip_uy.svg`.

use super::Summary;
use crate::cli::{number, RunArgs};
use crate::plot::{Plot, Series, Style, COLOURS};
use crate::scenes::plate::{run_plate, PlateSetup};
use crate::{input, Kernel, Real, Result};
use clap::Parser;
use serde_json::json;
use std::path::Path;

#[derive(Parser, Debug, Clone)]
#[command(
    name = "oscillating_plate_2d",
    about = "2D oscillating plate (Gray, Monaghan & Swift 2001, TLSPH)",
    long_about = None,
    args_override_self = true
)]
pub struct Cli {
    /// Particles across the plate's thickness, surface to surface.
    #[arg(long, default_value_t = 7)]
    pub particles_across: usize,
    /// V_f, the tip's initial speed over the bulk sound speed; several (comma-separated)
    /// run one after the other and are plotted together.
    #[arg(long, value_delimiter = ',', default_value = "0.05")]
    pub velocity_factor: Vec<f64>,
    /// Hourglass penalty coefficient (Ganzenmueller 2015; 0 = none).
    #[arg(long, default_value_t = 0.0)]
    pub hourglass: f64,
    /// Particles at cell centres (spacing H / n: the plate exactly H thick), instead of
    /// on its surfaces (spacing H / (n - 1), Gray et al.'s layout).
    #[arg(long)]
    pub cell_centred: bool,
    /// Simulated time in periods of thin-plate theory (--t-end, in seconds, overrides it).
    #[arg(long, default_value_t = 10.0)]
    pub periods: f64,
    #[command(flatten)]
    pub run: RunArgs,
}

entry_points!("oscillating_plate_2d");

pub fn run(cli: &Cli) -> Result<Summary> {
    crate::dispatch!(cli.run, WendlandC2, run_with(cli))
}

/// Tip samples per theoretical period.
const SAMPLES_PER_PERIOD: usize = 50;

fn run_one<T: Real, K: Kernel>(
    cli: &Cli,
    velocity_factor: f64,
    out: &Path,
) -> Result<(Summary, Vec<(f64, f64)>)> {
    let a = &cli.run;
    let mut setup = PlateSetup::new(cli.particles_across, velocity_factor);
    setup.hourglass = cli.hourglass;
    setup.cell_centred = cli.cell_centred;
    setup.smoothing_factor = a.smoothing_length.unwrap_or(setup.smoothing_factor);
    let (period, amplitude) = setup.theory();
    if !(cli.periods > 0.0 && cli.periods.is_finite()) {
        return input(format!("--periods must be positive, got {}", cli.periods));
    }
    let t_end = a.t_end.unwrap_or(cli.periods * period);
    let integrator = a.integrator()?;
    let cfl = a.cfl_for(integrator)?;
    let mut settings = a.settings(
        Some((K::NAME, setup.smoothing_factor)),
        integrator,
        Some(cfl),
        t_end,
    );
    settings.insert(
        "particles_across".into(),
        setup.particles_across.to_string(),
    );
    settings.insert("velocity_factor".into(), number(velocity_factor));
    settings.insert("hourglass".into(), number(setup.hourglass));
    if setup.cell_centred {
        settings.insert("layout".into(), "cell-centred".into());
    }
    crate::study::expect("oscillating_plate_2d", &settings, a.quiet);
    let opts = a.options(t_end, integrator, cfl, Some((out, period / 10.0)));
    let threads = a.threads()?;
    let r = a
        .pool()?
        .install(|| run_plate::<T, K>(&setup, &opts, SAMPLES_PER_PERIOD))?;
    let rows: Vec<Vec<f64>> = r.samples.iter().map(|s| vec![s.0, s.1, s.2]).collect();
    crate::summary::write_csv(
        &out.join("tip_displacement.csv"),
        "time,uy,non_affine_residual",
        &rows,
    )?;
    let mut s = crate::summary::summary(&r.plate.scene, &r.stats, threads, &settings, opts.backend);
    s.insert("particles_across".into(), json!(setup.particles_across));
    s.insert("particle_spacing".into(), json!(setup.spacing()));
    s.insert("velocity_factor".into(), json!(velocity_factor));
    s.insert("hourglass".into(), json!(setup.hourglass));
    s.insert(
        "theory".into(),
        json!({ "period": period, "amplitude": amplitude }),
    );
    let (first, last) = r.residual_first_and_last();
    s.insert(
        "non_affine_residual".into(),
        json!({ "first_period": first, "last_period": last, "growth": last / first }),
    );
    let rel = |a: f64, b: f64| (a - b).abs() / b.abs();
    match r.oscillation() {
        Some(o) => {
            s.insert(
                "tip_uy".into(),
                json!({ "mean": o.mean, "amplitude": o.amplitude, "period": o.period }),
            );
            s.insert(
                "errors".into(),
                json!({
                    "period": rel(o.period, period),
                    "amplitude": rel(o.amplitude, amplitude),
                }),
            );
            eprintln!(
                "V_f = {velocity_factor}: tip uy {:.2} +- {:.2} mm, period {:.4} s (thin-plate theory \
                 +- {:.2} mm, {:.4} s): period {:.2} % off, amplitude {:.2} % off; non-affine residual \
                 {:.2e} in the first period, {:.2e} in the last",
                o.mean * 1e3,
                o.amplitude * 1e3,
                o.period,
                amplitude * 1e3,
                period,
                rel(o.period, period) * 100.0,
                rel(o.amplitude, amplitude) * 100.0,
                first,
                last
            );
        }
        None => eprintln!(
            "V_f = {velocity_factor}: no full oscillation within {t_end} s, so no period or amplitude"
        ),
    }
    crate::summary::write(&out.join("summary.json"), &s)?;
    super::report_speed(&s, out);
    let scaled = r
        .samples
        .iter()
        .map(|p| (p.0 / period, p.1 / amplitude))
        .collect();
    Ok((s, scaled))
}

fn run_with<T: Real, K: Kernel>(cli: &Cli) -> Result<Summary> {
    let out = cli.run.out_or("oscillating_plate_2d");
    if let Some(bad) = cli
        .velocity_factor
        .iter()
        .find(|v| !(**v > 0.0 && v.is_finite()))
    {
        return input(format!("--velocity-factor must be positive, got {bad}"));
    }
    if let [vf] = cli.velocity_factor[..] {
        return Ok(run_one::<T, K>(cli, vf, &out)?.0);
    }
    let mut plot = Plot::new(
        "Oscillating plate: tip uy over thin-plate theory's amplitude",
        "t / theory's period",
        "uy / theory's amplitude",
    );
    let mut last = None;
    for (i, &vf) in cli.velocity_factor.iter().enumerate() {
        let (s, curve) = run_one::<T, K>(cli, vf, &out.join(format!("vf_{vf}")))?;
        plot.series.push(Series {
            label: format!("V_f = {vf}"),
            rgb: COLOURS[i % COLOURS.len()],
            points: curve,
            style: Style::Line,
        });
        last = Some(s);
    }
    let svg = out.join("tip_uy.svg");
    plot.write_svg(&svg)?;
    eprintln!("plot in {}", svg.display());
    Ok(last.expect("at least one velocity factor"))
}
