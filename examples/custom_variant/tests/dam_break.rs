//! The user-written variant runs the dam break on both backends: the front moves out as
//! a dam break's does (Martin & Moyce's Z = 1 + T^2 / 2 ... at early times Z grows by
//! about T^2 / 2), and both backends agree.

use custom_variant::{dam_break, front, step_size, H};
use sph::integrators::{run_on, Backend, Integrator};
use sph::Real;

fn front_after<T: Real>(backend: Backend, t: f64) -> f64 {
    let mut case = dam_break::<T>(10).unwrap();
    let step = step_size();
    run_on(
        backend,
        &mut case.scene,
        Integrator::CarpenterKennedy2N54,
        step,
        t,
        &mut [],
    )
    .unwrap();
    front(&case)
}

#[test]
fn the_front_moves_out_on_both_backends() {
    // At t = 0.2 s (T = 1.14) the front of a 2H-wide column has moved about 0.3 H.
    let cpu = front_after::<f64>(Backend::Cpu, 0.2);
    assert!(cpu > 2.1 * H && cpu < 2.8 * H, "front at {cpu}");
    let gpu_ok = sph::gpu::gpu().is_ok();
    if !gpu_ok && std::env::var_os("CI").is_none() {
        eprintln!("SKIPPED the GPU half: no adapter");
        return;
    }
    let gpu = front_after::<f32>(Backend::Gpu, 0.2);
    assert!((gpu - cpu).abs() < 0.02 * H, "GPU front {gpu}, CPU {cpu}");
}
