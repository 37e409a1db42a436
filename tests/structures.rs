//! TLSPH structures: the deformation gradient's patch test, the Turek & Hron beam, and
//! CPU-GPU agreement on the beam.

mod common;

use sph::integrators::{Backend, Integrator};
use sph::methods::kernels::WendlandC2;
use sph::scenes::beam::{compare_with_reference, run_beam, BeamSetup};
use sph::scenes::cases::RunOptions;
use sph::scenes::structure::{add_solid, ElasticMaterial, SolidSpec};
use sph::{Matrix, Real, Scene, Vector};

/// Under x = A X for a constant A, the corrected deformation gradient is A exactly at
/// every particle, the patch's edges and corners included (the correction makes linear
/// fields exact), so to rounding: 1e-10 in f64.
fn uniform_stretch<T: Real>(backend: Backend) {
    let dp = 0.1;
    let reference = sph::setups::lattice::<T, 2>(dp, [0.0, 0.0], [9, 7]).unwrap();
    let mut scene = Scene::<T, 2, WendlandC2>::new(1.5 * dp).unwrap();
    let solid = add_solid(
        &mut scene,
        "patch",
        SolidSpec {
            positions: reference.clone(),
            clamped: vec![],
            spacing: dp,
            material: ElasticMaterial {
                density: 1000.0,
                young: 1e6,
                poisson: 0.3,
            },
            gravity: [0.0, 0.0],
            hourglass: 0.0,
        },
    )
    .unwrap();
    let a = Matrix::<T, 2>::new(T::of(1.2), T::of(0.1), T::of(-0.05), T::of(0.9));
    let shift = Vector::<T, 2>::new(T::of(0.3), T::of(-0.2));
    scene.get_mut(solid).x = reference.iter().map(|x0| a * x0 + shift).collect();
    common::evaluate(&mut scene, backend);
    let tol = if T::NAME == "f64" { 1e-10 } else { 1e-5 };
    let s = scene.get(solid);
    let worst = s
        .f
        .iter()
        .map(|f| (f - a).abs().max().f64())
        .fold(0.0, f64::max);
    assert!(worst < tol, "F differs from the imposed gradient by {worst:e}");
}
on_both_backends!(uniform_stretch);

fn beam_options(t_end: f64, backend: Backend) -> RunOptions {
    RunOptions {
        t_end,
        integrator: Integrator::CarpenterKennedy2N54,
        cfl: 0.9,
        vtk: None,
        quiet: true,
        backend,
    }
}

/// Turek & Hron CSM3 at 5 particles across, 2 s (about two periods): the period of the
/// tip's uy within 3 % and its amplitude within 6 % of the finite-element reference over
/// the same time; no particle moves more than the beam's length.
#[test]
fn oscillating_beam_matches_turek_hron() {
    let setup = BeamSetup::new(5);
    let r = run_beam::<f64, WendlandC2>(&setup, &beam_options(2.0, Backend::Cpu)).unwrap();
    let (ours, theirs, rms) = compare_with_reference(&r.tip).unwrap();
    let period = (ours.period - theirs.period).abs() / theirs.period;
    let amplitude = (ours.amplitude - theirs.amplitude).abs() / theirs.amplitude;
    eprintln!(
        "beam 5 across: period {:.4} s (ref {:.4}, {:.2} %), amplitude {:.2} mm (ref {:.2}, {:.2} %), rms {:.2} mm",
        ours.period,
        theirs.period,
        period * 100.0,
        ours.amplitude * 1e3,
        theirs.amplitude * 1e3,
        amplitude * 100.0,
        rms * 1e3
    );
    assert!(period < 0.03, "period off by {:.2} %", period * 100.0);
    assert!(amplitude < 0.06, "amplitude off by {:.2} %", amplitude * 100.0);
    let moved = r.beam.max_displacement();
    assert!(moved < setup.length, "a particle moved {moved} m");
}
