//! Scene files (`sph::scene_file`, `sph run SCENE.toml`): the shipped dam break is the
//! example's scene, bit for bit, before and after steps; a malformed file gets an error
//! with its line, its key and what is allowed; `--set` overrides a key; the 3D case with
//! an STL obstacle builds from its files.

use sph::integrators::{Integrator, StepSize};
use sph::methods::kernels::WendlandC2;
use sph::scene_file::{build, SceneSource};
use sph::{Kernel, Real, Scene};
use std::path::{Path, PathBuf};

fn scene_file(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("scenes")
        .join(name)
}

/// Every allocated per-particle field of every system, as bits.
fn state<T: Real, const D: usize, K: Kernel>(scene: &Scene<T, D, K>) -> Vec<(String, Vec<u64>)> {
    let mut out = Vec::new();
    for i in 0..scene.system_count() {
        let sys = scene.system(i);
        for (k, f) in sys.fields().iter().enumerate() {
            if f.per_particle() && sys.is_allocated(k) {
                let bits = sys
                    .field_data(k)
                    .as_reals()
                    .iter()
                    .map(|v| v.f64().to_bits())
                    .collect();
                out.push((format!("{}.{}", scene.name(i), f.name), bits));
            }
        }
    }
    out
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
