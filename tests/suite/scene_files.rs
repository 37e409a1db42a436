//! Scene files (`sph::scene_file`, `sph run SCENE.toml`): the shipped dam break is the
//! example's scene, bit for bit, before and after steps; a malformed file gets an error
//! with its line, its key and what is allowed; `--set` overrides a key; the 3D case with
//! an STL obstacle builds from its files.

use crate::common::state;
use sph::integrators::{Integrator, StepSize};
use sph::methods::kernels::WendlandC2;
use sph::scene_file::{build, SceneSource};
use sph::Kernel;
use std::path::{Path, PathBuf};

fn scene_file(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("scenes")
        .join(name)
}

/// The file's scene and the example's (its setup at its default flags) hold the same
/// particles with the same fields, and stay the same, bit for bit, over 0.01 s of steps.
fn same_as_example<K: Kernel>(file: &str, example: sph::scenes::tank::TankSetup) {
    let source = SceneSource::load(&scene_file(file), &[]).unwrap();
    let mut from_file = build::<f64, 2, K>(&source, source.file.h_over_dp).unwrap();
    let mut example = example.build::<f64, K>().unwrap();
    assert_eq!(
        from_file.scene.describe(),
        example.scene.describe(),
        "{file}: the passes differ"
    );
    for i in 0..2 {
        assert_eq!(
            from_file.scene.system(i).len(),
            example.scene.system(i).len(),
            "{file}: the particle counts differ"
        );
    }
    assert!(
        state(&from_file.scene) == state(&example.scene),
        "{file}: the initial states differ"
    );
    for scene in [&mut from_file.scene, &mut example.scene] {
        sph::driver::run(
            scene,
            Integrator::CarpenterKennedy2N54,
            StepSize::cfl(0.9),
            0.01,
            &mut [],
        )
        .unwrap();
    }
    assert!(
        state(&from_file.scene) == state(&example.scene),
        "{file}: the runs differ after 0.01 s"
    );
}

#[test]
fn the_shipped_tank_files_are_the_examples_scenes_bit_for_bit() {
    use sph::examples::{dam_break_2d, hydrostatic_water_column_2d};
    use sph::methods::kernels::QuinticSpline;
    use sph::scenes::tank::TankSetup;
    let dam = <dam_break_2d::Cli as clap::Parser>::parse_from(["dam_break_2d"]);
    let setup = TankSetup::dam_break(dam.tank.particles_per_height);
    same_as_example::<WendlandC2>("dam_break_2d.toml", dam.tank.apply(setup).unwrap());
    let column = <hydrostatic_water_column_2d::Cli as clap::Parser>::parse_from(["column"]);
    let setup = TankSetup::hydrostatic(column.tank.particles_per_height);
    same_as_example::<QuinticSpline>(
        "hydrostatic_water_column_2d.toml",
        column.tank.apply(setup).unwrap(),
    );
}

/// The error of a scene file's text (in a file called `bad.toml`).
fn error(text: &str, sets: &[&str]) -> String {
    let sets: Vec<String> = sets.iter().map(|s| s.to_string()).collect();
    match SceneSource::parse(text, Path::new("bad.toml"), &sets) {
        Ok(_) => panic!("accepted:\n{text}"),
        Err(e) => e.to_string(),
    }
}

const GOOD: &str = r#"
dimension = 2
spacing = 0.1
t_end = 0.1
[fluid]
method = "wcsph"
geometry = { box = { lower = [0.0, 0.0], upper = [1.0, 0.5] } }
[[walls]]
around = { box = { lower = [0.0, 0.0], upper = [2.0, 1.0] } }
layers = 2
"#;

#[test]
fn a_malformed_file_names_its_line_key_and_the_allowed_values() {
    let unknown = error(
        &GOOD.replace("method = \"wcsph\"", "method = \"wcsph\"\nc1 = 3.0"),
        &[],
    );
    assert!(
        unknown.contains("bad.toml")
            && unknown.contains("line 7")
            && unknown.contains("`c1`")
            && unknown.contains("`c0`"),
        "{unknown}"
    );
    let method = error(&GOOD.replace("\"wcsph\"", "\"sph\""), &[]);
    assert!(
        method.contains("line 6") && method.contains("`sph`") && method.contains("`wcsph`, `edac`"),
        "{method}"
    );
    let kernel = error(&format!("kernel = \"gauss\"\n{GOOD}"), &[]);
    assert!(
        kernel.contains("gauss") && kernel.contains("wendland-c2"),
        "{kernel}"
    );
    let syntax = error(&GOOD.replace("t_end = 0.1", "t_end = "), &[]);
    assert!(syntax.contains("line 4"), "{syntax}");
    let missing = error(&GOOD.replace("spacing = 0.1\n", ""), &[]);
    assert!(missing.contains("spacing"), "{missing}");
    let negative = error(&GOOD.replace("spacing = 0.1", "spacing = -0.1"), &[]);
    assert!(
        negative.contains("`spacing` must be a positive number"),
        "{negative}"
    );
    let both = error(
        &GOOD.replace(
            "[[walls]]\n",
            "[[walls]]\nsolid = { ball = { center = [0.0, 0.0], radius = 0.1 } }\n",
        ),
        &[],
    );
    assert!(both.contains("one of `around`"), "{both}");
}

#[test]
fn set_overrides_a_key_and_refuses_an_unknown_one() {
    let path = Path::new("good.toml");
    let sets = |s: &[&str]| s.iter().map(|x| x.to_string()).collect::<Vec<_>>();
    let source = SceneSource::parse(
        GOOD,
        path,
        &sets(&["fluid.c0=30", "walls.0.layers=3", "fluid.method=edac"]),
    )
    .unwrap();
    assert_eq!(source.file.fluid.c0, Some(30.0));
    assert_eq!(source.file.walls[0].layers, 3);
    assert_eq!(source.file.fluid.method, sph::scenes::tank::Scheme::Edac);
    let built = build::<f64, 2, WendlandC2>(&source, 1.0).unwrap();
    assert_eq!(built.setup.sound_speed, 30.0);
    assert_eq!(built.scene.system(0).len(), 50);
    // A set adds a key the file lacks.
    let without_end = GOOD.replace("t_end = 0.1\n", "");
    assert!(SceneSource::parse(&without_end, path, &[]).is_err());
    let source = SceneSource::parse(&without_end, path, &sets(&["t_end=0.2"])).unwrap();
    assert_eq!(source.file.t_end, 0.2);
    let unknown = error(GOOD, &["fluid.c1=30"]);
    assert!(
        unknown.contains("fluid.c1=30") && unknown.contains("`c0`"),
        "{unknown}"
    );
    let index = error(GOOD, &["walls.4.layers=3"]);
    assert!(index.contains("no entry 4"), "{index}");
    let form = error(GOOD, &["fluid.c0"]);
    assert!(form.contains("KEY=VALUE"), "{form}");
    // Walls filled over the fluid are refused, naming both particles.
    let overlapping = GOOD.replace(
        "around = { box = { lower = [0.0, 0.0], upper = [2.0, 1.0] } }\nlayers = 2",
        "solid = { box = { lower = [0.5, 0.0], upper = [2.0, 1.0] } }",
    );
    let source = SceneSource::parse(&overlapping, path, &[]).unwrap();
    let err = build::<f64, 2, WendlandC2>(&source, 1.0)
        .err()
        .unwrap()
        .to_string();
    assert!(err.contains("overlaps the walls"), "{err}");
    // A shape of the wrong dimension names its key.
    let source = SceneSource::parse(
        GOOD,
        path,
        &sets(&["fluid.geometry={ ball = { center = [0.0, 0.0, 0.0], radius = 0.2 } }"]),
    )
    .unwrap();
    let err = build::<f64, 2, WendlandC2>(&source, 1.0)
        .err()
        .unwrap()
        .to_string();
    assert!(
        err.contains("`fluid.geometry`") && err.contains("3 coordinates"),
        "{err}"
    );
}

/// The run flags at their defaults.
#[derive(clap::Parser)]
struct Flags {
    #[command(flatten)]
    run: sph::cli::RunArgs,
}

#[test]
fn the_3d_case_builds_its_stl_obstacle() {
    use sph::geometry::{fill, Lattice, Polygon};
    let source = SceneSource::load(&scene_file("dam_break_obstacle_3d.toml"), &[]).unwrap();
    let flags = <Flags as clap::Parser>::parse_from(["t"]);
    let lines = sph::scene_file::check::<f64, 3, WendlandC2>(&source, &flags.run).unwrap();
    println!("{}", lines.join("\n"));
    assert!(
        lines
            .iter()
            .any(|l| l.contains("system `fluid`: 3000 particles")),
        "{lines:?}"
    );
    // The cylinder from its STL holds the lattice columns inside its 24-sided section (as
    // the 2D polygon test finds them) times the 12 layers below its top at z = 0.25.
    let cylinder = lines.iter().find(|l| l.starts_with("  walls 1:")).unwrap();
    let n: usize = cylinder["  walls 1: ".len()..]
        .split(' ')
        .next()
        .unwrap()
        .parse()
        .unwrap();
    let section: Vec<[f64; 2]> = (0..24)
        .map(|i| {
            let a = 2.0 * std::f64::consts::PI * i as f64 / 24.0;
            [0.5 + 0.06 * a.cos(), 0.2 + 0.06 * a.sin()]
        })
        .collect();
    let columns = fill::<f64, 2>(&Polygon::new(section).unwrap(), Lattice::new(0.02).unwrap())
        .unwrap()
        .len();
    assert_eq!(
        n,
        columns * 12,
        "{n} particles in the cylinder, {columns} columns"
    );
}

/// The column at rest (20 particles per metre of depth, 0.2 s) measured from its file: the
/// pressure at mid-depth is rho0 g H / 2, the surface is at H, and the tank carries the
/// water's weight, rho0 g H W per metre, straight down.
#[test]
fn the_measurements_of_a_column_at_rest_match_hydrostatics() {
    let out = std::env::temp_dir().join(format!("sph-measure-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&out);
    let text = std::fs::read_to_string(scene_file("hydrostatic_water_column_2d.toml")).unwrap()
        + r#"
[[probes]]
name = "gauges"
fields = ["p", "v"]
points = { middle = [0.5, 0.5] }
lines = [{ name = "up", from = [0.5, 0.0], to = [0.5, 1.2], points = 13 }]
every = 0.05

[[surface]]
name = "height"
stations = [[0.25], [0.5], [0.75]]
every = 0.05

[[forces]]
name = "on_tank"
every = 0.05
"#;
    let path = scene_file("hydrostatic_water_column_2d.toml");
    let sets = ["spacing=0.05", "t_end=0.2", "kernel=\"wendland-c2\""].map(String::from);
    let source = SceneSource::parse(&text, &path, &sets).unwrap();
    let dir = out.display().to_string();
    let flags = <Flags as clap::Parser>::parse_from(["t", "--quiet", "--out", &dir]);
    let lines = sph::scene_file::check::<f64, 2, WendlandC2>(&source, &flags.run).unwrap();
    assert!(
        lines
            .iter()
            .any(|l| l.contains("force `on_tank` of `fluid` on `wall`")),
        "{lines:?}"
    );
    sph::scene_file::run::<f64, 2, WendlandC2>(&source, &flags.run).unwrap();
    // The force of the walls on the fluid: walls have no velocity of their own to take
    // it from, and that is refused when the scene is checked, before a run.
    let backwards = text.clone() + "on = \"fluid\"\nby = \"wall\"\n";
    let source = SceneSource::parse(&backwards, &path, &sets).unwrap();
    let e = sph::scene_file::check::<f64, 2, WendlandC2>(&source, &flags.run)
        .err()
        .unwrap()
        .to_string();
    assert!(
        e.contains("[[forces]] `on_tank`") && e.contains("`wall` has no velocity"),
        "{e}"
    );

    let table = |name: &str| -> (Vec<String>, Vec<Vec<f64>>) {
        let text = std::fs::read_to_string(out.join(name)).unwrap();
        let mut lines = text.lines();
        let header = lines.next().unwrap().split(',').map(String::from).collect();
        let rows = lines
            .map(|l| l.split(',').map(|v| v.parse().unwrap()).collect())
            .collect();
        (header, rows)
    };
    let (rho0, g, depth, width) = (1000.0, 9.81, 1.0, 1.0);

    let (header, rows) = table("gauges_points.csv");
    assert_eq!(header, ["time", "middle.p", "middle.v_x", "middle.v_y"]);
    assert_eq!(rows.len(), 5, "samples at 0, 0.05, .. 0.2 s");
    let last = rows.last().unwrap();
    // The column's acoustic sloshing after its start (c0 = 20 sqrt(g H)) moves the
    // pressure by a few per cent.
    let p = last[1] / (rho0 * g * depth / 2.0);
    println!("pressure at mid-depth / (rho0 g H / 2): {p}");
    assert!((p - 1.0).abs() < 0.05, "{p}");

    let (header, rows) = table("gauges_up.csv");
    assert_eq!(
        header,
        ["time", "s", "x", "y", "p", "v_x", "v_y", "kernel_sum"]
    );
    assert_eq!(rows.len(), 5 * 13);
    let top = rows.last().unwrap();
    assert!(top[4].is_nan() && top[7] == 0.0, "1.2 m is dry: {top:?}");

    let (_, rows) = table("height.csv");
    for h in &rows.last().unwrap()[1..] {
        // Half a spacing: the lattice's top row is at H - dp / 2.
        println!("surface height: {h}");
        assert!((h - depth).abs() < 0.025, "{h}");
    }

    let (header, rows) = table("on_tank.csv");
    assert_eq!(header, ["time", "f_x", "f_y"]);
    let weight = rho0 * g * depth * width;
    for row in &rows {
        println!(
            "force on the tank at t = {}: {:?} / weight",
            row[0],
            [row[1] / weight, row[2] / weight]
        );
    }
    let last = rows.last().unwrap();
    assert!(last[1].abs() < 0.01 * weight, "{last:?}");
    assert!((last[2] / -weight - 1.0).abs() < 0.05, "{last:?}");
    let _ = std::fs::remove_dir_all(&out);
}
