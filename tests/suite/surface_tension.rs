//! Surface tension and repulsive walls at small resolution: the droplet's pressure jump
//! against Young-Laplace (Morris's continuum surface force) and its round shape (both
//! models), the oscillating drop's period, and the dam break behind single-layer repulsive
//! walls (Monaghan & Kajtar), which no particle crosses.

use sph::integrators::Backend;
use sph::methods::kernels::{QuinticSpline, WendlandC2};
use sph::methods::surface_tension::SurfaceTensionModel;
use sph::scenes::cases::{martin_moyce_time, run_tank, surge_front_errors, RunOptions};
use sph::scenes::droplet::{run_droplet, DropletResult, DropletSetup};
use sph::scenes::tank::{TankSetup, WallModel};
use sph::Real;

on_both_backends!(
    morris_droplet_holds_the_young_laplace_jump,
    repulsive_walls_hold_the_dam_break,
);

/// Morris's square drop, 16 particles across its side, relaxes to a circle (radius spread
/// below 0.05 over the last fifth of t = 0.6 s, from 0.34) whose pressure jump is within
/// 15 % of sigma / R. Measured here: +7.3 % and a spread of 0.025 on both backends (CPU
/// f64, lavapipe f32); the jump comes down with resolution (README).
fn morris_droplet_holds_the_young_laplace_jump<T: Real>(backend: Backend) {
    let setup = DropletSetup::square(SurfaceTensionModel::Morris, 16);
    let r =
        run_droplet::<T, 2, QuinticSpline>(&setup, &RunOptions::quiet(0.6, backend), 60).unwrap();
    let jump = r.late_mean(0.2, |s| s.pressure_jump);
    let spread = r.late_mean(0.2, |s| s.radius_spread);
    let exact = setup.young_laplace();
    println!(
        "{backend:?} {}: pressure jump {jump:.4} (Young-Laplace {exact:.4}, {:.1} %), radius spread {spread:.4}",
        T::NAME,
        100.0 * (jump / exact - 1.0)
    );
    assert!(
        (jump - exact).abs() < 0.15 * exact,
        "jump {jump} vs {exact}"
    );
    assert!(spread < 0.05, "the drop is not round: spread {spread}");
}

/// Morris's drop in 3D: a cube 10 particles across its side (a periodic box of 8,000
/// particles) relaxes to a sphere (radius spread below 0.1 over the last fifth of t = 0.6
/// s, from 0.44 for the cube) whose pressure jump is within 20 % of 2 sigma / R. Measured:
/// +11.2 %, spread 0.026 (CPU f64; 820 steps, about 8 minutes on this machine's 2 cores,
/// most of it in the periodic neighbour search, so it is not in the default run).
#[test]
#[ignore = "3D, about 8 minutes: cargo test --test suite surface_tension -- --ignored"]
fn morris_droplet_in_3d_holds_the_young_laplace_jump() {
    let setup = DropletSetup::cube(SurfaceTensionModel::Morris, 10);
    let r = run_droplet::<f64, 3, QuinticSpline>(&setup, &RunOptions::quiet(0.6, Backend::Cpu), 30)
        .unwrap();
    let jump = r.late_mean(0.2, |s| s.pressure_jump);
    let spread = r.late_mean(0.2, |s| s.radius_spread);
    let exact = setup.young_laplace();
    println!(
        "3D: pressure jump {jump:.4} (Young-Laplace {exact:.4}, {:.1} %), radius spread {spread:.4} (start {:.4}), {} steps",
        100.0 * (jump / exact - 1.0),
        r.samples[0].radius_spread,
        r.stats.time_steps
    );
    assert!((jump - exact).abs() < 0.2 * exact, "jump {jump} vs {exact}");
    assert!(spread < 0.1, "the drop is not round: spread {spread}");
}

/// Akinci's cohesion pulls the free square drop round (spread below 0.06 over the last
/// fifth of t = 1 s, from 0.34) with a positive pressure inside. Measured here: spread
/// 0.031, jump 0.135 (sigma_eff 0.038 N for gamma = 1).
#[test]
fn akinci_droplet_turns_round() {
    let setup = DropletSetup::square(SurfaceTensionModel::Akinci, 16);
    let r = run_droplet::<f64, 2, QuinticSpline>(&setup, &RunOptions::quiet(1.0, Backend::Cpu), 50)
        .unwrap();
    let jump = r.late_mean(0.2, |s| s.pressure_jump);
    let spread = r.late_mean(0.2, |s| s.radius_spread);
    println!(
        "Akinci: pressure jump {jump:.4}, effective sigma {:.4}, radius spread {spread:.4}",
        jump * setup.radius()
    );
    assert!(jump > 0.0, "no pressure inside: {jump}");
    assert!(spread < 0.06, "the drop is not round: spread {spread}");
}

/// Akinci's drop on a floor (gamma = 40, 20 across, g = 0.85 m/s^2, to t = 2 s): the
/// contact angle over the last fifth, from the cap's height and area, falls by at least 10
/// degrees from beta = 0 to beta = 5000, both stay caps (between 45 and 135 degrees), and
/// no particle goes below the floor's face. Measured here (CPU f64): 105.2 and 87.8
/// degrees, none below (beta = 10000 gives 72.7 degrees with 7 particles in the floor:
/// README). The GPU runs the same terms (`tests/suite/cpu_vs_gpu.rs`).
#[test]
fn adhesion_lowers_the_contact_angle() {
    let run = |beta: f64| {
        let setup = DropletSetup::on_floor(20, beta);
        let r =
            run_droplet::<f64, 2, QuinticSpline>(&setup, &RunOptions::quiet(2.0, Backend::Cpu), 50)
                .unwrap();
        let angle = r.late_mean(0.2, |s| s.contact_angle.unwrap_or(f64::NAN));
        (angle, r.droplet.cap().below_floor)
    };
    let (dry, dry_below) = run(0.0);
    let (wet, wet_below) = run(5000.0);
    println!("contact angle: beta 0 {dry:.1} degrees ({dry_below} below the floor), beta 5000 {wet:.1} ({wet_below})");
    assert!(
        dry - wet > 10.0,
        "adhesion moved the angle from {dry} to {wet} degrees only"
    );
    for angle in [dry, wet] {
        assert!((45.0..135.0).contains(&angle), "not a cap: {angle} degrees");
    }
    assert_eq!((dry_below, wet_below), (0, 0), "particles below the floor");
}

/// The ellipse (e = 0.1), 16 particles across the square of its area, oscillates in mode
/// 2 with a period within 15 % of Lamb's for a drop in a fluid of its density (measured:
/// 0.5605 s against 0.5435 s, +3.1 %; the period from the deformation's extrema).
#[test]
fn oscillating_drop_has_the_mode_2_period() {
    let setup = DropletSetup::ellipse(SurfaceTensionModel::Morris, 16);
    let (_, period, exact) = two_periods(&setup);
    println!("mode-2 period {period:.4} s, Lamb's {exact:.4} s");
    assert!(
        (period - exact).abs() < 0.15 * exact,
        "period {period} vs {exact}"
    );
}

/// The ellipse of `setup` over two of its reference periods (CPU f64, 200 samples): the run,
/// its mode-2 period and the reference's.
fn two_periods(setup: &DropletSetup) -> (DropletResult<f64, 2, QuinticSpline>, f64, f64) {
    let exact = 2.0 * std::f64::consts::PI / setup.mode2_frequency();
    let r = run_droplet::<f64, 2, QuinticSpline>(
        setup,
        &RunOptions::quiet(2.0 * exact, Backend::Cpu),
        200,
    )
    .unwrap();
    let period = r.oscillation_period().expect("the drop oscillates");
    (r, period, exact)
}

/// The Martin & Moyce column at 20 particles per height behind single-layer repulsive
/// walls (three wall particles per fluid spacing), up to T = 3.4: no particle crosses a
/// wall, and the surge front is within 25 % of the experiment at every point (measured:
/// 22.4 % at worst on both backends, the early points ahead, as the walls push the column
/// off at the start; 6 % at T = 3.3).
fn repulsive_walls_hold_the_dam_break<T: Real>(backend: Backend) {
    let mut setup = TankSetup::martin_moyce(20);
    setup.walls = WallModel::Repulsive;
    let t_end = martin_moyce_time(3.4, setup.gravity);
    let r = run_tank::<T, WendlandC2>(&setup, &RunOptions::quiet(t_end, backend)).unwrap();
    let errs = surge_front_errors(&r.front, setup.gravity);
    assert!(errs.len() >= 5);
    for (t, z, zs, e) in &errs {
        println!(
            "{backend:?} {}: T = {t:.3}: Z experiment {z:.3}, repulsive walls {zs:.3}, error {:.1} %",
            T::NAME,
            e * 100.0
        );
        assert!(*e < 0.25, "surge front at T = {t}: {zs} vs {z}");
    }
    assert_eq!(r.max_escaped, 0, "particles crossed the walls");
}

/// The thin wall in the dam break's surge: TrixiParticles' column at 20 particles per
/// height hits the far wall and climbs it, and no particle crosses the single layer.
#[test]
fn no_particle_crosses_a_single_layer_wall_in_the_surge() {
    let mut setup = TankSetup::dam_break(20);
    setup.walls = WallModel::Repulsive;
    let t_end = 5.7 / (setup.gravity / 0.6).sqrt();
    let r = run_tank::<f64, WendlandC2>(&setup, &RunOptions::quiet(t_end, Backend::Cpu)).unwrap();
    println!(
        "escaped {}, largest front {:.3}",
        r.max_escaped,
        r.front.iter().map(|f| f.1).fold(0.0, f64::max)
    );
    assert_eq!(r.max_escaped, 0, "particles crossed the walls");
}

/// The repulsive wall's force on one fluid particle over a straight wall is Monaghan &
/// Kajtar's sum, term by term, and points away from the wall.
#[test]
fn repulsive_force_is_monaghan_kajtars() {
    use sph::methods::boundary::{add_repulsive_wall, RepulsiveWall};
    use sph::methods::wcsph::WcsphFluid;
    use sph::{Scene, Vector};
    let (dp, beta, k) = (0.06, 3.0, 5.886);
    let d = dp / beta;
    let h = dp;
    let wall_x: Vec<Vector<f64, 2>> = (-12..=12)
        .map(|i| Vector::<f64, 2>::new(i as f64 * d, 0.0))
        .collect();
    for y in [0.5 * dp, 0.3 * dp, 1.05 * d] {
        let at = Vector::<f64, 2>::new(0.3 * d, y);
        let mut f = WcsphFluid::<f64, 2>::new(vec![at]);
        f.m = vec![3.6];
        f.rho = vec![1000.0];
        let mut w = RepulsiveWall::<f64, 2>::new(wall_x.clone());
        w.m = vec![3.6; wall_x.len()];
        w.strength = k;
        w.spacing_ratio = beta;
        w.spacing = d;
        let mut scene = Scene::<f64, 2, WendlandC2>::new(h).unwrap();
        let fh = scene.add("fluid", f);
        let wh = scene.add("wall", w);
        add_repulsive_wall(&mut scene, fh, wh);
        scene.prepare().unwrap();
        scene.rhs().unwrap();
        let got = scene.get(fh).d_v[0];
        let mut expected = Vector::<f64, 2>::zeros();
        for xw in &wall_x {
            let r_ab = at - xw;
            let r = r_ab.norm();
            let q = r / h;
            if q < 2.0 {
                let shape = 2.0 / 3.0 * (1.0 + 1.5 * q) * (1.0 - 0.5 * q).powi(4);
                let gap = (r - d).max(0.05 * d);
                expected += k / beta * shape / (r * gap) * r_ab;
            }
        }
        println!("y = {y}: {got:?} against {expected:?}");
        assert!(
            (got - expected).norm() < 1e-9 * expected.norm(),
            "{got:?} vs {expected:?}"
        );
        assert!(got[1] > 0.0);
    }
}

/// Rayleigh's drop in vacuum: the ellipse (e = 0.1) with Morris's force on its free
/// surface, 20 particles across the square of its area, over two periods: its mode-2
/// period within 5 % of omega^2 = 6 sigma / (rho R^3), and its pressure within 15 % of
/// sigma / R. Measured here (CPU f64): period -0.0 %, pressure +6.7 %, largest radius
/// spread 0.204 (the ellipse starts at 0.19).
#[test]
fn drop_in_vacuum_has_rayleighs_period() {
    let setup = DropletSetup::ellipse(SurfaceTensionModel::MorrisFreeSurface, 20);
    let (r, period, exact) = two_periods(&setup);
    let jump = r.late_mean(0.5, |s| s.pressure_jump);
    let spread = r
        .samples
        .iter()
        .map(|s| s.radius_spread)
        .fold(0.0, f64::max);
    println!(
        "in vacuum: mode-2 period {period:.4} s, Rayleigh's {exact:.4} s ({:+.1} %); pressure {jump:.4} against sigma / R = {:.4}; largest radius spread {spread:.3}",
        100.0 * (period / exact - 1.0),
        setup.young_laplace()
    );
    assert!(
        (period - exact).abs() < 0.05 * exact,
        "period {period} vs {exact}"
    );
    let laplace = setup.young_laplace();
    assert!(
        (jump - laplace).abs() < 0.15 * laplace,
        "pressure {jump} vs {laplace}"
    );
    // The ellipse's own spread is 0.19: a drop that sheds particles shows several.
    assert!(spread < 0.3, "the drop broke up: radius spread {spread}");
}
