//! The validation examples' code. Each `examples/NAME.rs` calls `sph::examples::NAME::main`,
//! and the accuracy-cost study (`sph::study`) runs the same `run` with its own flags, so an
//! example and the study compute every error by one code path and never disagree.

/// The two entry points of every example module: `main` (its command line, what
/// `examples/NAME.rs` calls) and `run_flags` (the study's), both through the module's
/// `run(&Cli)`.
macro_rules! entry_points {
    ($name:literal) => {
        pub fn main() {
            main_with(std::env::args_os().collect());
        }

        /// Runs the example with these command-line words (the first is its name), as
        /// `sph run NAME ...` does.
        pub fn main_with(words: Vec<std::ffi::OsString>) {
            let cli = <Cli as clap::Parser>::parse_from(words);
            crate::cli::exit_on_error(run(&cli).map(drop));
        }

        /// The example's line in `sph list`: its `--help`'s first line.
        pub fn about() -> String {
            <Cli as clap::CommandFactory>::command()
                .get_about()
                .map(|s| s.to_string())
                .unwrap_or_default()
        }

        /// Runs the example with these flags, as its command line would give them.
        pub fn run_flags(flags: &[String]) -> crate::Result<super::Summary> {
            run(&super::parse_flags::<Cli>($name, flags)?)
        }
    };
}

pub mod channel_flow_2d;
pub mod dam_break_2d;
pub mod dem_collapsing_column_3d;
pub mod dem_impact;
pub mod dem_rectangular_tank_2d;
pub mod droplet_2d;
pub mod droplet_3d;
pub mod elastic_plate_2d;
pub mod elliptic_drop_2d;
pub mod hydrostatic_water_column_2d;
pub mod lid_driven_cavity_2d;
pub mod open_channel_2d;
pub mod oscillating_beam_2d;
pub mod oscillating_plate_2d;
pub use open_channel_2d::{pipe_flow_2d, poiseuille_flow_2d};
pub mod taylor_green_vortex_2d;
pub mod vortex_street_2d;

use crate::Result;
use std::collections::BTreeMap;

/// What `summary.json` holds: the common keys of `summary::summary`, the case's own, its
/// `settings` and its `errors`.
pub type Summary = serde_json::Map<String, serde_json::Value>;

/// A run's resolved settings (defaults filled in), as the strings `--help` names them:
/// what the study records per run and what an example matches against the shipped study.
pub type Settings = BTreeMap<String, String>;

/// A built-in case `sph run NAME` runs: its name, its entry point (given the command-line
/// words, its name first) and its description.
pub type Case = (&'static str, fn(Vec<std::ffi::OsString>), fn() -> String);

/// Every built-in case, for `sph list` and `sph run NAME`.
pub const CASES: &[Case] = &[
    ("dam_break_2d", dam_break_2d::main_with, dam_break_2d::about),
    (
        "hydrostatic_water_column_2d",
        hydrostatic_water_column_2d::main_with,
        hydrostatic_water_column_2d::about,
    ),
    (
        "taylor_green_vortex_2d",
        taylor_green_vortex_2d::main_with,
        taylor_green_vortex_2d::about,
    ),
    (
        "channel_flow_2d",
        channel_flow_2d::main_with,
        channel_flow_2d::about,
    ),
    (
        "poiseuille_flow_2d",
        poiseuille_flow_2d::main_with,
        poiseuille_flow_2d::about,
    ),
    ("pipe_flow_2d", pipe_flow_2d::main_with, pipe_flow_2d::about),
    (
        "vortex_street_2d",
        vortex_street_2d::main_with,
        vortex_street_2d::about,
    ),
    (
        "lid_driven_cavity_2d",
        lid_driven_cavity_2d::main_with,
        lid_driven_cavity_2d::about,
    ),
    (
        "oscillating_beam_2d",
        oscillating_beam_2d::main_with,
        oscillating_beam_2d::about,
    ),
    (
        "oscillating_plate_2d",
        oscillating_plate_2d::main_with,
        oscillating_plate_2d::about,
    ),
    (
        "elastic_plate_2d",
        elastic_plate_2d::main_with,
        elastic_plate_2d::about,
    ),
    (
        "elliptic_drop_2d",
        elliptic_drop_2d::main_with,
        elliptic_drop_2d::about,
    ),
    ("droplet_2d", droplet_2d::main_with, droplet_2d::about),
    ("droplet_3d", droplet_3d::main_with, droplet_3d::about),
    ("dem_impact", dem_impact::main_with, dem_impact::about),
    (
        "dem_rectangular_tank_2d",
        dem_rectangular_tank_2d::main_with,
        dem_rectangular_tank_2d::about,
    ),
    (
        "dem_collapsing_column_3d",
        dem_collapsing_column_3d::main_with,
        dem_collapsing_column_3d::about,
    ),
];

/// An example's entry for the study: it parses the flags as its command line and runs.
pub type RunFlags = fn(&[String]) -> Result<Summary>;

/// The examples the study can run, by name.
pub const STUDY_EXAMPLES: &[(&str, RunFlags)] = &[
    (
        "hydrostatic_water_column_2d",
        hydrostatic_water_column_2d::run_flags,
    ),
    ("dam_break_2d", dam_break_2d::run_flags),
    ("taylor_green_vortex_2d", taylor_green_vortex_2d::run_flags),
    ("lid_driven_cavity_2d", lid_driven_cavity_2d::run_flags),
    ("channel_flow_2d", channel_flow_2d::run_flags),
    ("oscillating_beam_2d", oscillating_beam_2d::run_flags),
    ("dem_impact", dem_impact::run_flags),
    (
        "dem_rectangular_tank_2d",
        dem_rectangular_tank_2d::run_flags,
    ),
    (
        "dem_collapsing_column_3d",
        dem_collapsing_column_3d::run_flags,
    ),
    ("elliptic_drop_2d", elliptic_drop_2d::run_flags),
    ("elastic_plate_2d", elastic_plate_2d::run_flags),
    ("oscillating_plate_2d", oscillating_plate_2d::run_flags),
    ("poiseuille_flow_2d", poiseuille_flow_2d::run_flags),
    ("pipe_flow_2d", pipe_flow_2d::run_flags),
    ("vortex_street_2d", vortex_street_2d::run_flags),
];

/// Runs an example by name with these flags (as its command line would give them).
pub fn run_example(name: &str, flags: &[String]) -> Result<Summary> {
    match STUDY_EXAMPLES.iter().find(|(n, _)| *n == name) {
        Some((_, run)) => run(flags),
        None => crate::input(format!(
            "no example `{name}` can be run by the study: use one of {}",
            STUDY_EXAMPLES
                .iter()
                .map(|e| e.0)
                .collect::<Vec<_>>()
                .join(", ")
        )),
    }
}

/// Parses an example's flags as clap would from its command line; a bad flag is an input
/// error with clap's message.
pub fn parse_flags<C: clap::Parser>(name: &str, flags: &[String]) -> Result<C> {
    C::try_parse_from(std::iter::once(name.to_string()).chain(flags.iter().cloned()))
        .map_err(|e| crate::Error::Input(format!("{name} {}: {e}", flags.join(" "))))
}

/// What every example prints at its end: the run's size and speed.
pub fn report_speed(s: &Summary, out: &std::path::Path) {
    let get = |k: &str| s.get(k).and_then(|v| v.as_f64()).unwrap_or(0.0);
    eprintln!(
        "{} particles, {} steps, {:.1} s wall, {:.2} M particle-steps/s ({:.2} M particle-RHS/s); output in {}",
        get("particles"),
        get("time_steps"),
        get("wall_seconds"),
        get("particle_steps_per_second") / 1e6,
        get("particle_rhs_per_second") / 1e6,
        out.display()
    );
}
