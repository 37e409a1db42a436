//! The CPU backend: the pair and update loops (rayon), the integrators, and the executor
//! the driver advances, one step at a time, in the scene's own storage.

pub mod adaptive;
mod integrators;
mod loops;

pub use loops::{CpuPass, CpuStepLimit};

use crate::checkpoint::Registers;
use crate::driver::{land, Advance, Executor, Leg};
use crate::integrators::{Integrator, StepSize};
use crate::scene::Scene;
use crate::{Kernel, Real, Result};
use adaptive::Adaptive;
use std::time::Instant;

/// Advances a scene on the CPU, one step per `advance`.
pub struct CpuExecutor<T> {
    integrator: Integrator,
    /// The derivatives in storage belong to the current state (Verlet reuses them).
    fresh: bool,
    adaptive: Option<Adaptive<T>>,
}

impl<T: Real> CpuExecutor<T> {
    pub fn new<const D: usize, K: Kernel>(
        scene: &mut Scene<T, D, K>,
        integrator: Integrator,
        rule: &StepSize,
    ) -> Self {
        let adaptive = match integrator {
            Integrator::DormandPrince54(tol) => Some(Adaptive::new(tol, rule.dt(scene))),
            _ => None,
        };
        CpuExecutor {
            integrator,
            fresh: false,
            adaptive,
        }
    }
}

impl<T: Real, const D: usize, K: Kernel> Executor<T, D, K> for CpuExecutor<T> {
    fn advance(
        &mut self,
        scene: &mut Scene<T, D, K>,
        rule: &StepSize,
        leg: Leg,
        t: f64,
    ) -> Result<Advance> {
        if self.adaptive.is_none() {
            // Between steps: the adaptive integrator keeps per-particle registers of its
            // own, so its scenes keep their order and their particles.
            scene.sort_if_due();
            if scene.exchange_particles(t)? {
                // The new particles have no derivatives yet (Verlet reuses the last ones).
                self.fresh = false;
            }
        } else if scene.open_boundary_count() > 0 {
            return crate::error::input(
                "the adaptive integrator keeps per-particle registers across steps, so it cannot \
                 run open boundaries (their particles come and go): choose another integrator",
            );
        }
        let start = Instant::now();
        if let Some(a) = self.adaptive.as_mut() {
            let before = scene.times.rhs();
            let max = leg.remaining.min(rule.ceiling(scene));
            let dt = a.step(scene, max, t)?;
            let rhs = scene.times.rhs() - before;
            scene.times.integration += start.elapsed().as_secs_f64() - rhs;
            let crawl = (dt < leg.remaining && dt < leg.floor).then_some((0, dt));
            return Ok(Advance {
                dts: vec![dt],
                landed: dt >= leg.remaining,
                failed_dt: None,
                crawl,
            });
        }
        let ruled = rule.dt(scene);
        if ruled < leg.floor {
            return Ok(Advance {
                crawl: Some((0, ruled)),
                ..Default::default()
            });
        }
        let (dt, landed) = land(ruled, leg.remaining);
        scene.times.integration += start.elapsed().as_secs_f64();
        if dt.is_nan() || dt <= 0.0 {
            return Ok(Advance {
                failed_dt: Some(dt),
                ..Default::default()
            });
        }
        self.integrator.step(scene, dt, &mut self.fresh)?;
        Ok(Advance {
            dts: vec![dt],
            landed,
            ..Default::default()
        })
    }

    fn watchdog(
        &mut self,
        scene: &mut Scene<T, D, K>,
        _advance: &Advance,
        _before: (f64, u64),
        after: (f64, u64),
    ) -> Result<()> {
        let check = Instant::now();
        let checked = scene.check_finite(after.0, after.1);
        let seconds = check.elapsed().as_secs_f64();
        scene.times.integration += seconds;
        scene.times.watchdog += seconds;
        checked
    }

    fn sync(&mut self, _scene: &mut Scene<T, D, K>) -> Result<()> {
        Ok(())
    }

    fn on_host(&self) -> bool {
        true
    }

    fn registers(&self) -> Result<Registers> {
        if self.adaptive.is_some() {
            return crate::error::input(
                "the adaptive integrator (dp54) keeps per-particle registers and an error history \
                 that checkpoints do not hold: choose another integrator to checkpoint or restart",
            );
        }
        Ok(Registers {
            integrator: self.integrator.name(),
            fresh: self.fresh,
        })
    }

    fn restore_registers(&mut self, registers: Registers) {
        self.fresh = registers.fresh;
    }
}
