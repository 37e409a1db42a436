//! The CPU's storage sorted by cell (`Scene::set_cell_sort`): results change by rounding
//! only, do not depend on the order particles were created in, and every particle keeps
//! its name: the VTK output is in creation order, the watchdog names particles by their
//! index at creation, and a run ends with the storage back in creation order.

use sph::driver::{Advance, Executor, Leg};
use sph::integrators::{Backend, Integrator, StepSize};
use sph::methods::kernels::WendlandC2;
use sph::scenes::cases::martin_moyce_time;
use sph::scenes::tank::{TankScene, TankSetup};
use sph::{Error, Vector};

type Tank = TankScene<f64, WendlandC2>;

fn tank() -> Tank {
    TankSetup::martin_moyce(16)
        .build::<f64, WendlandC2>()
        .unwrap()
}

fn run(tank: &mut Tank, callbacks: &mut [&mut dyn sph::callbacks::Callback<f64, 2, WendlandC2>]) {
    let setup = TankSetup::martin_moyce(16);
    let t_end = martin_moyce_time(1.0, setup.gravity);
    let stats = sph::integrators::run_on(
        Backend::Cpu,
        &mut tank.scene,
        Integrator::CarpenterKennedy2N54,
        StepSize::cfl(0.9),
        t_end,
        callbacks,
    )
    .unwrap();
    assert!(stats.time_steps > 50, "{} steps", stats.time_steps);
}

/// The largest distance between the particles of two runs, particle `map(i)` of `b`
/// against particle i of `a`, in particle spacings.
fn largest_gap(a: &Tank, b: &Tank, map: impl Fn(usize) -> usize) -> f64 {
    let (xa, xb) = (a.positions(), b.positions());
    assert_eq!(xa.len(), xb.len());
    let dp = a.setup.spacing;
    (0..xa.len())
        .map(|i| (xa[i] - xb[map(i)]).norm() / dp)
        .fold(0.0, f64::max)
}

/// Sorting reorders the sums over neighbours, so the results move by rounding, and the
/// dam break's own sensitivity grows that over the run. Measured: at most 2.6e-14
/// spacings after the 60-odd steps to T = 1 (f64). The bound, 1e-10 spacings, leaves
/// room for that growth on other machines and is far below any physical difference (a
/// pair missed or counted twice moves particles by about 1e-3 spacings in one step).
const ROUNDING: f64 = 1e-10;

#[test]
fn sorting_by_cell_changes_results_by_rounding_only() {
    let mut sorted = tank();
    sorted.scene.set_cell_sort(1);
    let mut unsorted = tank();
    unsorted.scene.set_cell_sort(0);
    run(&mut sorted, &mut []);
    run(&mut unsorted, &mut []);
    let gap = largest_gap(&sorted, &unsorted, |i| i);
    println!("sorted against unsorted: largest gap {gap:e} spacings");
    assert!(gap < ROUNDING, "the sorted run moved by {gap} spacings");
}

#[test]
fn results_do_not_depend_on_the_order_particles_were_created_in() {
    let mut plain = tank();
    let mut reordered = tank();
    let n = reordered.scene.system(reordered.fluid).len();
    let order = sph::setups::Random::new(17).permutation(n);
    reordered.scene.permute(reordered.fluid, &order);
    run(&mut plain, &mut []);
    run(&mut reordered, &mut []);
    // Slot s of the reordered run holds the plain run's particle order[s].
    let x_plain = plain.positions();
    let x_reordered = reordered.positions();
    let dp = plain.setup.spacing;
    let gap = (0..n)
        .map(|s| (x_reordered[s] - x_plain[order[s] as usize]).norm() / dp)
        .fold(0.0, f64::max);
    println!("created in another order: largest gap {gap:e} spacings");
    assert!(gap < ROUNDING, "the reordered run moved by {gap} spacings");
}

/// The positions of a `.vtu` file as the `vtkio` crate reads them (through
/// `ParticleSet::read_vtk`).
fn vtu_points(path: &std::path::Path) -> Vec<Vector<f64, 2>> {
    sph::geometry::ParticleSet::<2>::read_vtk(path)
        .unwrap()
        .positions()
}

#[test]
fn vtk_output_and_the_end_of_a_run_are_in_creation_order() {
    let dir = std::env::temp_dir().join(format!("sph-cell-order-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    let mut tank = tank();
    tank.scene.set_cell_sort(1);
    let initial: Vec<_> = tank.positions().to_vec();
    let mut save = sph::callbacks::SaveSolution::new(&dir, 1.0);
    run(&mut tank, &mut [&mut save]);
    // The first file is the initial state, the last the end (the storage is sorted while
    // the run writes them); both in the order the particles were created in.
    let first = vtu_points(&dir.join("fluid_0000.vtu"));
    assert_eq!(first, initial, "the first output is not in creation order");
    let last = std::fs::read_dir(&dir)
        .unwrap()
        .filter_map(|e| e.ok()?.file_name().into_string().ok())
        .filter(|f| f.starts_with("fluid_") && f.ends_with(".vtu"))
        .max()
        .unwrap();
    assert_ne!(last, "fluid_0000.vtu");
    let written = vtu_points(&dir.join(&last));
    assert_eq!(written, tank.positions(), "{last} is not in creation order");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn the_watchdog_names_a_particle_by_its_index_at_creation() {
    let mut tank = tank();
    tank.scene.set_cell_sort(1);
    let scene = &mut tank.scene;
    scene.prepare().unwrap();
    sph::driver::initial_evaluation(scene).unwrap();
    let rule = StepSize::cfl(0.9);
    let mut cpu = sph::cpu::CpuExecutor::new(scene, Integrator::CarpenterKennedy2N54, &rule);
    let leg = Leg {
        remaining: 1.0,
        floor: 0.0,
    };
    let first: Advance = cpu.advance(scene, &rule, leg, 0.0).unwrap();
    cpu.watchdog(scene, &first, (0.0, 0), (first.dts[0], 1))
        .unwrap();
    // After a step the storage is sorted: the particle created 7th is elsewhere.
    let fluid = tank.fluid;
    let slot = (0..scene.system(fluid).len())
        .find(|&s| scene.creation_index(fluid, s) == 7)
        .unwrap();
    assert_ne!(slot, 7, "the sort left particle 7 in place; pick another");
    match scene.field_mut(fluid, "rho") {
        Some(sph::FieldDataMut::Scalar(rho)) => rho[slot] = f64::NAN,
        _ => unreachable!("the fluid has a density"),
    }
    // Written data is checked again before the next evaluation (`field_mut`), else the
    // watchdog finds it after the step: either way by the particle's creation index.
    let t = first.dts[0];
    let stepped = cpu
        .advance(scene, &rule, leg, t)
        .and_then(|second| cpu.watchdog(scene, &second, (t, 1), (2.0 * t, 2)));
    match stepped {
        Err(Error::NonFinite {
            system,
            field,
            particle,
            ..
        }) => assert_eq!(
            (system.as_str(), field.as_str(), particle),
            ("fluid", "rho", 7)
        ),
        other => panic!("expected the watchdog to stop the run, got {other:?}"),
    }
}
