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
pub mod falling_sphere_2d;
pub mod falling_sphere_3d;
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

/// A built-in case: what `sph run NAME` and `sph list` use, and the study and the battery
/// (`run_example`).
pub struct Case {
    pub name: &'static str,
    /// Its command line, given the words (its name first).
    pub main_with: fn(Vec<std::ffi::OsString>),
    /// Its description, the first line of its `--help`.
    pub about: fn() -> String,
    /// Its run with these flags, as its command line would give them.
    pub run_flags: RunFlags,
}

/// An example's entry for the study and the battery: it parses the flags as its command
/// line and runs.
pub type RunFlags = fn(&[String]) -> Result<Summary>;

/// The table entry of example module `$m`.
macro_rules! case {
    ($m:ident) => {
        Case {
            name: stringify!($m),
            main_with: $m::main_with,
            about: $m::about,
            run_flags: $m::run_flags,
        }
    };
}

/// Every built-in case, by name.
pub const CASES: &[Case] = &[
    case!(dam_break_2d),
    case!(hydrostatic_water_column_2d),
    case!(taylor_green_vortex_2d),
    case!(channel_flow_2d),
    case!(poiseuille_flow_2d),
    case!(pipe_flow_2d),
    case!(vortex_street_2d),
    case!(lid_driven_cavity_2d),
    case!(oscillating_beam_2d),
    case!(oscillating_plate_2d),
    case!(elastic_plate_2d),
    case!(falling_sphere_2d),
    case!(falling_sphere_3d),
    case!(elliptic_drop_2d),
    case!(droplet_2d),
    case!(droplet_3d),
    case!(dem_impact),
    case!(dem_rectangular_tank_2d),
    case!(dem_collapsing_column_3d),
];

/// Runs an example by name with these flags (as its command line would give them).
pub fn run_example(name: &str, flags: &[String]) -> Result<Summary> {
    match CASES.iter().find(|c| c.name == name) {
        Some(case) => (case.run_flags)(flags),
        None => crate::input(format!(
            "no example `{name}`: use one of {}",
            CASES.iter().map(|c| c.name).collect::<Vec<_>>().join(", ")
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
