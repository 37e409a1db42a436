//! The adaptive embedded Runge-Kutta integrator: Dormand & Prince's 5(4) pair (1980), whose
//! fourth-order companion estimates the local error of each step, with a PI step-size
//! controller (Gustafsson 1991, as in Hairer & Wanner's DOPRI5). Stiff structures, whose
//! sound speed makes the CFL bound very cautious, take the steps their accuracy allows.
//! The last stage is evaluated at the new state, so it serves as the next step's first
//! (first same as last): six evaluations per accepted step.

use crate::error::{input, Result};
use crate::scene::Scene;
use crate::system::{FieldData, FieldDataMut};
use crate::wgsl::integrated_fields;
use crate::{Kernel, Real};
use rayon::prelude::*;

/// Absolute and relative tolerances of the local error.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Tolerances {
    pub abs: f64,
    pub rel: f64,
}

impl Tolerances {
    /// TrixiParticles' choice for its structures (abstol 1e-6, reltol 1e-4).
    pub const DEFAULT: Tolerances = Tolerances {
        abs: 1e-6,
        rel: 1e-4,
    };
}

impl Default for Tolerances {
    fn default() -> Self {
        Tolerances::DEFAULT
    }
}

const STAGES: usize = 7;
/// The stage weights (the nodes are 0, 1/5, 3/10, 4/5, 8/9, 1, 1; the right-hand side
/// does not depend on time).
const A: [[f64; 6]; STAGES] = [
    [0.0; 6],
    [0.2, 0.0, 0.0, 0.0, 0.0, 0.0],
    [3.0 / 40.0, 9.0 / 40.0, 0.0, 0.0, 0.0, 0.0],
    [44.0 / 45.0, -56.0 / 15.0, 32.0 / 9.0, 0.0, 0.0, 0.0],
    [
        19372.0 / 6561.0,
        -25360.0 / 2187.0,
        64448.0 / 6561.0,
        -212.0 / 729.0,
        0.0,
        0.0,
    ],
    [
        9017.0 / 3168.0,
        -355.0 / 33.0,
        46732.0 / 5247.0,
        49.0 / 176.0,
        -5103.0 / 18656.0,
        0.0,
    ],
    // The fifth-order solution (b), at which the last stage is evaluated.
    [
        35.0 / 384.0,
        0.0,
        500.0 / 1113.0,
        125.0 / 192.0,
        -2187.0 / 6784.0,
        11.0 / 84.0,
    ],
];
/// b - b_hat: the fifth- minus the fourth-order weights.
const E: [f64; STAGES] = [
    71.0 / 57600.0,
    0.0,
    -71.0 / 16695.0,
    71.0 / 1920.0,
    -17253.0 / 339200.0,
    22.0 / 525.0,
    -1.0 / 40.0,
];

/// Steps rejected in a row before the run gives up.
const MAX_REJECTIONS: usize = 40;

/// One integrated field of one system: where its values and its rate live.
struct Register<T> {
    slot: usize,
    field: usize,
    rate: usize,
    y0: Vec<T>,
    k: [Vec<T>; STAGES],
}

/// The controller's memory between steps.
pub struct Adaptive<T> {
    pub tolerances: Tolerances,
    registers: Vec<Register<T>>,
    /// The next step size to try.
    proposal: f64,
    previous_error: f64,
    /// The first stage is the last stage of the step before (or not yet evaluated).
    fsal: bool,
}

fn flat<T: Real, const D: usize>(data: FieldData<'_, T, D>) -> &[T] {
    data.as_reals()
}

fn flat_mut<T: Real, const D: usize>(data: FieldDataMut<'_, T, D>) -> &mut [T] {
    data.into_reals()
}

impl<T: Real> Adaptive<T> {
    pub fn new(tolerances: Tolerances, first_step: f64) -> Self {
        Adaptive {
            tolerances,
            registers: Vec::new(),
            proposal: first_step,
            previous_error: 1e-4,
            fsal: false,
        }
    }

    fn bind<const D: usize, K: Kernel>(&mut self, scene: &Scene<T, D, K>) {
        if !self.registers.is_empty() {
            return;
        }
        for (s, slot) in scene.slots.iter().enumerate() {
            let fields = slot.system.fields();
            let allocated: Vec<bool> = (0..fields.len())
                .map(|f| slot.system.is_allocated(f))
                .collect();
            for (field, rate) in integrated_fields(fields, &allocated) {
                self.registers.push(Register {
                    slot: s,
                    field,
                    rate,
                    y0: Vec::new(),
                    k: Default::default(),
                });
            }
        }
    }

    /// Writes y0 + dt sum_j a_j k_j into the fields.
    fn set_stage<const D: usize, K: Kernel>(&self, scene: &mut Scene<T, D, K>, a: &[f64], dt: f64) {
        for r in &self.registers {
            let y = flat_mut(scene.slots[r.slot].system.field_data_mut(r.field));
            let coef: Vec<(T, &[T])> = a
                .iter()
                .zip(&r.k)
                .filter(|(c, _)| **c != 0.0)
                .map(|(c, k)| (T::of(c * dt), k.as_slice()))
                .collect();
            y.par_iter_mut()
                .enumerate()
                .with_min_len(4096)
                .for_each(|(i, y)| {
                    let mut v = r.y0[i];
                    for (c, k) in &coef {
                        v += *c * k[i];
                    }
                    *y = v;
                });
        }
        scene.wrap_positions();
    }

    fn store_rates<const D: usize, K: Kernel>(&mut self, scene: &Scene<T, D, K>, stage: usize) {
        for r in &mut self.registers {
            let rate = flat(scene.slots[r.slot].system.field_data(r.rate));
            r.k[stage].clear();
            r.k[stage].extend_from_slice(rate);
        }
    }

    /// The error norm: the root mean square of the error estimate over the tolerance,
    /// taken over every integrated component.
    fn error<const D: usize, K: Kernel>(&self, scene: &Scene<T, D, K>, dt: f64) -> f64 {
        let (atol, rtol) = (self.tolerances.abs, self.tolerances.rel);
        let mut sum = 0.0;
        let mut count = 0usize;
        for r in &self.registers {
            let y1 = flat(scene.slots[r.slot].system.field_data(r.field));
            count += y1.len();
            sum += (0..y1.len())
                .into_par_iter()
                .with_min_len(4096)
                .map(|i| {
                    let e: f64 = (0..STAGES).map(|s| E[s] * r.k[s][i].f64()).sum::<f64>() * dt;
                    let scale = atol + rtol * r.y0[i].f64().abs().max(y1[i].f64().abs());
                    (e / scale).powi(2)
                })
                .sum::<f64>();
        }
        (sum / count.max(1) as f64).sqrt()
    }

    /// Advances the scene by one accepted step of at most `max_dt` (the distance to the
    /// next stop, or a physical bound); returns the step taken.
    pub fn step<const D: usize, K: Kernel>(
        &mut self,
        scene: &mut Scene<T, D, K>,
        max_dt: f64,
        t: f64,
    ) -> Result<f64> {
        self.bind(scene);
        for r in &mut self.registers {
            let y = flat(scene.slots[r.slot].system.field_data(r.field));
            r.y0.clear();
            r.y0.extend_from_slice(y);
        }
        if !self.fsal {
            scene.rhs()?;
            self.store_rates(scene, 0);
        }
        let mut rejections = 0;
        loop {
            let (dt, _) = crate::integrators::land(self.proposal, max_dt);
            for stage in 1..STAGES {
                self.set_stage(scene, &A[stage][..stage], dt);
                scene.rhs()?;
                self.store_rates(scene, stage);
            }
            let err = self.error(scene, dt);
            if err.is_finite() && err <= 1.0 {
                // PI control on accepted steps; a step shortened to land keeps the proposal.
                let factor =
                    (0.9 * err.max(1e-10).powf(-0.7 / 5.0) * self.previous_error.powf(0.4 / 5.0))
                        .clamp(0.2, 5.0);
                if dt >= 0.999 * self.proposal {
                    self.proposal = dt * factor;
                } else {
                    self.proposal = self.proposal.max(dt * factor);
                }
                self.previous_error = err.max(1e-4);
                for r in &mut self.registers {
                    r.k.swap(0, STAGES - 1);
                }
                self.fsal = true;
                return Ok(dt);
            }
            if !err.is_finite() {
                scene.check_finite(t + dt, 0)?;
            }
            rejections += 1;
            if rejections > MAX_REJECTIONS {
                return input(format!(
                    "the adaptive integrator rejected {MAX_REJECTIONS} steps in a row at t = {t} (last dt = {dt:e}): \
                     loosen the tolerances or look for an unstable term"
                ));
            }
            let shrink = if err.is_finite() {
                (0.9 * err.powf(-0.2)).clamp(0.2, 1.0)
            } else {
                0.2
            };
            self.proposal = dt * shrink;
            // Back to the start of the step; its first stage is still valid.
            self.set_stage(scene, &[], 0.0);
        }
    }
}
