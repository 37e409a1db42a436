//! The step limits a scene names: per system, a bound on the step size at each particle
//! (`#[sph::step_limit]`); the step is the least of them all. The runtime has no step-size
//! formula of its own: each method supplies its bounds (the CFL condition of a fluid, the
//! P-wave of a solid, the travel of a grain).

use crate::cpu::CpuStepLimit;
use crate::system::{ParticleSystem, StepLimitTerm};
use crate::Real;
use std::marker::PhantomData;

/// A step limit as the plan sees it: its system, the fields it reads, its WGSL.
pub trait StepLimitPass<T: Real, const D: usize>: CpuStepLimit<T, D> + Send + Sync {
    fn system(&self) -> usize;
    fn name(&self) -> &'static str;
    fn reads(&self) -> &'static [&'static str];
    /// The compute module that reduces the bound over the system's particles on the GPU.
    fn wgsl_module(&self) -> String;
}

pub struct StepLimitOf<A, L> {
    pub a: usize,
    pub(crate) _p: PhantomData<fn() -> (A, L)>,
}

impl<T, const D: usize, A, L> StepLimitPass<T, D> for StepLimitOf<A, L>
where
    T: Real,
    A: ParticleSystem<T, D>,
    L: StepLimitTerm<T, D, A> + Send + Sync + 'static,
{
    fn system(&self) -> usize {
        self.a
    }
    fn name(&self) -> &'static str {
        L::NAME
    }
    fn reads(&self) -> &'static [&'static str] {
        L::READS
    }
    fn wgsl_module(&self) -> String {
        let mut functions = Vec::new();
        L::wgsl_functions(&mut functions);
        crate::wgsl::step_limit_module(D, A::FIELDS, L::NAME, L::WGSL, &functions)
    }
}

/// The least of the bounds, as a step size: a bound that is not a positive number (NaN,
/// zero, negative) gives 0, which the driver refuses as a step.
pub(crate) fn least<T: Real>(a: T, b: T) -> T {
    let clean = |x: T| if x > T::zero() { x } else { T::zero() };
    crate::dsl::min(clean(a), clean(b))
}

impl<T: Real, const D: usize, K: crate::Kernel> super::Scene<T, D, K> {
    /// The least step limit over every system's particles (infinite where the scene names
    /// none), at CFL number `cfl`, each at its system's smoothing length.
    pub fn step_limit_at(&mut self, cfl: T) -> f64 {
        // The limits read fields the plan allocates; a scene it refuses has no step.
        if self.prepare().is_err() {
            return f64::NAN;
        }
        let slots = &mut self.slots;
        self.step_limits
            .iter()
            .map(|l| {
                let h = T::of(slots[l.system()].h);
                l.least(slots, &crate::system::Step { h, cfl })
            })
            .fold(T::of(f64::INFINITY), least)
            .f64()
    }

    /// The names of the step limits, each with its system (`fluid: fluid_step`).
    pub fn step_limit_names(&self) -> Vec<String> {
        self.step_limits
            .iter()
            .map(|l| format!("{}: {}", self.slots[l.system()].name, l.name()))
            .collect()
    }
}
