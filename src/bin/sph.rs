//! `sph`: runs a scene file or a built-in case, checks a file, lists the cases.
//!
//! ```text
//! sph run scenes/dam_break_2d.toml --set fluid.c0=30 --t-end 0.5
//! sph run dam_break_2d --particles-per-height 60
//! sph check scenes/dam_break_2d.toml
//! sph list
//! ```

use clap::{Parser, Subcommand};
use sph::cli::RunArgs;
use sph::scene_file::{execute, SceneSource};
use std::path::PathBuf;

#[derive(Parser, Debug)]
#[command(
    name = "sph",
    version,
    about = "Particle methods for multiphysics: run a scene file or a built-in case"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand, Debug)]
enum Command {
    /// Run a scene file (SCENE.toml) or a built-in case by name (see `sph list`). A case
    /// takes its own flags (`sph run dam_break_2d --help`); a file takes `--set KEY=VALUE`
    /// and the run flags (`sph run SCENE.toml --help`).
    #[command(disable_help_flag = true)]
    Run {
        /// A scene file (.toml) or a case's name.
        target: String,
        /// The case's flags, or the file's `--set`s and run flags.
        #[arg(trailing_var_arg = true, allow_hyphen_values = true)]
        rest: Vec<String>,
    },
    /// Check a scene file and print what it would run: systems, particle counts, terms,
    /// memory, the first step size.
    Check(Box<FileArgs>),
    /// List the built-in cases.
    List,
}

/// A scene file with its overrides and run flags.
#[derive(Parser, Debug)]
struct FileArgs {
    /// The scene file.
    file: PathBuf,
    /// Set a key of the file: `--set fluid.c0=30`, `--set walls.0.layers=3` (repeatable).
    #[arg(long = "set", value_name = "KEY=VALUE")]
    sets: Vec<String>,
    #[command(flatten)]
    run: RunArgs,
}

fn main() {
    let cli = Cli::parse();
    let result = match cli.command {
        Command::List => {
            let mut lines: Vec<String> = sph::examples::CASES
                .iter()
                .map(|c| format!("{:30} {}", c.name, (c.about)()))
                .collect();
            lines.push("\nscene files: any SCENE.toml (the shipped ones are in scenes/)".into());
            print_lines(&lines);
            Ok(())
        }
        Command::Check(f) => load(&f)
            .and_then(|s| execute(&s, &f.run, true))
            .map(|lines| print_lines(&lines)),
        Command::Run { target, rest } => {
            if target.ends_with(".toml") || std::path::Path::new(&target).is_file() {
                let words = ["sph run".to_string(), target.clone()]
                    .into_iter()
                    .chain(rest);
                let f = FileArgs::parse_from(words);
                load(&f).and_then(|s| execute(&s, &f.run, false)).map(drop)
            } else {
                match sph::examples::CASES.iter().find(|c| c.name == target) {
                    Some(case) => {
                        let words = std::iter::once(case.name.to_string()).chain(rest);
                        (case.main_with)(words.map(Into::into).collect());
                        Ok(())
                    }
                    None => sph::input(format!(
                        "`{target}` is neither a scene file nor a built-in case; `sph list` lists the cases"
                    )),
                }
            }
        }
    };
    sph::cli::exit_on_error(result);
}

/// Prints lines to stdout; a reader that stops early (`sph list | head`) ends the output
/// quietly instead of a panic.
fn print_lines(lines: &[String]) {
    use std::io::Write;
    let mut out = std::io::stdout().lock();
    for l in lines {
        if writeln!(out, "{l}").is_err() {
            return;
        }
    }
}

fn load(f: &FileArgs) -> sph::Result<SceneSource> {
    SceneSource::load(&f.file, &f.sets)
}
