//! Helpers shared by the integration tests.

/// Whether the GPU tests can run. Outside CI a machine without an adapter skips them and
/// says so; in CI (`CI` set) a missing adapter fails the test, so the GPU suite cannot
/// pass by skipping.
#[allow(dead_code)]
pub fn gpu_available() -> bool {
    match sph::gpu::gpu() {
        Ok(_) => true,
        Err(e) if std::env::var_os("CI").is_some() => panic!("CI is set, but {e}"),
        Err(e) => {
            eprintln!("SKIPPED (no GPU adapter; set CI=1 to make this a failure): {e}");
            false
        }
    }
}

/// Instantiates a test case `fn name<T: Real>(backend: Backend)` per backend: `name::cpu`
/// (in f64) and `name::gpu` (in f32, the GPU's precision).
#[macro_export]
macro_rules! on_both_backends {
    ($($name:ident),+ $(,)?) => {$(
        mod $name {
            #[test]
            fn cpu() {
                super::$name::<f64>(sph::integrators::Backend::Cpu)
            }
            #[test]
            fn gpu() {
                if $crate::common::gpu_available() {
                    super::$name::<f32>(sph::integrators::Backend::Gpu)
                }
            }
        }
    )+};
}

/// One right-hand-side evaluation of a scene on a backend, with the results in `scene`.
#[allow(dead_code)]
pub fn evaluate<T: sph::Real, const D: usize, K: sph::Kernel>(
    scene: &mut sph::Scene<T, D, K>,
    backend: sph::integrators::Backend,
) {
    match backend {
        sph::integrators::Backend::Cpu => scene.rhs().unwrap(),
        sph::integrators::Backend::Gpu => {
            let gpu = sph::gpu::gpu().unwrap();
            let integrator = sph::integrators::Integrator::SymplecticEuler;
            let mut device = sph::gpu::DeviceScene::new(gpu, scene, integrator).unwrap();
            device.evaluate();
            device.download(scene).unwrap();
        }
    }
}

/// Every allocated per-particle field of every system, as bits.
#[allow(dead_code)]
pub fn state<T: sph::Real, const D: usize, K: sph::Kernel>(
    scene: &sph::Scene<T, D, K>,
) -> Vec<(String, Vec<u64>)> {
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
