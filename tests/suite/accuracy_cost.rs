//! The accuracy-cost study's machinery, on its quick grid (the Taylor-Green vortex at two
//! coarse levels with two kernels, the linear-law impact at two step counts with two
//! integrators): the CSV's rows and columns, the Pareto front, resuming, the "what should
//! I run?" query, and one convergence statement.

use sph::study::analysis::pareto_front;
use sph::study::grid::{Grid, SHIPPED_GRID};
use sph::study::results::{self, num, Row};
use sph::study::{what_should_i_run, Backends, StudyOptions};
use std::path::PathBuf;

fn quick(out: PathBuf) -> StudyOptions {
    StudyOptions {
        out,
        grid: Grid::parse(SHIPPED_GRID, "grid.toml").unwrap(),
        cases: vec![],
        quick: true,
        backends: Backends::Cpu,
        wall_limit: 300.0,
        threads: Some(2),
        quiet: true,
    }
}

fn temp(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("sph-study-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    d
}

fn case<'a>(rows: &'a [Row], name: &str) -> Vec<&'a Row> {
    rows.iter()
        .filter(|r| r.get("case").map(String::as_str) == Some(name))
        .collect()
}

#[test]
fn the_quick_study_writes_its_rows_resumes_and_answers() {
    let dir = temp("quick");
    let opts = quick(dir.clone());
    let first = sph::study::run(&opts).unwrap();
    // taylor_green: 2 levels x (defaults, wendland-c2); dem_restitution: 2 x (defaults,
    // symplectic-euler).
    assert_eq!(
        (first.ran, first.failed, first.kept),
        (8, 0, 0),
        "{first:?}"
    );
    let csv = dir.join("results.csv");
    let rows = results::read(&csv).unwrap();
    assert_eq!(rows.len(), 8);
    let header = std::fs::read_to_string(&csv).unwrap();
    let header = header.lines().next().unwrap();
    for column in results::leading_columns().into_iter().chain([
        "error_velocity_l1",
        "error_decay_rate",
        "error_restitution",
        "kernel",
        "integrator",
        "precision",
    ]) {
        assert!(
            header.split(',').any(|c| c == column),
            "no column {column} in {header}"
        );
    }
    for r in &rows {
        assert_eq!(r.get("status").map(String::as_str), Some("ok"), "{r:?}");
        for k in [
            "wall_seconds",
            "particles",
            "time_steps",
            "rhs_evaluations",
            "bytes_per_particle",
            "error",
        ] {
            assert!(
                num(r, k).is_some_and(|v| v.is_finite() && v >= 0.0),
                "{k} in {r:?}"
            );
        }
        assert_eq!(r.get("threads").map(String::as_str), Some("2"));
    }
    for name in [
        "report.md",
        "taylor_green_pareto.svg",
        "taylor_green_convergence.svg",
        "dem_restitution_pareto.svg",
    ] {
        let text = std::fs::read_to_string(dir.join(name)).unwrap();
        assert!(text.len() > 200, "{name} is nearly empty");
    }

    // The front: nobody beats a member in both time and error; it holds the fastest run
    // and the most accurate one.
    for name in ["taylor_green", "dem_restitution"] {
        let mine = case(&rows, name);
        let front = pareto_front(&mine);
        let wall = |r: &Row| num(r, "wall_seconds").unwrap();
        let err = |r: &Row| num(r, "error").unwrap();
        for f in &front {
            assert!(
                !mine.iter().any(|r| wall(r) < wall(f) && err(r) < err(f)),
                "{name}: a run dominates the front's {f:?}"
            );
        }
        let fastest = mine
            .iter()
            .min_by(|a, b| wall(a).total_cmp(&wall(b)))
            .unwrap();
        let best = mine
            .iter()
            .min_by(|a, b| err(a).total_cmp(&err(b)))
            .unwrap();
        assert!(
            front.iter().any(|f| err(f) == err(best)),
            "{name}: the most accurate run is off the front"
        );
        assert!(
            front.iter().any(|f| wall(f) == wall(fastest)),
            "{name}: the fastest run is off the front"
        );

        // "What should I run?" for the front's largest error names a setting on the front.
        let target = front.iter().map(|r| err(r)).fold(0.0, f64::max);
        let answer = what_should_i_run(&rows, &opts.grid, name, target, Some(1e5)).unwrap();
        assert!(
            front
                .iter()
                .any(|f| answer.contains(&sph::study::report::label(f))),
            "{answer}"
        );
        assert!(answer.contains("predicted at 100000 particles"), "{answer}");
    }
    // A target no run reached says so, with the best reached.
    let err = what_should_i_run(&rows, &opts.grid, "taylor_green", 1e-9, None).unwrap_err();
    assert!(err.to_string().contains("the best reached"), "{err}");

    // One honest convergence statement: the Taylor-Green L1 velocity error falls from 10 to
    // 14 particles per side (t = 0.1, defaults: measured 5.7 % and 4.5 % at t = 1 before).
    let tg: Vec<&Row> = case(&rows, "taylor_green")
        .into_iter()
        .filter(|r| r.get("axis").map(String::as_str) == Some("default"))
        .collect();
    let at = |level: &str| {
        num(
            tg.iter()
                .find(|r| r.get("level").map(String::as_str) == Some(level))
                .unwrap(),
            "error",
        )
        .unwrap()
    };
    assert!(
        at("14") < at("10"),
        "L1 error {} at 14 per side, {} at 10",
        at("14"),
        at("10")
    );

    // Resume: nothing runs again; a row taken out is run again, alone.
    let again = sph::study::run(&opts).unwrap();
    assert_eq!((again.ran, again.kept), (0, 8), "{again:?}");
    let mut fewer = rows.clone();
    fewer.remove(3);
    results::write(&csv, &fewer).unwrap();
    let third = sph::study::run(&opts).unwrap();
    assert_eq!((third.ran, third.kept), (1, 7), "{third:?}");
    assert_eq!(results::read(&csv).unwrap().len(), 8);
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_bad_grid_says_what_is_wrong() {
    let e = Grid::parse("[[case]]\nname = 1\n", "mine.toml")
        .unwrap_err()
        .to_string();
    assert!(e.contains("mine.toml"), "{e}");
    let unknown = SHIPPED_GRID.replacen(
        "example = \"dem_impact\"",
        "example = \"no_such_example\"",
        1,
    );
    let e = Grid::parse(&unknown, "mine.toml").unwrap_err().to_string();
    assert!(
        e.contains("no_such_example") && e.contains("dem_impact"),
        "{e}"
    );
    let grid = Grid::parse(SHIPPED_GRID, "grid.toml").unwrap();
    let e = grid.runs(&["nope".into()], false).unwrap_err().to_string();
    assert!(
        e.contains("no case `nope`") && e.contains("taylor_green"),
        "{e}"
    );
}

/// The shipped grid is the full study: every case has 3 to 5 levels and the axes the
/// issue names, or says why one does not apply.
#[test]
fn the_shipped_grid_covers_every_axis() {
    let grid = Grid::parse(SHIPPED_GRID, "grid.toml").unwrap();
    assert!(grid.cases.len() >= 8);
    for c in &grid.cases {
        assert!(
            (3..=5).contains(&c.levels.len()),
            "{}: {} levels",
            c.name,
            c.levels.len()
        );
        for axis in [
            "kernel",
            "smoothing_length",
            "integrator",
            "cfl",
            "precision",
            "backend",
        ] {
            assert!(
                c.vary.contains_key(axis) || c.not_applicable.contains_key(axis),
                "{}: the axis {axis} is neither varied nor said not to apply",
                c.name
            );
        }
    }
    let runs = grid.runs(&[], false).unwrap();
    let keys: std::collections::BTreeSet<String> = runs.iter().map(|r| r.key()).collect();
    assert_eq!(keys.len(), runs.len(), "two runs of the grid share a key");
}
