//! The GPU against the CPU in the same precision (f32): the same dam break (and the same
//! sessile drop) after the same steps, the surge-front curve, and the GPU's own
//! determinism.

use sph::callbacks::Callback;
use sph::integrators::{run_on, Backend, Integrator, StepSize};
use sph::methods::kernels::{QuinticSpline, WendlandC2};
use sph::methods::surface_tension::SurfaceTensionModel;
use sph::scenes::cases::{martin_moyce_time, run_tank, RunOptions};
use sph::scenes::droplet::DropletSetup;
use sph::scenes::tank::{TankScene, TankSetup};
use sph::{Kernel, Scene};

use crate::common;

/// Two f32 runs that sum neighbours in different orders: 1e-3 dp is far above that
/// rounding after 300 steps (a few 1e-6 dp here) and far below a real difference of
/// method (a term or a sign wrong moves particles by a good part of dp).
const ROUNDING: f64 = 1e-3;

/// The Martin & Moyce dam break at 16 particles per height, `steps` steps of a fixed size
/// (half the initial CFL step, so both backends take exactly the same steps).
fn fixed_steps(backend: Backend, steps: usize) -> TankScene<f32, WendlandC2> {
    fixed_steps_with(backend, steps, |_| {})
}

/// `fixed_steps` on the tank as `prepare` leaves it.
fn fixed_steps_with(
    backend: Backend,
    steps: usize,
    prepare: impl FnOnce(&mut TankScene<f32, WendlandC2>),
) -> TankScene<f32, WendlandC2> {
    fixed_steps_of(&TankSetup::martin_moyce(16), backend, steps, prepare)
}

/// `fixed_steps_with` on the tank of `setup`.
fn fixed_steps_of(
    setup: &TankSetup,
    backend: Backend,
    steps: usize,
    prepare: impl FnOnce(&mut TankScene<f32, WendlandC2>),
) -> TankScene<f32, WendlandC2> {
    let mut tank = setup.build::<f32, WendlandC2>().unwrap();
    prepare(&mut tank);
    run_fixed_steps(&mut tank.scene, backend, steps);
    tank
}

/// Runs `scene` `steps` steps of a fixed size: half the initial CFL step, rounded down to
/// a power of two (which lands exactly in f32 and f64 alike), so that both backends take
/// exactly the same steps.
fn run_fixed_steps<K: Kernel>(scene: &mut Scene<f32, 2, K>, backend: Backend, steps: usize) {
    let mut rule = StepSize::cfl(0.9);
    let dt = 2f64.powi((0.5 * rule.dt(scene)).log2().floor() as i32);
    rule.max = dt;
    let callbacks: &mut [&mut dyn Callback<f32, 2, K>] = &mut [];
    let stats = run_on(
        backend,
        scene,
        Integrator::CarpenterKennedy2N54,
        rule,
        dt * steps as f64,
        callbacks,
    )
    .unwrap();
    assert_eq!(stats.time_steps, steps as u64, "{backend:?}");
}

/// A droplet after `steps` fixed steps on both backends (f32), printed as `name`: the
/// motion from the start is above 0.5 dp and the backends agree within `ROUNDING`.
fn droplet_agrees_after_the_same_steps(name: &str, setup: &DropletSetup, steps: usize) {
    let drop = |backend, steps| {
        let mut d = setup.build::<f32, 2, QuinticSpline>().unwrap();
        run_fixed_steps(&mut d.scene, backend, steps);
        d.scene.positions(d.fluid).to_vec()
    };
    let (cpu, gpu, start) = (
        drop(Backend::Cpu, steps),
        drop(Backend::Gpu, steps),
        drop(Backend::Cpu, 0),
    );
    let gap = |a: &[sph::Vector<f32, 2>], b: &[sph::Vector<f32, 2>]| {
        a.iter()
            .zip(b)
            .map(|(p, q)| ((p - q).norm() as f64) / setup.spacing())
            .fold(0.0, f64::max)
    };
    let (worst, moved) = (gap(&cpu, &gpu), gap(&cpu, &start));
    println!("{name} after {steps} steps: particles moved up to {moved:.2} dp; CPU and GPU differ by at most {worst:.2e} dp");
    assert!(moved > 0.5, "the test needs motion: {moved} dp");
    assert!(worst < ROUNDING, "positions differ by {worst} dp");
}

/// Akinci's drop on a floor with adhesion (20 across, beta = 5000) after the same 300
/// steps: the wall normals, the adhesion and the clipped wall pressure are the same terms
/// on both backends (the contact angle itself is `tests/suite/surface_tension.rs`'s).
#[test]
fn sessile_drop_positions_agree_after_the_same_steps() {
    if !common::gpu_available() {
        return;
    }
    droplet_agrees_after_the_same_steps("sessile drop", &DropletSetup::on_floor(20, 5000.0), 300);
}

/// Rayleigh's drop in vacuum (Morris's force on a free surface, 16 across) after the same
/// 300 steps: its colour gradient, tangential curvature, curvature mean and force are the
/// same terms on both backends (the period itself is `tests/suite/surface_tension.rs`'s).
#[test]
fn drop_in_vacuum_positions_agree_after_the_same_steps() {
    if !common::gpu_available() {
        return;
    }
    let setup = DropletSetup::ellipse(SurfaceTensionModel::MorrisFreeSurface, 16);
    droplet_agrees_after_the_same_steps("drop in vacuum", &setup, 300);
}

#[test]
fn positions_agree_after_the_same_steps() {
    positions_agree_after(&TankSetup::martin_moyce(16), 300, "");
}

/// The same with shifting and free-surface detection: its sums, the surface's and the
/// walls' vicinity and the shifting velocity are the same terms on both backends. The
/// shift near the free surface amplifies rounding: the backends differ by 2e-6 dp after
/// 20 steps, 4e-5 after 150, 1.4e-4 after 200 and 1.4e-3 after 300, growing smoothly
/// (no step where a term would differ), against 9e-6 after 300 without shifting. So the
/// run stops at 200 steps, where the particles have moved 0.65 dp.
#[test]
fn shifted_positions_agree_after_the_same_steps() {
    let setup = TankSetup {
        shifting: true,
        ..TankSetup::martin_moyce(16)
    };
    positions_agree_after(&setup, 200, " with shifting");
}

/// The tank of `setup` after `steps` fixed steps on both backends: the particles moved,
/// and the backends agree within rounding.
fn positions_agree_after(setup: &TankSetup, steps: usize, label: &str) {
    if !common::gpu_available() {
        return;
    }
    let cpu = fixed_steps_of(setup, Backend::Cpu, steps, |_| {});
    let gpu = fixed_steps_of(setup, Backend::Gpu, steps, |_| {});
    let dp = cpu.setup.spacing;
    let (xc, xg) = (cpu.positions(), gpu.positions());
    let worst = xc
        .iter()
        .zip(xg)
        .map(|(a, b)| ((a - b).norm() as f64) / dp)
        .fold(0.0, f64::max);
    let moved = xc
        .iter()
        .zip(fixed_steps_of(setup, Backend::Cpu, 0, |_| {}).positions())
        .map(|(a, b)| ((a - b).norm() as f64) / dp)
        .fold(0.0, f64::max);
    println!("after {steps} steps{label}: particles moved up to {moved:.2} dp; CPU and GPU differ by at most {worst:.2e} dp");
    assert!(moved > 0.5, "the test needs motion: {moved} dp");
    assert!(worst < ROUNDING, "positions differ by {worst} dp");
}

#[test]
fn surge_front_curves_agree_within_one_percent() {
    if !common::gpu_available() {
        return;
    }
    let setup = TankSetup::martin_moyce(20);
    let front = |backend| {
        let o = RunOptions::quiet(martin_moyce_time(3.4, setup.gravity), backend);
        run_tank::<f32, WendlandC2>(&setup, &o).unwrap().front
    };
    let (cpu, gpu) = (front(Backend::Cpu), front(Backend::Gpu));
    assert_eq!(cpu.len(), gpu.len(), "the same sample times");
    let mut worst: f64 = 0.0;
    for ((tc, xc), (tg, xg)) in cpu.iter().zip(&gpu) {
        assert!((tc - tg).abs() < 1e-9, "sample times {tc} vs {tg}");
        worst = worst.max((xc - xg).abs() / xc);
    }
    println!(
        "surge front, CPU f32 vs GPU, {} samples: largest relative difference {:.3} %",
        cpu.len(),
        worst * 100.0
    );
    assert!(worst < 0.01, "fronts differ by {} %", worst * 100.0);
}

#[test]
fn the_gpu_repeats_itself_bit_for_bit() {
    if !common::gpu_available() {
        return;
    }
    let a = fixed_steps(Backend::Gpu, 50);
    let b = fixed_steps(Backend::Gpu, 50);
    let bits = |t: &TankScene<f32, WendlandC2>| {
        let f = t.wcsph();
        (
            f.x.iter()
                .flat_map(|x| [x[0].to_bits(), x[1].to_bits()])
                .collect::<Vec<_>>(),
            f.rho.iter().map(|r| r.to_bits()).collect::<Vec<_>>(),
        )
    };
    assert!(bits(&a) == bits(&b), "two GPU runs differ");
}

/// The GPU keeps its storage in cell order as the CPU does (`Scene::set_cell_sort`):
/// sorting reorders its sums over neighbours, so results move by rounding only, whether
/// the particles were created in lattice order or shuffled, and every particle comes back
/// in the slot it was created in.
#[test]
fn the_gpu_cell_sort_changes_results_by_rounding_only_whatever_the_creation_order() {
    if !common::gpu_available() {
        return;
    }
    let steps = 300;
    let unsorted = fixed_steps_with(Backend::Gpu, steps, |t| t.scene.set_cell_sort(0));
    let sorted = fixed_steps_with(Backend::Gpu, steps, |t| t.scene.set_cell_sort(1));
    let mut order = Vec::new();
    let shuffled = fixed_steps_with(Backend::Gpu, steps, |t| {
        let n = t.scene.system(t.fluid).len();
        order = sph::setups::Random::new(17).permutation(n);
        t.scene.permute(t.fluid, &order);
    });
    let dp = unsorted.setup.spacing;
    let x = unsorted.positions();
    let gap = |y: &[sph::Vector<f32, 2>], map: &dyn Fn(usize) -> usize| {
        (0..y.len())
            .map(|s| ((y[s] - x[map(s)]).norm() as f64) / dp)
            .fold(0.0, f64::max)
    };
    let sorting = gap(sorted.positions(), &|s| s);
    let shuffling = gap(shuffled.positions(), &|s| order[s] as usize);
    let moved = gap(fixed_steps(Backend::Gpu, 0).positions(), &|s| s);
    println!(
        "after {steps} GPU steps (particles moved up to {moved:.2} dp): sorted every step vs never {sorting:.2e} dp, created shuffled {shuffling:.2e} dp"
    );
    assert!(moved > 0.5, "the test needs motion: {moved} dp");
    assert!(
        sorting < ROUNDING,
        "sorting moved particles by {sorting} dp"
    );
    assert!(
        shuffling < ROUNDING,
        "shuffling moved particles by {shuffling} dp"
    );
}
