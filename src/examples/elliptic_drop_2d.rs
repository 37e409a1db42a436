//! Monaghan's (1994) elliptic drop: a unit circle of water, no gravity, started with
//! u = -100 x, v = 100 y, stretches into an ellipse (WCSPH, Tait gamma = 7, c0 = 1400 m/s).
//! Writes `semi_axes.csv` (time, major, minor, and the incompressible solution's), the VTK
//! series (`fluid.pvd`), `energy.csv` and `summary.json` with the semi-major axis' error
//! against the solution at the end and the smallest pair distance (tensile clumping).

use super::{report_speed, Summary};
use crate::cli::{number, RunArgs};
use crate::scenes::elliptic_drop::{run_elliptic_drop, EllipticDropSetup};
use crate::scenes::fluid::DensityDiffusion;
use crate::{Kernel, Real, Result};
use clap::Parser;
use serde_json::json;

#[derive(Parser, Debug, Clone)]
#[command(
    name = "elliptic_drop_2d",
    about = "2D elliptic drop (Monaghan 1994): a free-surface drop under a straining flow (WCSPH)",
    long_about = None,
    args_override_self = true
)]
pub struct Cli {
    /// Fluid particles across the drop's radius.
    #[arg(long, default_value_t = 40)]
    pub particles_per_radius: usize,
    /// Density diffusion: molteni-colagrossi, antuono or none.
    #[arg(long, value_parser = crate::cli::named::<DensityDiffusion>(), default_value = "molteni-colagrossi")]
    pub diffusion: DensityDiffusion,
    /// Density diffusion coefficient delta.
    #[arg(long, default_value_t = 0.1)]
    pub delta: f64,
    /// Monaghan artificial viscosity alpha (0 removes the term).
    #[arg(long, default_value_t = 0.02)]
    pub alpha: f64,
    #[command(flatten)]
    pub run: RunArgs,
}

entry_points!("elliptic_drop_2d");

pub fn run(cli: &Cli) -> Result<Summary> {
    crate::dispatch!(cli.run, WendlandC2, run_with(cli))
}

/// Monaghan's comparison time, where the semi-major axis is 1.9445 R.
pub const T_END: f64 = 0.0076;

fn run_with<T: Real, K: Kernel>(cli: &Cli) -> Result<Summary> {
    let a = &cli.run;
    let mut setup = EllipticDropSetup::new(cli.particles_per_radius);
    setup.smoothing_factor = a.smoothing_length.unwrap_or(setup.smoothing_factor);
    setup.diffusion = cli.diffusion;
    setup.delta = cli.delta;
    setup.alpha = cli.alpha;
    let out = a.out_or("elliptic_drop_2d");
    let t_end = a.t_end.unwrap_or(T_END);
    let integrator = a.integrator()?;
    let cfl = a.cfl()?;
    let mut settings = a.settings(
        Some((K::NAME, setup.smoothing_factor)),
        integrator,
        Some(cfl),
        t_end,
    );
    settings.insert(
        "particles_per_radius".into(),
        setup.particles_per_radius.to_string(),
    );
    crate::cli::insert_diffusion_settings(&mut settings, setup.diffusion, setup.delta);
    settings.insert("alpha".into(), number(setup.alpha));
    crate::study::expect("elliptic_drop_2d", &settings, a.quiet);
    let opts = a.options(t_end, integrator, cfl, Some((&out, t_end / 20.0)));
    let threads = a.threads()?;
    let r = a
        .pool()?
        .install(|| run_elliptic_drop::<T, K>(&setup, &opts, 100))?;
    let rows: Vec<Vec<f64>> = r
        .axes
        .iter()
        .map(|s| vec![s.t, s.major, s.minor, s.exact_major, s.exact_minor])
        .collect();
    crate::summary::write_csv(
        &out.join("semi_axes.csv"),
        "time,major,minor,exact_major,exact_minor",
        &rows,
    )?;
    let last = *r.axes.last().expect("the probe samples the end");
    let mut s = crate::summary::summary(&r.drop.scene, &r.stats, threads, &settings, opts.backend);
    s.insert(
        "particles_per_radius".into(),
        json!(setup.particles_per_radius),
    );
    s.insert("particle_spacing".into(), json!(setup.spacing()));
    s.insert(
        "semi_axes".into(),
        json!({
            "t": last.t,
            "major": last.major,
            "minor": last.minor,
            "exact_major": last.exact_major,
            "exact_minor": last.exact_minor,
        }),
    );
    s.insert(
        "errors".into(),
        json!({
            "major_axis": r.major_axis_error(),
            "major_axis_max": r.max_major_axis_error(),
        }),
    );
    s.insert(
        "min_pair_distance_over_spacing".into(),
        json!(r.min_pair_distance),
    );
    s.insert(
        "min_pair_distance_over_strained_spacing".into(),
        json!(r.min_pair_distance_strained),
    );
    crate::summary::write(&out.join("summary.json"), &s)?;
    eprintln!(
        "elliptic drop at t = {:.5} s: semi-major axis {:.4} (incompressible solution {:.4}, {:.2} % off; \
         at worst {:.2} % over the run), smallest pair distance {:.2} dp ({:.2} of the spacing the flow leaves along x)",
        last.t,
        last.major,
        last.exact_major,
        r.major_axis_error() * 100.0,
        r.max_major_axis_error() * 100.0,
        r.min_pair_distance,
        r.min_pair_distance_strained
    );
    report_speed(&s, &out);
    Ok(s)
}
