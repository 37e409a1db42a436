//! The integrators on the CPU, each written once: a step of the fixed-step schemes over
//! every system's storage (the per-system kernels the system macro generates), and the
//! adaptive pair in `adaptive`.

use crate::integrators::{Integrator, CK_A, CK_B};
use crate::scene::Scene;
use crate::{Kernel, Real, Result};
use std::time::Instant;

impl Integrator {
    /// Advances the scene by `dt`. `fresh` says whether the derivatives in storage belong to
    /// the current state (Verlet reuses them); it is updated.
    pub fn step<T: Real, const D: usize, K: Kernel>(
        &self,
        scene: &mut Scene<T, D, K>,
        dt: f64,
        fresh: &mut bool,
    ) -> Result<()> {
        let dt_t = T::of(dt);
        let before = scene.times.rhs();
        let start = Instant::now();
        match self {
            Integrator::SymplecticEuler => {
                scene.rhs()?;
                for s in &mut scene.slots {
                    s.system.kick(dt_t);
                    s.system.drift(dt_t);
                }
                scene.wrap_positions();
                *fresh = false;
            }
            Integrator::VerletKdk => {
                if !*fresh {
                    scene.rhs()?;
                }
                let half = T::of(0.5 * dt);
                for s in &mut scene.slots {
                    s.system.kick(half);
                    s.system.drift(dt_t);
                }
                scene.wrap_positions();
                scene.rhs()?;
                for s in &mut scene.slots {
                    s.system.kick(half);
                }
                *fresh = true;
            }
            Integrator::CarpenterKennedy2N54 => {
                for stage in 0..5 {
                    scene.rhs()?;
                    let (a, b) = (T::of(CK_A[stage]), T::of(CK_B[stage]));
                    for s in &mut scene.slots {
                        s.system.lsrk_stage(a, b, dt_t);
                    }
                    scene.wrap_positions();
                }
                *fresh = false;
            }
            Integrator::DormandPrince54(_) => {
                unreachable!("the adaptive integrator chooses its own steps (`run`)")
            }
        }
        let rhs = scene.times.rhs() - before;
        scene.times.integration += start.elapsed().as_secs_f64() - rhs;
        Ok(())
    }
}
