//! A water column on an elastic plate (O'Connor & Rogers 2021): water 2 m high over a plate
//! 1 m long and 0.05 m thick (E = 67.5e9 Pa, nu = 0.3, rho = 2700 kg/m^3) clamped at both
//! ends, under gravity, TLSPH coupled both ways to WCSPH. The plate is damped to rest;
//! writes `deflection.csv` (time, mid-span deflection, analytic), the VTK series,
//! `energy.csv` and `summary.json` with the steady deflection (the mean over the column's
//! last acoustic period) and its error against the clamped-clamped plate's q L^4 / (384 D).
//! `--particles-thick 3,5,9` runs each (in `out/thick_N/`) and plots them in
//! `out/deflection.svg`.

use super::Summary;
use crate::cli::{number, RunArgs};
use crate::plot::{Plot, Series, Style, COLOURS};
use crate::scenes::elastic_plate::{run_elastic_plate, ElasticPlateSetup};
use crate::Named;
use crate::{input, Kernel, Real, Result};
use clap::Parser;
use serde_json::json;
use std::path::Path;

#[derive(Parser, Debug, Clone)]
#[command(
    name = "elastic_plate_2d",
    about = "2D water column on an elastic plate (O'Connor & Rogers 2021, TLSPH + WCSPH)",
    long_about = None,
    args_override_self = true
)]
pub struct Cli {
    /// Particles across the plate's thickness; several (comma-separated) run one after
    /// the other and are plotted together.
    #[arg(long, value_delimiter = ',', default_value = "3")]
    pub particles_thick: Vec<usize>,
    /// The water's particle spacing over the plate's (2: a plate twice as fine as the
    /// water); each system has its own smoothing length, --smoothing-length times its
    /// spacing. It must divide the span and the water height into whole cells.
    #[arg(long, default_value_t = 1.0)]
    pub fluid_spacing_ratio: f64,
    /// Height of the water column (m); 0: the plate alone under its own weight.
    #[arg(long, default_value_t = 2.0)]
    pub water_height: f64,
    /// The plate's velocity damping (1/s) [default: critical for its first dry mode].
    #[arg(long)]
    pub damping: Option<f64>,
    /// Adami's moving-wall term in the plate's pressure extrapolation: on or off.
    #[arg(long, value_parser = crate::cli::named::<bool>(), default_value = "on", action = clap::ArgAction::Set)]
    pub moving_wall: bool,
    /// Without the plate-alone control run (with water, the example also runs the plate
    /// under its own weight alone, which separates the coupling's error from the plate's
    /// own under-resolution).
    #[arg(long)]
    pub no_control: bool,
    /// Simulated time in acoustic periods 4 H / c0 of the column (without water, in the
    /// plate's first periods); --t-end overrides it.
    #[arg(long, default_value_t = 3.0)]
    pub periods: f64,
    #[command(flatten)]
    pub run: RunArgs,
}

entry_points!("elastic_plate_2d");

pub fn run(cli: &Cli) -> Result<Summary> {
    crate::dispatch!(cli.run, WendlandC2, run_with(cli))
}

/// Deflection samples per acoustic period.
const SAMPLES_PER_PERIOD: usize = 100;

/// The plate the flags describe, `thick` particles across its thickness.
pub fn setup(cli: &Cli, thick: usize) -> ElasticPlateSetup {
    let mut setup = ElasticPlateSetup::new(thick);
    setup.water_height = cli.water_height;
    setup.damping = cli.damping;
    setup.moving_wall = cli.moving_wall;
    setup.fluid_spacing_ratio = cli.fluid_spacing_ratio;
    setup.smoothing_factor = cli.run.smoothing_length.unwrap_or(setup.smoothing_factor);
    setup
}

fn run_one<T: Real, K: Kernel>(
    cli: &Cli,
    thick: usize,
    out: &Path,
) -> Result<(Summary, Vec<(f64, f64)>)> {
    let a = &cli.run;
    let setup = setup(cli, thick);
    if !(cli.periods > 0.0 && cli.periods.is_finite()) {
        return input(format!("--periods must be positive, got {}", cli.periods));
    }
    let t_end = a.t_end.unwrap_or(cli.periods * setup.slowest_period());
    let integrator = a.integrator()?;
    let cfl = a.cfl()?;
    let mut settings = a.settings(
        Some((K::NAME, setup.smoothing_factor)),
        integrator,
        Some(cfl),
        t_end,
    );
    settings.insert("particles_thick".into(), thick.to_string());
    settings.insert("water_height".into(), number(setup.water_height));
    settings.insert("damping".into(), number(setup.damping()));
    settings.insert("moving_wall".into(), cli.moving_wall.name().into());
    if setup.fluid_spacing_ratio != 1.0 {
        settings.insert(
            "fluid_spacing_ratio".into(),
            number(setup.fluid_spacing_ratio),
        );
    }
    crate::study::expect("elastic_plate_2d", &settings, a.quiet);
    let opts = a.options(t_end, integrator, cfl, Some((out, t_end / 20.0)));
    let threads = a.threads()?;
    let r = a
        .pool()?
        .install(|| run_elastic_plate::<T, K>(&setup, &opts, SAMPLES_PER_PERIOD))?;
    let control = if setup.water_height > 0.0 && !cli.no_control {
        Some(plate_alone::<T, K>(
            &setup,
            a,
            integrator,
            cfl,
            &out.join("plate_alone"),
        )?)
    } else {
        None
    };
    let exact = setup.exact_deflection();
    let rows: Vec<Vec<f64>> = r.deflection.iter().map(|d| vec![d.0, d.1, exact]).collect();
    crate::summary::write_csv(&out.join("deflection.csv"), "time,deflection,exact", &rows)?;
    let (mean, lo, hi) = r.steady();
    let error = (mean - exact).abs() / exact.abs();
    let mut s = crate::summary::summary(&r.plate.scene, &r.stats, threads, &settings, opts.backend);
    s.insert("particles_thick".into(), json!(thick));
    s.insert("particle_spacing".into(), json!(setup.spacing()));
    s.insert(
        "fluid_particle_spacing".into(),
        json!(setup.fluid_spacing()),
    );
    s.insert("damping".into(), json!(setup.damping()));
    s.insert("moving_wall".into(), json!(setup.moving_wall));
    s.insert(
        "deflection".into(),
        json!({
            "steady": mean,
            "window_min": lo,
            "window_max": hi,
            "window_seconds": setup.slowest_period(),
            "exact": exact,
        }),
    );
    let mut errors = json!({ "deflection": error, "deflection_swing": (hi - lo) / exact.abs() });
    if let Some((alone, exact_alone)) = control {
        // What the water adds to the plate's own weight, against what it should: the
        // plate's under-resolution cancels, the coupling's error is left.
        let load = (mean / alone) / (exact / exact_alone) - 1.0;
        errors["load_carried"] = json!(load.abs());
        s.insert(
            "plate_alone".into(),
            json!({ "steady": alone, "exact": exact_alone }),
        );
        eprintln!(
            "the plate alone: {:.4} mm (analytic {:.4} mm); the water's load on the plate {:.2} % off",
            alone * 1e3,
            exact_alone * 1e3,
            load * 100.0
        );
    }
    s.insert("errors".into(), errors);
    crate::summary::write(&out.join("summary.json"), &s)?;
    eprintln!(
        "{thick} thick: mid-span deflection {:.4} mm (between {:.4} and {:.4} over the last {:.3} s), \
         analytic {:.4} mm: {:.2} % off",
        mean * 1e3,
        lo * 1e3,
        hi * 1e3,
        setup.slowest_period(),
        exact * 1e3,
        error * 100.0
    );
    super::report_speed(&s, out);
    Ok((s, r.deflection.clone()))
}

fn run_with<T: Real, K: Kernel>(cli: &Cli) -> Result<Summary> {
    let out = cli.run.out_or("elastic_plate_2d");
    if let [n] = cli.particles_thick[..] {
        return Ok(run_one::<T, K>(cli, n, &out)?.0);
    }
    let exact = ElasticPlateSetup {
        water_height: cli.water_height,
        ..ElasticPlateSetup::new(3)
    }
    .exact_deflection();
    let mut plot = Plot::new(
        "Water column on an elastic plate: mid-span deflection",
        "time (s)",
        "deflection (m)",
    );
    let mut last = None;
    let mut t_max: f64 = 0.0;
    for (i, &n) in cli.particles_thick.iter().enumerate() {
        let (s, curve) = run_one::<T, K>(cli, n, &out.join(format!("thick_{n}")))?;
        t_max = t_max.max(curve.last().map(|c| c.0).unwrap_or(0.0));
        plot.series.push(Series {
            label: format!("TLSPH, {n} thick"),
            rgb: COLOURS[(i + 1) % COLOURS.len()],
            points: curve,
            style: Style::Line,
        });
        last = Some(s);
    }
    plot.series.push(Series {
        label: "clamped plate, q L^4 / (384 D)".into(),
        rgb: [0, 0, 0],
        points: vec![(0.0, exact), (t_max, exact)],
        style: Style::Dashed,
    });
    let svg = out.join("deflection.svg");
    plot.write_svg(&svg)?;
    eprintln!("plot in {}", svg.display());
    Ok(last.expect("at least one resolution"))
}

/// The plate alone under its own weight, damped to rest over 10 of its periods: its steady
/// mid-span deflection and the analytic one.
fn plate_alone<T: Real, K: Kernel>(
    wet: &ElasticPlateSetup,
    a: &RunArgs,
    integrator: crate::integrators::Integrator,
    cfl: f64,
    out: &Path,
) -> Result<(f64, f64)> {
    let dry = ElasticPlateSetup {
        water_height: 0.0,
        ..wet.clone()
    };
    let mut opts = a.options(
        10.0 * dry.slowest_period(),
        integrator,
        cfl,
        Some((out, 0.0)),
    );
    opts.quiet = true;
    let r = a
        .pool()?
        .install(|| run_elastic_plate::<T, K>(&dry, &opts, SAMPLES_PER_PERIOD))?;
    Ok((r.steady().0, dry.exact_deflection()))
}
