//! Scene files (`sph::scene_file`, `sph run SCENE.toml`): the shipped dam break is the
//! example's scene, bit for bit, before and after steps; a malformed file gets an error
//! with its line, its key and what is allowed; `--set` overrides a key; the 3D case with
//! an STL obstacle builds from its files; the granular files are the DEM examples' runs,
//! bit for bit, and the beam's file the TLSPH example's, to rounding; a structure in a
//! file is coupled to its fluid (a light block rises, a heavy one sinks); the viscous
//! flows' files (periodic, a moving lid) are the examples' scenes, bit for bit.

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
/// particles with the same fields, and stay the same, bit for bit, over `t` seconds of
/// steps.
fn same_as_example<K: Kernel>(
    file: &str,
    mut example: sph::Scene<f64, 2, K>,
    t: f64,
) -> sph::Scene<f64, 2, K> {
    let source = SceneSource::load(&scene_file(file), &[]).unwrap();
    let mut from_file = build::<f64, 2, K>(&source, source.file.h_over_dp.unwrap_or(1.0)).unwrap();
    // As a run prepares it (the plate's setup leaves that to the run).
    example.prepare().unwrap();
    assert_eq!(
        from_file.scene.describe(),
        example.describe(),
        "{file}: the passes differ"
    );
    assert_eq!(from_file.scene.system_count(), example.system_count());
    for i in 0..example.system_count() {
        assert_eq!(
            from_file.scene.system(i).len(),
            example.system(i).len(),
            "{file}: the particle counts differ"
        );
    }
    same_state(file, "initially", &from_file.scene, &example);
    for scene in [&mut from_file.scene, &mut example] {
        sph::driver::run(
            scene,
            Integrator::CarpenterKennedy2N54,
            StepSize::cfl(0.9),
            t,
            &mut [],
        )
        .unwrap();
    }
    same_state(file, &format!("after {t} s"), &from_file.scene, &example);
    from_file.scene
}

/// The two scenes' states are the same, bit for bit; else the first field and particle
/// where they differ.
fn same_state<K: Kernel>(
    file: &str,
    when: &str,
    a: &sph::Scene<f64, 2, K>,
    b: &sph::Scene<f64, 2, K>,
) {
    let (a, b) = (state(a), state(b));
    for ((name, x), (other, y)) in a.iter().zip(&b) {
        assert_eq!(name, other, "{file}: the fields differ");
        if let Some(i) = (0..x.len()).find(|&i| x.get(i) != y.get(i)) {
            panic!(
                "{file}, {when}: `{name}` differs at {i}: {:e} from the file, {:e} in the example",
                f64::from_bits(x[i]),
                y.get(i).map_or(f64::NAN, |v| f64::from_bits(*v))
            );
        }
        assert_eq!(
            x.len(),
            y.len(),
            "{file}, {when}: `{name}` has other lengths"
        );
    }
    let names = |s: &[(String, Vec<u64>)]| s.iter().map(|f| f.0.clone()).collect::<Vec<_>>();
    assert_eq!(names(&a), names(&b), "{file}, {when}: the fields differ");
}

#[test]
fn the_shipped_tank_files_are_the_examples_scenes_bit_for_bit() {
    use sph::examples::{dam_break_2d, hydrostatic_water_column_2d};
    use sph::methods::kernels::QuinticSpline;
    use sph::scenes::tank::TankSetup;
    let dam = <dam_break_2d::Cli as clap::Parser>::parse_from(["dam_break_2d"]);
    let setup = TankSetup::dam_break(dam.tank.particles_per_height);
    let example = dam.tank.apply(setup).unwrap().build::<f64, WendlandC2>();
    same_as_example("dam_break_2d.toml", example.unwrap().scene, 0.01);
    let column = <hydrostatic_water_column_2d::Cli as clap::Parser>::parse_from(["column"]);
    let setup = TankSetup::hydrostatic(column.tank.particles_per_height);
    let example = column
        .tank
        .apply(setup)
        .unwrap()
        .build::<f64, QuinticSpline>();
    same_as_example(
        "hydrostatic_water_column_2d.toml",
        example.unwrap().scene,
        0.01,
    );
}

/// The shipped viscous flows (`[flow]`, periodic axes, a moving lid) are the examples'
/// scenes at their default flags, bit for bit, before and after 0.02 s of steps.
#[test]
fn the_shipped_flow_files_are_the_examples_scenes_bit_for_bit() {
    use clap::Parser;
    use sph::examples::{channel_flow_2d, lid_driven_cavity_2d, taylor_green_vortex_2d};
    use sph::methods::kernels::QuinticSpline;
    use sph::scenes::{cavity::CavitySetup, channel::ChannelSetup, taylor_green};
    let cli = taylor_green_vortex_2d::Cli::parse_from(["tgv"]);
    let mut tgv = taylor_green::TaylorGreenSetup::new(cli.flow.particles_per_side);
    tgv.reynolds = cli.flow.reynolds;
    tgv.model = cli.flow.model.parse().unwrap();
    let tgv = tgv.build::<f64, QuinticSpline>().unwrap().scene;
    same_as_example("taylor_green_vortex_2d.toml", tgv, 0.02);
    let cli = channel_flow_2d::Cli::parse_from(["channel"]);
    let mut channel = ChannelSetup::new(cli.particles_across);
    channel.reynolds = cli.reynolds;
    channel.model = cli.model.parse().unwrap();
    let channel = channel.build::<f64, QuinticSpline>().unwrap().scene;
    same_as_example("channel_flow_2d.toml", channel, 0.02);
    let cli = lid_driven_cavity_2d::Cli::parse_from(["cavity"]);
    let mut cavity = CavitySetup::new(cli.flow.particles_per_side);
    cavity.reynolds = cli.flow.reynolds;
    cavity.model = cli.flow.model.parse().unwrap();
    let cavity = cavity.build::<f64, QuinticSpline>().unwrap().scene;
    same_as_example("lid_driven_cavity_2d.toml", cavity, 0.02);
}

/// The shipped open channels and vortex street (`[[open_boundaries]]`) are the examples'
/// scenes at their default flags, bit for bit, before and after steps in which particles
/// came in through the inflow's face and went out through the outflow's.
#[test]
fn the_shipped_open_boundary_files_are_the_examples_scenes_bit_for_bit() {
    use clap::Parser;
    use sph::examples::{pipe_flow_2d, poiseuille_flow_2d, vortex_street_2d};
    use sph::methods::kernels::QuinticSpline;
    use sph::scenes::open_channel::Inflow;
    let crossed = |file: &str, scene: &sph::Scene<f64, 2, QuinticSpline>| {
        let (inflow, outflow) = (scene.flux(0), scene.flux(1));
        assert!(
            inflow.particles_in > 0 && outflow.particles_out > 0,
            "{file}: no particle crossed a face ({inflow:?}, {outflow:?}): run longer"
        );
    };
    let cli = poiseuille_flow_2d::Cli::parse_from(["poiseuille"]);
    let setup = cli.channel.setup(Inflow::Parabolic);
    let example = setup.build::<f64, QuinticSpline>().unwrap().scene;
    let file = "poiseuille_flow_2d.toml";
    crossed(file, &same_as_example(file, example, 0.05));
    let cli = pipe_flow_2d::Cli::parse_from(["pipe"]);
    let setup = cli.channel.setup(Inflow::Uniform);
    let example = setup.build::<f64, QuinticSpline>().unwrap().scene;
    let file = "pipe_flow_2d.toml";
    crossed(file, &same_as_example(file, example, 0.05));
    let cli = vortex_street_2d::Cli::parse_from(["vortex"]);
    let example = vortex_street_2d::setup(&cli);
    let example = example.build::<f64, QuinticSpline>().unwrap().scene;
    let file = "vortex_street_2d.toml";
    crossed(file, &same_as_example(file, example, 0.01));
}

/// The elastic plate's file is `elastic_plate_2d`'s scene at its default flags, to
/// rounding: the example places its particles at x0 + i dp, the file's lattice at
/// (i + 1/2) dp. The same passes and particles; every field within 1e-13 of its largest
/// magnitude at the start (measured: the places 2e-16, the plate's kernel correction,
/// computed from them, 7e-15); after 100 steps the places within 1e-12 (measured 1e-15)
/// and every field within 1e-5 (measured 6e-7, the plate's acceleration: a small sum of
/// large, nearly balanced forces, whose rounding shows most). A wrong damping, sound speed
/// or coupling is off by far more.
#[test]
fn the_elastic_plate_file_is_the_examples_to_rounding() {
    use sph::examples::elastic_plate_2d;
    let cli = <elastic_plate_2d::Cli as clap::Parser>::parse_from(["plate"]);
    let setup = elastic_plate_2d::setup(&cli, cli.particles_thick[0]);
    let mut example = setup.build::<f64, WendlandC2>().unwrap().scene;
    example.prepare().unwrap();
    let source = SceneSource::load(&scene_file("elastic_plate_2d.toml"), &[]).unwrap();
    let h_over_dp = source.file.h_over_dp.unwrap();
    let mut from_file = build::<f64, 2, WendlandC2>(&source, h_over_dp).unwrap();
    assert_eq!(
        from_file.scene.describe(),
        example.describe(),
        "the passes differ"
    );
    let within = |when: &str, gaps: &[(String, f64)], fields: &str, tol: f64| {
        for (name, gap) in gaps {
            let place = name.ends_with(".x") || name.ends_with(".x0");
            if fields == "every" || place {
                assert!(
                    gap < &tol,
                    "{when}: `{name}` differs by {gap:.1e} of its largest"
                );
            }
        }
    };
    let start = relative_gaps("at the start", &from_file.scene, &example);
    within("at the start", &start, "every", 1e-13);
    // 100 steps of the first step size.
    let t = 100.0 * 3.657e-6;
    for scene in [&mut from_file.scene, &mut example] {
        let (ck, cfl) = (Integrator::CarpenterKennedy2N54, StepSize::cfl(0.9));
        sph::driver::run(scene, ck, cfl, t, &mut []).unwrap();
    }
    let after = relative_gaps("after 100 steps", &from_file.scene, &example);
    within("after 100 steps", &after, "places", 1e-12);
    within("after 100 steps", &after, "every", 1e-5);
}

/// A structure's own `spacing` and `h_over_dp` make its lattice, masses and smoothing
/// length; `damping` and `moving_wall` are refused where they cannot act.
#[test]
fn a_structure_takes_its_own_spacing_and_smoothing_length() {
    let path = scene_file("elastic_plate_2d.toml");
    let sets = [
        "structures.0.spacing=0.008333333333333333",
        "structures.0.h_over_dp=2.0",
    ];
    let sets: Vec<String> = sets.iter().map(|s| s.to_string()).collect();
    let source = SceneSource::load(&path, &sets).unwrap();
    let built = build::<f64, 2, WendlandC2>(&source, source.file.h_over_dp.unwrap()).unwrap();
    let plate = built.structures[0];
    // Twice as fine: 132 columns (1.1 m) by 6 rows (0.05 m), each of a volume dp^2.
    assert_eq!(built.scene.system(plate).len(), 132 * 6);
    let volume = built.scene.field(plate, "vol").unwrap();
    let dp: f64 = 0.008333333333333333;
    assert_eq!(volume.get(0, 0), dp * dp);
    assert_eq!(built.scene.smoothing_length(plate), 2.0 * dp);
    let text = std::fs::read_to_string(&path).unwrap();
    let error = |sets: &[&str]| build_error(&text, &path, sets);
    let negative = error(&["structures.0.damping=-1.0"]);
    assert!(negative.contains("zero or positive"), "{negative}");
    let coarse = error(&["structures.0.spacing=0.0"]);
    assert!(coarse.contains("must be a positive number"), "{coarse}");
    let beam = scene_file("oscillating_beam_2d.toml");
    let dry = build_error(
        &std::fs::read_to_string(&beam).unwrap(),
        &beam,
        &["structures.0.moving_wall=false"],
    );
    assert!(dry.contains("has no fluid"), "{dry}");
}

/// Each field's largest difference between the two scenes over its largest magnitude
/// (the particles in the same order), printed.
fn relative_gaps<K: Kernel>(
    when: &str,
    a: &sph::Scene<f64, 2, K>,
    b: &sph::Scene<f64, 2, K>,
) -> Vec<(String, f64)> {
    let (a, b) = (state(a), state(b));
    let names = |s: &[(String, Vec<u64>)]| s.iter().map(|f| f.0.clone()).collect::<Vec<_>>();
    assert_eq!(names(&a), names(&b), "{when}: the fields differ");
    let value = |bits: &u64| f64::from_bits(*bits);
    let gaps: Vec<(String, f64)> = a
        .iter()
        .zip(&b)
        .map(|((name, x), (_, y))| {
            assert_eq!(x.len(), y.len(), "{when}: `{name}` has other lengths");
            let scale = y.iter().map(|v| value(v).abs()).fold(0.0, f64::max);
            let gap = x
                .iter()
                .zip(y)
                .map(|(p, q)| (value(p) - value(q)).abs())
                .fold(0.0, f64::max);
            (name.clone(), if scale > 0.0 { gap / scale } else { gap })
        })
        .collect();
    let shown: Vec<String> = gaps.iter().map(|(n, g)| format!("{n} {g:.1e}")).collect();
    println!("{when}: {}", shown.join(", "));
    gaps
}

/// The shipped granular files are the DEM examples' scenes at their default flags: the
/// same grains, walls and passes, and the same state, bit for bit, after 60 steps.
#[test]
fn the_shipped_grain_files_are_the_examples_scenes_bit_for_bit() {
    use sph::examples::{dem_collapsing_column_3d as column, dem_rectangular_tank_2d as tank};
    use sph::scenes::granular::step_size;
    use sph::scenes::granular_cases::{ColumnSetup, Granular, RockTankSetup};
    fn same<const D: usize>(file: &str, mut example: Granular<f64, D, WendlandC2>) {
        let source = SceneSource::load(&scene_file(file), &[]).unwrap();
        let mut from_file = build::<f64, D, WendlandC2>(&source, 1.0).unwrap();
        example.scene.prepare().unwrap();
        assert_eq!(
            from_file.scene.describe(),
            example.scene.describe(),
            "{file}: the passes differ"
        );
        assert_eq!(from_file.contact.unwrap().0, example.contact_time, "{file}");
        assert!(
            state(&from_file.scene) == state(&example.scene),
            "{file}: the initial states differ"
        );
        let example_step = step_size(example.contact_time, 30.0);
        let file_step = from_file.step_size(0.9);
        let t = 60.0 * example.contact_time / 30.0;
        for (scene, step) in [
            (&mut from_file.scene, file_step),
            (&mut example.scene, example_step),
        ] {
            sph::driver::run(scene, Integrator::VerletKdk, step, t, &mut []).unwrap();
        }
        assert!(
            state(&from_file.scene) == state(&example.scene),
            "{file}: the runs differ after {t} s"
        );
    }
    let rocks = <tank::Cli as clap::Parser>::parse_from(["tank"]);
    let mut setup = RockTankSetup::default();
    setup.material = rocks.dem.material(setup.material).unwrap();
    same("dem_rectangular_tank_2d.toml", setup.build().unwrap());
    let col = <column::Cli as clap::Parser>::parse_from(["column"]);
    let mut setup = ColumnSetup::default();
    setup.material = col.dem.material(setup.material).unwrap();
    same("dem_collapsing_column_3d.toml", setup.build().unwrap());
}

/// The single grain's file is `dem_impact`'s scene at its default flags, bit for bit:
/// the same grain, floor, passes and contact time, and the same state after the impact,
/// the grain on its way up at the restitution's speed (to 5 %).
#[test]
fn the_impact_file_is_the_examples_impact_bit_for_bit() {
    use sph::examples::dem_impact;
    use sph::scenes::granular::step_size;
    let cli = <dem_impact::Cli as clap::Parser>::parse_from(["impact"]);
    let setup = dem_impact::setup(&cli).unwrap();
    let mut example = setup.build::<f64, 2, WendlandC2>().unwrap();
    example.scene.prepare().unwrap();
    let file = "dem_impact.toml";
    let source = SceneSource::load(&scene_file(file), &[]).unwrap();
    let mut from_file = build::<f64, 2, WendlandC2>(&source, 1.0).unwrap();
    assert_eq!(from_file.scene.describe(), example.scene.describe());
    assert_eq!(from_file.contact.unwrap().0, example.contact_time);
    same_state(file, "initially", &from_file.scene, &example.scene);
    let t = source.file.t_end;
    let steps = [
        from_file.step_size(0.9),
        step_size(example.contact_time, cli.dem.steps_per_contact),
    ];
    for (scene, step) in [&mut from_file.scene, &mut example.scene]
        .into_iter()
        .zip(steps)
    {
        sph::driver::run(scene, Integrator::VerletKdk, step, t, &mut []).unwrap();
    }
    same_state(
        file,
        &format!("after {t} s"),
        &from_file.scene,
        &example.scene,
    );
    // e = 0.5 to 5 % (measured 0.487: at 30 steps a contact the rebound's speed depends
    // on where the steps fall in it).
    let up = from_file.scene.get(example.grains).v[0][1] / cli.speed;
    assert!(
        (up / 0.5 - 1.0).abs() < 0.05,
        "the grain rebounds at {up} of its speed"
    );
}

/// The beam's file is `oscillating_beam_2d`'s scene at its default 5 particles across:
/// the same particles (to rounding: the example places them at i dp, the file's lattice
/// at origin + (i + 1/2) dp), the same clamp and passes, and the same motion over 0.02 s
/// (150 steps), to 1e-12 m where the beam has moved some 1e-4 m.
#[test]
fn the_beam_file_is_the_examples_beam() {
    use sph::methods::tlsph::TlsphSolid;
    use sph::scenes::beam::BeamSetup;
    let source = SceneSource::load(&scene_file("oscillating_beam_2d.toml"), &[]).unwrap();
    let mut from_file =
        build::<f64, 2, WendlandC2>(&source, source.file.h_over_dp.unwrap_or(1.0)).unwrap();
    let mut example = BeamSetup::new(5).build::<f64, WendlandC2>().unwrap();
    example.scene.prepare().unwrap();
    assert_eq!(from_file.scene.describe(), example.scene.describe());
    // Each particle's (reference place, place, free), in the order of the reference places.
    let particles = |scene: &sph::Scene<f64, 2, WendlandC2>, i: usize| {
        let s: &TlsphSolid<f64, 2> = scene.get(scene.handle(i).unwrap());
        let mut p: Vec<([f64; 2], [f64; 2], f64)> = (0..s.x.len())
            .map(|k| ([s.x0[k][0], s.x0[k][1]], [s.x[k][0], s.x[k][1]], s.free[k]))
            .collect();
        p.sort_by(|a, b| {
            let key = |q: &[f64; 2]| ((q[0] / 1e-6).round() as i64, (q[1] / 1e-6).round() as i64);
            key(&a.0).cmp(&key(&b.0))
        });
        p
    };
    let compare = |when: &str,
                   tol: f64,
                   file: &[([f64; 2], [f64; 2], f64)],
                   ex: &[([f64; 2], [f64; 2], f64)]| {
        assert_eq!(file.len(), ex.len(), "the particle counts differ");
        let mut worst = 0.0_f64;
        for (a, b) in file.iter().zip(ex) {
            assert!(
                (a.0[0] - b.0[0]).abs() < 1e-15 && (a.0[1] - b.0[1]).abs() < 1e-15,
                "{a:?} {b:?}"
            );
            assert_eq!(a.2, b.2, "the clamp differs at {:?}", a.0);
            worst = worst
                .max((a.1[0] - b.1[0]).abs())
                .max((a.1[1] - b.1[1]).abs());
        }
        println!("{when}: the largest distance is {worst:.3e} m");
        assert!(worst < tol, "{when}: the particles are {worst:.3e} m apart");
    };
    let file_index = from_file.structures[0];
    let before = particles(&from_file.scene, file_index);
    assert_eq!(
        before.iter().filter(|p| p.2 == 0.0).count(),
        294,
        "the clamped particles"
    );
    compare(
        "at the start",
        1e-15,
        &before,
        &particles(&example.scene, example.solid),
    );
    for scene in [&mut from_file.scene, &mut example.scene] {
        sph::driver::run(
            scene,
            Integrator::CarpenterKennedy2N54,
            StepSize::cfl(0.9),
            0.02,
            &mut [],
        )
        .unwrap();
    }
    let after = particles(&from_file.scene, file_index);
    let tip = after
        .iter()
        .map(|p| (p.1[1] - p.0[1]).abs())
        .fold(0.0, f64::max);
    assert!(tip > 1e-5, "the beam has not moved: {tip:.3e} m");
    compare(
        "after 0.02 s",
        1e-12,
        &after,
        &particles(&example.scene, example.solid),
    );
}

/// A block (TLSPH) in water (WCSPH) from a file, in a tank of repulsive walls: the water
/// pushes on it, so a block half as dense as the water rises and one twice as dense
/// sinks over the first 0.15 s; a structure in an EDAC or a summation-density fluid, one
/// named as another system and grains beside a fluid are refused.
#[test]
fn a_files_structure_is_coupled_to_its_fluid() {
    use sph::methods::tlsph::TlsphSolid;
    let text = r#"
dimension = 2
spacing = 0.02
t_end = 0.15
[fluid]
method = "wcsph"
geometry = { difference = [
    { box = { lower = [0.0, 0.0], upper = [0.4, 0.4] } },
    { box = { lower = [0.14, 0.14], upper = [0.26, 0.26] } },
] }
[[walls]]
model = "repulsive"
around = { box = { lower = [0.0, 0.0], upper = [0.4, 0.8] } }
[[structures]]
name = "block"
geometry = { box = { lower = [0.14, 0.14], upper = [0.26, 0.26] } }
density = 500.0
young = 1e6
poisson = 0.3
"#;
    let path = Path::new("block.toml");
    let mean_rise = |density: &str| {
        let sets = vec![format!("structures.0.density={density}")];
        let source = SceneSource::parse(text, path, &sets).unwrap();
        let mut built = build::<f64, 2, WendlandC2>(&source, 1.0).unwrap();
        let passes = built.scene.describe().join("\n");
        assert!(
            passes.contains("fluid_pressure_on_structure") && passes.contains("repulsive"),
            "{passes}"
        );
        let walls = sph::setups::box_faces::<f64, 2>(0.4, 0.8, 0.02 / 3.0).unwrap();
        assert_eq!(built.scene.system(built.wall.unwrap()).len(), walls.len());
        let i = built.structures[0];
        let y0: f64 = built.scene.positions(i).iter().map(|x| x[1]).sum();
        sph::driver::run(
            &mut built.scene,
            Integrator::CarpenterKennedy2N54,
            StepSize::cfl(0.9),
            0.15,
            &mut [],
        )
        .unwrap();
        let s: &TlsphSolid<f64, 2> = built.scene.get(built.scene.handle(i).unwrap());
        let y1: f64 = s.x.iter().map(|x| x[1]).sum();
        (y1 - y0) / s.x.len() as f64
    };
    let (light, heavy) = (mean_rise("500.0"), mean_rise("2000.0"));
    println!("in 0.15 s the light block rose {light:.3e} m, the heavy one {heavy:.3e} m");
    // Weight and buoyancy, with the water's added mass (about the displaced mass for a
    // square), accelerate the light block (rho = 500) up at about g / 3 and the heavy one
    // (rho = 2000) down at about g / 3: 37 mm each in 0.15 s, the heavy one's less, as it
    // first bounces on the water's compressibility (c0 = 20 sqrt(g H)) for some 0.05 s
    // (about 16 mm). Measured: +33 mm and -19 mm.
    assert!(light > 0.01 && heavy < -0.005, "{light} {heavy}");
    let refused = |sets: &[&str]| build_error(text, path, sets);
    let edac = refused(&["fluid.method=edac"]);
    assert!(edac.contains("couple to a `wcsph` fluid only"), "{edac}");
    let summation = refused(&["fluid.density=summation"]);
    assert!(summation.contains("continuity density"), "{summation}");
    let taken = refused(&["structures.0.name=fluid"]);
    assert!(taken.contains("the name `fluid` is taken"), "{taken}");
    let beside = refused(&[
        "grains={ radius = 0.01, density = 2500.0, stiffness = 1e4, geometry = { box = { lower = [0.0, 0.5], upper = [0.1, 0.6] } }, walls = { lower = [0.0, 0.0], upper = [0.4, 0.8], faces = [\"y-\"] } }",
    ]);
    assert!(beside.contains("share no scene"), "{beside}");
}

/// A granular file's errors: a wall face that is no face names the allowed ones.
#[test]
fn a_granular_files_errors_name_what_is_allowed() {
    let text = std::fs::read_to_string(scene_file("dem_rectangular_tank_2d.toml")).unwrap();
    let path = scene_file("dem_rectangular_tank_2d.toml");
    let face = build_error(&text, &path, &["grains.walls.faces=[\"x-\", \"z+\"]"]);
    assert!(
        face.contains("unknown face `z+`") && face.contains("`y+`"),
        "{face}"
    );
    let linear = text.replace("stiffness = 5e6", "");
    let stiffness = build_error(&linear, &path, &[]);
    assert!(
        stiffness.contains("`grains.stiffness` is needed"),
        "{stiffness}"
    );
    // A key of the other contact law, or of SPH, is refused rather than left unused.
    let refused = |set: &str| build_error(&text, &path, &[set]);
    let hertz = refused("grains.contact=hertz");
    assert!(hertz.contains("is the linear law's"), "{hertz}");
    let young = refused("grains.young=1e7");
    assert!(young.contains("are Hertz's"), "{young}");
    let smoothing = refused("h_over_dp=1.2");
    assert!(
        smoothing.contains("do not apply to [grains]"),
        "{smoothing}"
    );
    let both = refused("grains.impact_speed=1.0");
    assert!(both.contains("give one"), "{both}");
    let same = refused("grains.walls.name=grains");
    assert!(same.contains("give each its own"), "{same}");
}

/// The plate's file (a structure from a particle file with its initial velocities) is
/// the example's plate at its default flags, bit for bit, before and after 0.005 s.
#[test]
fn the_plate_file_is_the_examples_plate_bit_for_bit() {
    use clap::Parser;
    use sph::examples::oscillating_plate_2d;
    use sph::scenes::plate::PlateSetup;
    let cli = oscillating_plate_2d::Cli::parse_from(["plate"]);
    let mut setup = PlateSetup::new(cli.particles_across, cli.velocity_factor[0]);
    setup.hourglass = cli.hourglass;
    setup.cell_centred = cli.cell_centred;
    let example = setup.build::<f64, WendlandC2>().unwrap().scene;
    same_as_example("oscillating_plate_2d.toml", example, 0.005);
}

/// The elliptic drop's file (a fluid with no walls, its velocities and pressures from a
/// particle file) is the example's drop at its default flags, bit for bit, before and
/// after 2e-4 s (about 40 steps).
#[test]
fn the_drop_file_is_the_examples_drop_bit_for_bit() {
    use clap::Parser;
    use sph::examples::elliptic_drop_2d;
    use sph::scenes::elliptic_drop::EllipticDropSetup;
    let cli = elliptic_drop_2d::Cli::parse_from(["drop"]);
    let mut setup = EllipticDropSetup::new(cli.particles_per_radius);
    setup.diffusion = cli.diffusion;
    setup.delta = cli.delta;
    setup.alpha = cli.alpha;
    let example = setup.build::<f64, WendlandC2>().unwrap().scene;
    same_as_example("elliptic_drop_2d.toml", example, 2e-4);
}

/// A viscous flow's file refuses what does not apply to it, a periodic box that leaves a
/// particle out or holds a structure, pressures that leave no density and a clamped
/// particle that moves, naming the key and what to write instead.
#[test]
fn a_flows_errors_name_what_is_allowed() {
    let path = scene_file("channel_flow_2d.toml");
    let text = std::fs::read_to_string(&path).unwrap();
    let built = |sets: &[&str]| build_error(&text, &path, sets);
    let gravity = built(&["gravity=9.81"]);
    assert!(gravity.contains("`flow.body_force = [...]`"), "{gravity}");
    let axis = built(&["periodic.axes=[\"w\"]"]);
    assert!(axis.contains("`x`, `y`, `z`"), "{axis}");
    let outside = built(&["periodic.upper=[0.4, 2.4]"]);
    assert!(outside.contains("outside the box along x"), "{outside}");
    let inviscid = built(&["flow.viscosity=none"]);
    assert!(inviscid.contains("\"adami\" or \"morris\""), "{inviscid}");
    let repulsive = built(&["walls.0.model=repulsive"]);
    assert!(repulsive.contains("no-slip"), "{repulsive}");
    assert_eq!(built(&[]), "", "the file itself builds");
    let dam = std::fs::read_to_string(scene_file("dam_break_2d.toml")).unwrap();
    let moving = error(&dam, &["walls.0.velocity=[1.0, 0.0]"]);
    assert!(moving.contains("walls move in a [flow] only"), "{moving}");
    let both = format!("{dam}\n[flow]\nc0 = 10.0\nu_max = 1.0\nnu = 0.01\ngeometry = {{ box = {{ lower = [0.0, 0.0], upper = [1.0, 1.0] }} }}\n");
    let both = error(&both, &[]);
    assert!(both.contains("not both"), "{both}");
    let edac_only = built(&["flow.method=wcsph", "flow.edac_alpha=0.3"]);
    assert!(edac_only.contains("are EDAC's"), "{edac_only}");
    // Built from another file: a key, a particle file or a shape of its own.
    let other = |file: &str, sets: &[&str]| {
        let path = scene_file(file);
        build_error(&std::fs::read_to_string(&path).unwrap(), &path, sets)
    };
    // The vortex's lowest pressure, -rho0 U^2 / 2, leaves WCSPH's linear equation of
    // state no density at c0 = 0.5 m/s (rho0 + p / c0^2 < 0).
    let low = other(
        "taylor_green_vortex_2d.toml",
        &["flow.method=wcsph", "flow.c0=0.5"],
    );
    assert!(low.contains("gives the fluid no density"), "{low}");
    let periodic = "periodic={ lower = [-1.0, -1.0], upper = [1.0, 1.0], axes = [\"x\"] }";
    let torn = other("oscillating_beam_2d.toml", &[periodic]);
    assert!(torn.contains("share no scene yet"), "{torn}");
    let all = "structures.0.clamped={ box = { lower = [-1.0, -1.0], upper = [1.0, 1.0] } }";
    let held = other("oscillating_plate_2d.toml", &[all]);
    assert!(held.contains("is clamped but has the velocity"), "{held}");
    let surface = format!("{text}\n[[surface]]\nname = \"top\"\nstations = [[0.25]]\n");
    let surface = error(&surface, &[]);
    assert!(surface.contains("a [flow] has none"), "{surface}");
    let model = built(&["flow.open_boundary_model=mirroring"]);
    assert!(model.contains("the scene has none"), "{model}");
    let open = format!("{dam}\n[[open_boundaries]]\nkind = \"inflow\"\nface = [[0.0, 0.0], [0.0, 1.0]]\ninward = [1.0, 0.0]\nvelocity = [1.0, 0.0]\n");
    let open = error(&open, &[]);
    assert!(open.contains("belong to a [flow]"), "{open}");
}

/// A wrong `[[open_boundaries]]` section is an error that names the zone's key and what to
/// write instead.
#[test]
fn an_open_boundarys_errors_name_the_zone_and_what_is_allowed() {
    let path = scene_file("poiseuille_flow_2d.toml");
    let text = std::fs::read_to_string(&path).unwrap();
    let built = |sets: &[&str]| build_error(&text, &path, sets);
    assert_eq!(built(&[]), "", "the file itself builds");
    let kind = built(&["open_boundaries.0.kind=sideways"]);
    assert!(kind.contains("`inflow`, `outflow`"), "{kind}");
    let taken = built(&["open_boundaries.1.name=inflow"]);
    assert!(taken.contains("is taken"), "{taken}");
    let slanted = built(&["open_boundaries.0.inward=[1.0, 1.0]"]);
    assert!(
        slanted.contains("`open_boundaries.0`") && slanted.contains("is not normal to its face"),
        "{slanted}"
    );
    let empty = built(&["open_boundaries.0.layers=0"]);
    assert!(empty.contains("at least 1"), "{empty}");
    let inside = built(&["open_boundaries.0.face=[[0.5, 0.0], [0.5, 1.0]]"]);
    assert!(inside.contains("lies behind the face"), "{inside}");
    let shifted = built(&["flow.shifting=true"]);
    assert!(shifted.contains("share no scene yet"), "{shifted}");
    let twice = built(&["flow.initial_velocity=[1.0, 0.0]"]);
    assert!(twice.contains("leave one of the two out"), "{twice}");
    // Below -rho0 c0^2 = -100 Pa the linear equation of state gives no density.
    let low = built(&["open_boundaries.0.pressure=-200.0"]);
    assert!(low.contains("gives the fluid no density"), "{low}");
    let flat = built(&["open_boundaries.0.face=[[0.0, 0.0]]"]);
    assert!(flat.contains("must be 2 corners"), "{flat}");
}

/// The error of reading or building the 2D scene file `text` (at `path`) with `sets`;
/// empty where it builds.
fn build_error(text: &str, path: &Path, sets: &[&str]) -> String {
    let sets: Vec<String> = sets.iter().map(|s| s.to_string()).collect();
    SceneSource::parse(text, path, &sets)
        .and_then(|s| build::<f64, 2, WendlandC2>(&s, 1.0).map(drop))
        .err()
        .map(|e| e.to_string())
        .unwrap_or_default()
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
    assert_eq!(source.file.fluid.as_ref().unwrap().c0, Some(30.0));
    assert_eq!(source.file.walls[0].layers, Some(3));
    assert_eq!(
        source.file.fluid.as_ref().unwrap().method,
        sph::scenes::tank::Scheme::Edac
    );
    let built = build::<f64, 2, WendlandC2>(&source, 1.0).unwrap();
    assert_eq!(built.setup.as_ref().unwrap().sound_speed, 30.0);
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
    let ratio = error(GOOD, &["walls.0.spacing_ratio=2"]);
    assert!(ratio.contains("is a repulsive wall's"), "{ratio}");
    let dam = std::fs::read_to_string(scene_file("dam_break_2d.toml")).unwrap();
    let layers = error(&dam, &["walls.0.layers=3"]);
    assert!(
        layers.contains("`layers` counts the dummy layers"),
        "{layers}"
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
    assert!(err.contains("the fluid overlaps it"), "{err}");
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
