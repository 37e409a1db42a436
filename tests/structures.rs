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
    let worst =
        s.f.iter()
            .map(|f| (f - a).abs().max().f64())
            .fold(0.0, f64::max);
    assert!(
        worst < tol,
        "F differs from the imposed gradient by {worst:e}"
    );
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
        wall_limit: None,
        step_floor: sph::scene::DEFAULT_STEP_FLOOR,
        force_integrator: false,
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
    assert!(
        amplitude < 0.06,
        "amplitude off by {:.2} %",
        amplitude * 100.0
    );
    let moved = r.beam.max_displacement();
    assert!(moved < setup.length, "a particle moved {moved} m");
}

fn tip_uy<T: Real>(integrator: Integrator, backend: Backend, t_end: f64) -> Vec<(f64, f64)> {
    let mut opts = beam_options(t_end, backend);
    opts.integrator = integrator;
    let r = run_beam::<T, WendlandC2>(&BeamSetup::new(3), &opts).unwrap();
    r.tip.iter().map(|t| (t.0, t.2)).collect()
}

/// The largest difference between two tip curves sampled at the same times, over the
/// largest |uy| of the first.
fn curve_difference(a: &[(f64, f64)], b: &[(f64, f64)]) -> f64 {
    assert_eq!(a.len(), b.len(), "the curves are sampled at the same times");
    let scale = a.iter().map(|p| p.1.abs()).fold(0.0, f64::max);
    let diff = a
        .iter()
        .zip(b)
        .map(|(p, q)| {
            assert!((p.0 - q.0).abs() < 1e-9);
            (p.1 - q.1).abs()
        })
        .fold(0.0, f64::max);
    diff / scale
}

/// The same beam (3 across, 0.5 s, 2N54 in f32) on the CPU and on the GPU: the tip's uy
/// curves differ by rounding only (4e-6 of the deflection measured); bound 1e-4.
#[test]
fn beam_tip_agrees_on_cpu_and_gpu() {
    if !common::gpu_available() {
        return;
    }
    let ck = Integrator::CarpenterKennedy2N54;
    let cpu = tip_uy::<f32>(ck, Backend::Cpu, 0.5);
    let gpu = tip_uy::<f32>(ck, Backend::Gpu, 0.5);
    let d = curve_difference(&cpu, &gpu);
    eprintln!("beam tip, CPU vs GPU: {:.3e} of the deflection", d);
    assert!(d < 1e-4, "CPU and GPU tip curves differ by {:.3e}", d);
}

/// The adaptive Dormand-Prince 5(4) integrator (tolerances 1e-6 absolute, 1e-4 relative)
/// follows the fixed-step 2N54 solution to within 0.1 % of the deflection (1.4e-5 measured).
#[test]
fn adaptive_integrator_follows_fixed_steps() {
    let ck = tip_uy::<f64>(Integrator::CarpenterKennedy2N54, Backend::Cpu, 0.5);
    let dp = tip_uy::<f64>(
        Integrator::DormandPrince54(sph::adaptive::Tolerances::default()),
        Backend::Cpu,
        0.5,
    );
    let d = curve_difference(&ck, &dp);
    eprintln!("beam tip, dp54 vs ck2n54: {:.3e} of the deflection", d);
    assert!(d < 1e-3, "the adaptive run differs by {:.3} %", d * 100.0);
}

/// The 2D falling sphere at low resolution (dp = 0.04 m, 0.6 s): the sphere enters the
/// water (its centre goes below the initial surface), stays in one piece (no particle
/// more than two spacings from its nearest neighbour), no water particle ends inside it,
/// and the watchdog finds nothing non-finite.
#[test]
fn falling_sphere_enters_the_water_in_one_piece() {
    use sph::scenes::falling_sphere::{run_falling_sphere, FallingSphereSetup};
    let setup = FallingSphereSetup::new(0.04);
    let mut opts = beam_options(0.6, Backend::Cpu);
    opts.cfl = 0.5;
    let r = run_falling_sphere::<f64, 2, WendlandC2>(&setup, &opts).unwrap();
    let lowest = r
        .centre
        .iter()
        .map(|c| c.1[1])
        .fold(f64::INFINITY, f64::min);
    let gap = r.case.largest_gap();
    let inside = r.case.fluid_inside();
    eprintln!(
        "falling sphere: lowest centre {lowest:.3} m, largest gap {gap:.2} dp, {inside} inside"
    );
    assert!(
        lowest < setup.water_depth,
        "the sphere stayed above the water ({lowest} m)"
    );
    assert!(
        gap <= 2.0,
        "a sphere particle is {gap:.2} spacings from its nearest neighbour"
    );
    assert_eq!(inside, 0, "{inside} water particles inside the sphere");
}
