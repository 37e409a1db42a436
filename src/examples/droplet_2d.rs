//! 2D droplets without gravity, for surface tension. `--case square` (the default): a
//! square relaxes to a circle; with `--model morris` (the continuum surface force, in a
//! periodic box of a second fluid of the same density) or `--model morris-free-surface`
//! (the same force on a free surface: a drop in vacuum) its pressure jump is compared with
//! Young-Laplace, sigma / R; with `--model akinci` (cohesion and curvature forces, a free
//! surface) the jump gives the surface tension the model's coefficient stands for,
//! sigma_eff = R Delta p. `--case ellipse`: an ellipse released at rest oscillates in mode
//! 2, whose period is compared with Lamb's for a drop in a fluid of the same density
//! (`morris`) or with Rayleigh's for a drop in vacuum (`morris-free-surface`).
//! `--case wall`: Akinci's square on a floor, under a small gravity, spreads (or beads)
//! to the contact angle its adhesion `--adhesion` gives.
//!
//! Writes `history.csv` (time, pressure jump, radius spread, deformation, kinetic
//! energy), the VTK series (`fluid.pvd`; the `colour` field tells the phases apart) and
//! `summary.json`. `droplet_3d` runs the square's case in 3D (a cube relaxing to a sphere,
//! Young-Laplace 2 sigma / R) with the same flags and files.

use super::{report_speed, Summary};
use crate::cli::RunArgs;
use crate::methods::surface_tension::SurfaceTensionModel;
use crate::scenes::droplet::{run_droplet, DropletSetup};
use crate::{Kernel, Named, Real, Result};
use clap::{Parser, ValueEnum};
use serde_json::json;

#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum Case {
    /// A square relaxing to a circle: the pressure jump.
    Square,
    /// An ellipse oscillating in mode 2: the period.
    Ellipse,
    /// A square on a floor with adhesion (Akinci): the contact angle.
    Wall,
}

#[derive(Parser, Debug, Clone)]
#[command(
    name = "droplet_2d",
    about = "2D droplet without gravity: surface tension (Morris's CSF or Akinci's cohesion)",
    long_about = None,
    args_override_self = true
)]
pub struct Cli {
    #[arg(long, value_enum, default_value_t = Case::Square)]
    pub case: Case,
    /// The wall case: Akinci's adhesion coefficient beta.
    #[arg(long, default_value_t = 5000.0)]
    pub adhesion: f64,
    /// The wall case: gravity in m/s^2 (the default gives a Bond number of about 0.1).
    #[arg(long, default_value_t = 0.85)]
    pub gravity: f64,
    #[command(flatten)]
    pub droplet: DropletArgs,
}

/// The flags of `droplet_2d` and `droplet_3d`.
#[derive(clap::Args, Debug, Clone)]
pub struct DropletArgs {
    /// Surface tension: morris (continuum surface force, two phases), morris-free-surface
    /// (the same force, a drop in vacuum; h = 1.3 dp unless --smoothing-length says) or
    /// akinci (cohesion and curvature, free surface; the ellipse is Morris's only).
    #[arg(long, value_parser = crate::cli::named::<SurfaceTensionModel>(), default_value = "morris")]
    pub model: SurfaceTensionModel,
    /// Particles across the square's (cube's) side, 0.5 m [default: 40 in 2D, 10 in 3D].
    #[arg(long)]
    pub particles_per_side: Option<usize>,
    /// Morris: sigma in N (2D) or N/m (3D); Akinci: the cohesion coefficient gamma
    /// [default: 1; 40 for the wall case].
    #[arg(long)]
    pub sigma: Option<f64>,
    /// Kinematic viscosity in m^2/s [default: 0.05 for the square, 0.005 for the ellipse].
    #[arg(long)]
    pub nu: Option<f64>,
    #[command(flatten)]
    pub run: RunArgs,
}

entry_points!("droplet_2d");

pub fn run(cli: &Cli) -> Result<Summary> {
    crate::dispatch!(cli.droplet.run, QuinticSpline, run_with(cli))
}

fn run_with<T: Real, K: Kernel>(cli: &Cli) -> Result<Summary> {
    let args = &cli.droplet;
    let n = args.particles_per_side.unwrap_or(40);
    let setup = match cli.case {
        Case::Ellipse if args.model == SurfaceTensionModel::Akinci => {
            return crate::input("the ellipse runs with --model morris or morris-free-surface (Akinci's sigma is not a physical one, so the period has no reference)");
        }
        Case::Wall if args.model != SurfaceTensionModel::Akinci => {
            return crate::input("the wall case runs with --model akinci only (Morris's model needs a second fluid around the drop)");
        }
        Case::Ellipse => DropletSetup::ellipse(args.model, n),
        Case::Wall => {
            let mut s = DropletSetup::on_floor(n, cli.adhesion);
            if let Some(floor) = s.floor.as_mut() {
                floor.gravity = cli.gravity;
            }
            s
        }
        Case::Square => DropletSetup::square(args.model, n),
    };
    run_case::<T, 2, K>(args, setup, cli.case, "droplet_2d")
}

/// Runs a droplet example (`name`) of `setup`, with the flags' sigma, viscosity and run
/// settings, and writes its files.
pub(super) fn run_case<T: Real, const D: usize, K: Kernel>(
    cli: &DropletArgs,
    mut setup: DropletSetup,
    case: Case,
    name: &str,
) -> Result<Summary> {
    let a = &cli.run;
    let ellipse = case == Case::Ellipse;
    setup.sigma = cli.sigma.unwrap_or(setup.sigma);
    setup.nu = cli.nu.unwrap_or(setup.nu);
    setup.smoothing_factor = a.smoothing_length.unwrap_or(setup.smoothing_factor);
    let period = 2.0 * std::f64::consts::PI / setup.mode2_frequency();
    let out = a.out_or(name);
    let t_end = a.t_end.unwrap_or(match case {
        Case::Ellipse => 2.5 * period,
        Case::Wall => 2.0,
        Case::Square => 1.0,
    });
    let integrator = a.integrator()?;
    let cfl = a.cfl()?;
    let mut settings = a.settings(
        Some((K::NAME, setup.smoothing_factor)),
        integrator,
        Some(cfl),
        t_end,
    );
    settings.insert("case".into(), crate::cli::value_name(&case));
    settings.insert("model".into(), setup.model.name().into());
    settings.insert(
        "particles_per_side".into(),
        setup.particles_per_side.to_string(),
    );
    settings.insert("sigma".into(), crate::cli::number(setup.sigma));
    settings.insert("nu".into(), crate::cli::number(setup.nu));
    if let Some(floor) = setup.floor {
        settings.insert("adhesion".into(), crate::cli::number(floor.adhesion));
        settings.insert("gravity".into(), crate::cli::number(floor.gravity));
    }
    let opts = a.options(t_end, integrator, cfl, Some((&out, t_end / 50.0)));
    let threads = a.threads()?;
    let samples = if ellipse { 400 } else { 200 };
    let result = a
        .pool()?
        .install(|| run_droplet::<T, D, K>(&setup, &opts, samples))?;
    let rows: Vec<Vec<f64>> = result
        .samples
        .iter()
        .map(|s| {
            let mut row = vec![
                s.t,
                s.pressure_jump,
                s.radius_spread,
                s.deformation,
                s.kinetic_energy,
            ];
            row.extend(s.contact_angle);
            row
        })
        .collect();
    let header = "time,pressure_jump,radius_spread,deformation,kinetic_energy";
    let header = if setup.floor.is_some() {
        format!("{header},contact_angle")
    } else {
        header.to_string()
    };
    crate::summary::write_csv(&out.join("history.csv"), &header, &rows)?;

    let mut s = crate::summary::summary(
        &result.droplet.scene,
        &result.stats,
        threads,
        &settings,
        opts.backend,
    );
    let radius = setup.radius();
    s.insert("radius".into(), json!(radius));
    s.insert("particle_spacing".into(), json!(setup.spacing()));
    s.insert(
        "fluid_particles".into(),
        json!(result.droplet.scene.positions(result.droplet.fluid).len()),
    );
    // The late means: over the last fifth of the run, once the drop has settled.
    let jump = result.late_mean(0.2, |s| s.pressure_jump);
    let spread = result.late_mean(0.2, |s| s.radius_spread);
    s.insert("pressure_jump".into(), json!(jump));
    s.insert("radius_spread".into(), json!(spread));
    if ellipse {
        let exact = period;
        let measured = result.oscillation_period();
        s.insert("mode2_period_reference".into(), json!(exact));
        s.insert("mode2_period".into(), json!(measured));
        if let Some(p) = measured {
            let e = (p - exact).abs() / exact;
            s.insert("errors".into(), json!({ "mode2_period": e }));
            eprintln!(
                "oscillating drop ({}): mode-2 period {p:.4} s, {} {exact:.4} s ({:.1} % off)",
                setup.model.name(),
                setup.mode2_reference(),
                e * 100.0
            );
        } else {
            eprintln!(
                "oscillating drop: fewer than three crossings of the mean deformation; run longer"
            );
        }
    } else if let Some(floor) = setup.floor {
        let angle = result.late_mean(0.2, |s| s.contact_angle.unwrap_or(180.0));
        let cap = result.droplet.cap();
        s.insert("contact_angle".into(), json!(angle));
        s.insert("cap_height".into(), json!(cap.height));
        s.insert("cap_base_half_width".into(), json!(cap.base_half_width));
        s.insert("particles_below_floor".into(), json!(cap.below_floor));
        eprintln!(
            "drop on a wall (Akinci, {D}D, gamma = {}, beta = {}): contact angle {angle:.1} degrees (at the end: cap height {:.4} m, base half-width {:.4} m, {} particles below the floor's face)",
            setup.sigma, floor.adhesion, cap.height, cap.base_half_width, cap.below_floor
        );
    } else if setup.model != SurfaceTensionModel::Akinci {
        let exact = setup.young_laplace();
        let e = (jump - exact).abs() / exact;
        s.insert("young_laplace".into(), json!(exact));
        s.insert("errors".into(), json!({ "pressure_jump": e }));
        eprintln!(
            "droplet ({}, {D}D): pressure jump {jump:.4} Pa, Young-Laplace {} sigma / R = {exact:.4} Pa ({:.1} % off), radius spread {:.3}",
            setup.model.name(),
            D - 1,
            e * 100.0,
            spread
        );
    } else {
        let sigma_eff = jump * radius / (D - 1) as f64;
        s.insert("effective_sigma".into(), json!(sigma_eff));
        eprintln!(
            "droplet (Akinci, {D}D, gamma = {}): pressure jump {jump:.4} Pa, effective sigma R Delta p / (D - 1) = {sigma_eff:.4}, radius spread {:.3}",
            setup.sigma, spread
        );
    }
    crate::summary::write(&out.join("summary.json"), &s)?;
    report_speed(&s, &out);
    Ok(s)
}
