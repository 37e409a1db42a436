//! Checkpoint and restart (`Scene::set_checkpoints`, `Scene::set_restart`, the examples'
//! `--checkpoint-interval` and `--restart`): a dam break stopped after a checkpoint and
//! restarted from it ends bitwise identical to the run that was not stopped, on the CPU
//! (with the low-storage RK registers, Verlet's reused derivatives, and a cell sort due at
//! the first restarted step), and to rounding on the GPU; a damaged checkpoint, or one of
//! another scene, is refused before anything is written.

use crate::common::state;
use sph::callbacks::{Callback, RunState};
use sph::checkpoint::Checkpoint;
use sph::integrators::{run_on, Backend, Integrator, StepSize};
use sph::methods::kernels::WendlandC2;
use sph::scenes::cases::{run_scene, RunOptions};
use sph::scenes::tank::TankSetup;
use sph::{Kernel, Real, Result, Scene};
use std::path::{Path, PathBuf};

/// Fails the run at its first step at or past `t`: a run that stops unexpectedly.
struct StopAt(f64);

impl<T: Real, const D: usize, K: Kernel> Callback<T, D, K> for StopAt {
    fn needs_state(&self) -> bool {
        false
    }
    fn step(&mut self, _: &Scene<T, D, K>, state: &RunState) -> Result<()> {
        if state.t >= self.0 {
            return sph::input(format!("stopped at t = {}", state.t));
        }
        Ok(())
    }
}

fn folder(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("sph-checkpoint-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    dir
}

fn dam_break<T: Real>(particles_per_height: usize, sort_every: usize) -> Scene<T, 2, WendlandC2> {
    let mut tank = TankSetup::dam_break(particles_per_height)
        .build::<T, WendlandC2>()
        .unwrap();
    tank.scene.set_cell_sort(sort_every);
    tank.scene
}

/// Runs the dam break to `t_end` on `backend` (checkpointing into `checkpoints` if given,
/// stopping at `stop` if given, from `restart` if given) and returns its final state.
#[allow(clippy::too_many_arguments)]
fn dam_break_run<T: Real>(
    backend: Backend,
    integrator: Integrator,
    sort_every: usize,
    t_end: f64,
    checkpoints: Option<(&Path, f64)>,
    stop: Option<f64>,
    restart: Option<&Path>,
) -> Result<Scene<T, 2, WendlandC2>> {
    let mut scene = dam_break::<T>(8, sort_every);
    if let Some((dir, every)) = checkpoints {
        scene.set_checkpoints(dir, every)?;
    }
    if let Some(path) = restart {
        scene.set_restart(Checkpoint::read(path)?);
    }
    let mut stop = stop.map(StopAt);
    let mut callbacks: Vec<&mut dyn Callback<T, 2, WendlandC2>> = Vec::new();
    if let Some(s) = stop.as_mut() {
        callbacks.push(s);
    }
    run_on(
        backend,
        &mut scene,
        integrator,
        StepSize::cfl(integrator.default_cfl()),
        t_end,
        &mut callbacks,
    )?;
    Ok(scene)
}

/// The run stopped at 0.03 s restarts from its checkpoint at 0.02 s (the first step past
/// it) and ends at 0.06 s as the run that went through, bit for bit; that run wrote no
/// checkpoints, so writing them does not change the steps either.
fn restart_is_bitwise(integrator: Integrator, sort_every: usize) {
    let name = format!("{}-{sort_every}", integrator.name());
    let dir = folder(&name);
    let through =
        dam_break_run::<f64>(Backend::Cpu, integrator, sort_every, 0.06, None, None, None).unwrap();
    let stopped = dam_break_run::<f64>(
        Backend::Cpu,
        integrator,
        sort_every,
        0.06,
        Some((&dir, 0.02)),
        Some(0.03),
        None,
    );
    assert!(stopped.is_err(), "{name}: the run was to stop at 0.03 s");
    let checkpoint = Checkpoint::read(&dir).unwrap();
    assert!(
        (0.02..0.03).contains(&checkpoint.t) && checkpoint.step > 0,
        "{name}: the checkpoint is at t = {}",
        checkpoint.t
    );
    let restarted = dam_break_run::<f64>(
        Backend::Cpu,
        integrator,
        sort_every,
        0.06,
        Some((&dir, 0.02)),
        None,
        Some(&dir),
    )
    .unwrap();
    assert!(
        state(&restarted) == state(&through),
        "{name}: the restarted run differs from the run that went through"
    );
    // The restarted run's last checkpoint is at the end, where the other run ended.
    let end = Checkpoint::read(&dir).unwrap();
    assert_eq!(end.t, 0.06, "{name}");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn a_restarted_run_ends_bitwise_identical_on_the_cpu() {
    // The default integrator, its registers in storage, the default sort every 10 steps.
    restart_is_bitwise(Integrator::CarpenterKennedy2N54, 10);
    // Verlet reuses the derivatives of the step before; a sort at every step is due at
    // the first restarted one (it takes the order of the grid before the checkpoint).
    restart_is_bitwise(Integrator::VerletKdk, 1);
}

/// On the GPU (f32) the device evaluates the derivatives again after a restart: the
/// restarted run ends within rounding of the one that went through. Both write
/// checkpoints, since on the GPU steps land on them.
#[test]
fn a_restarted_run_ends_within_rounding_on_the_gpu() {
    if !crate::common::gpu_available() {
        return;
    }
    let (through_dir, dir) = (folder("gpu-through"), folder("gpu"));
    let ck = Integrator::CarpenterKennedy2N54;
    let through = dam_break_run::<f32>(
        Backend::Gpu,
        ck,
        10,
        0.04,
        Some((&through_dir, 0.02)),
        None,
        None,
    )
    .unwrap();
    assert!(dam_break_run::<f32>(
        Backend::Gpu,
        ck,
        10,
        0.04,
        Some((&dir, 0.02)),
        Some(0.025),
        None
    )
    .is_err());
    assert_eq!(Checkpoint::read(&dir).unwrap().t, 0.02);
    let restarted = dam_break_run::<f32>(
        Backend::Gpu,
        ck,
        10,
        0.04,
        Some((&dir, 0.02)),
        None,
        Some(&dir),
    )
    .unwrap();
    // The tank is 4 m wide; f32 rounds positions to 2.4e-7 m there, and 0.02 s of steps
    // (about 100) of a dam break's chaotic mixing grow a difference of rounding by a few
    // orders at most.
    let mut worst = 0.0f64;
    for s in 0..through.system_count() {
        for (a, b) in through.positions(s).iter().zip(restarted.positions(s)) {
            worst = worst.max((a - b).norm() as f64);
        }
    }
    println!("the restarted GPU run ends {worst:.2e} m from the run that went through");
    assert!(
        worst < 1e-4,
        "the restarted GPU run is {worst:.2e} m away from the run that went through"
    );
    for d in [through_dir, dir] {
        let _ = std::fs::remove_dir_all(d);
    }
}

/// A checkpoint of another scene (another resolution), and damaged ones (a changed byte,
/// a cut), are refused with an error that says so, before the run writes its output.
#[test]
fn a_wrong_or_damaged_checkpoint_is_refused_and_nothing_is_written() {
    let dir = folder("errors");
    let ck = Integrator::CarpenterKennedy2N54;
    dam_break_run::<f64>(Backend::Cpu, ck, 10, 0.01, Some((&dir, 0.01)), None, None).unwrap();
    let file = dir.join(sph::checkpoint::FILE);
    let good = std::fs::read(&file).unwrap();

    let out = dir.join("restart-output");
    let restart = |path: &Path, particles_per_height: usize| {
        let mut tank = TankSetup::dam_break(particles_per_height)
            .build::<f64, WendlandC2>()
            .unwrap();
        let opts = RunOptions {
            vtk: Some((out.clone(), 0.01)),
            restart: Some(path.to_path_buf()),
            ..RunOptions::quiet(0.02, Backend::Cpu)
        };
        let mut stop = StopAt(f64::INFINITY);
        run_scene(&mut tank.scene, &opts, StepSize::cfl(0.9), &mut stop)
            .err()
            .map(|e| e.to_string())
    };

    let other = restart(&dir, 10).expect("a checkpoint of another resolution was taken");
    assert!(other.contains("another scene"), "{other}");
    assert!(!out.exists(), "the refused restart wrote {}", out.display());

    let mut changed = good.clone();
    let middle = changed.len() / 2;
    changed[middle] ^= 0x10;
    let damaged = dir.join("changed.sph");
    std::fs::write(&damaged, &changed).unwrap();
    let e = restart(&damaged, 8).expect("a changed checkpoint was taken");
    assert!(e.contains("checksum"), "{e}");

    let cut = dir.join("cut.sph");
    std::fs::write(&cut, &good[..good.len() / 3]).unwrap();
    let e = restart(&cut, 8).expect("a cut checkpoint was taken");
    assert!(e.contains("damaged") || e.contains("cut short"), "{e}");
    assert!(!out.exists(), "a refused restart wrote {}", out.display());

    // The good one continues, and its output goes on from the checkpoint's time.
    assert_eq!(restart(&file, 8), None);
    assert!(out.join("fluid.pvd").exists());
    let _ = std::fs::remove_dir_all(&dir);
}
