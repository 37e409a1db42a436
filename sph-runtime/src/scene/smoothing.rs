//! Smoothing lengths per system. A scene has one kernel; each system has its own smoothing
//! length, the scene's unless `set_smoothing_length` gives it another (a structure finer
//! than the fluid around it). A pass between two systems uses the larger of their two, the
//! larger support: the rule is symmetric, so W_ab = W_ba and the forces two systems exert
//! on each other stay equal and opposite, and a particle of the coarser system sees the
//! finer one over the whole of its own support.

use super::{Handle, Scene, Slot};
use crate::error::{input, Result};
use crate::kernel::KernelAt;
use crate::neighbors::CellGrid;
use crate::periodic::Periodic;
use crate::{Kernel, Real};

/// The smoothing length of a pass of system `a` over system `b`: the larger of theirs.
pub(crate) fn pair_smoothing_length<T: Real, const D: usize>(
    slots: &[Slot<T, D>],
    a: usize,
    b: usize,
) -> f64 {
    slots[a].h.max(slots[b].h)
}

/// The kernel of a pass of system `a` over system `b` (`pair_smoothing_length`).
pub(crate) fn pair_kernel<K: Kernel, T: Real, const D: usize>(
    slots: &[Slot<T, D>],
    a: usize,
    b: usize,
) -> KernelAt<K, T> {
    KernelAt::new(pair_smoothing_length(slots, a, b), D)
}

impl<T: Real, const D: usize, K: Kernel> Scene<T, D, K> {
    /// Gives `system` its own smoothing length (it has the scene's until then). Passes
    /// between two systems use the larger of theirs.
    pub fn set_smoothing_length<S>(&mut self, system: Handle<S>, h: f64) -> Result<()> {
        if !(h > 0.0 && h.is_finite()) {
            return input(format!(
                "the smoothing length of system `{}` must be positive and finite, got {h}",
                self.slots[system.index].name
            ));
        }
        let previous = std::mem::replace(&mut self.slots[system.index].h, h);
        if let Err(e) = self.make_periodic() {
            self.slots[system.index].h = previous;
            return Err(e);
        }
        self.prepared = false;
        Ok(())
    }

    /// The smoothing length of system `index`.
    pub fn smoothing_length(&self, index: usize) -> f64 {
        self.slots[index].h
    }

    /// The kernel at the smoothing length of system `index`.
    pub fn kernel_of(&self, index: usize) -> KernelAt<K, T> {
        KernelAt::new(self.slots[index].h, D)
    }

    /// The kernel of a pass of system `a` over system `b`: at the larger of their
    /// smoothing lengths.
    pub fn pair_kernel(&self, a: usize, b: usize) -> KernelAt<K, T> {
        pair_kernel(&self.slots, a, b)
    }

    /// The largest smoothing length of the scene's systems (the scene's own if larger).
    pub fn largest_smoothing_length(&self) -> f64 {
        self.slots
            .iter()
            .map(|s| s.h)
            .fold(self.kernel.h.f64(), f64::max)
    }

    /// The periodic axes from the box `set_periodic` was given, in cells at least the
    /// largest support wide, on every system's grid.
    pub(crate) fn make_periodic(&mut self) -> Result<()> {
        let Some((lo, hi, axes)) = &self.periodic_box else {
            return Ok(());
        };
        let radius = KernelAt::<K, T>::new(self.largest_smoothing_length(), D).radius;
        let p = Periodic::new(lo, hi, axes, radius.f64())?;
        for s in &mut self.slots {
            s.grid.set_periodic(p.clone());
            s.grid_built = false;
        }
        self.periodic = Some(p).filter(|p| !p.is_empty());
        self.prepared = false;
        Ok(())
    }

    /// Sizes the grid of every searched system to the largest support of the passes that
    /// search it (`Scene::prepare`), so one cell around a particle holds all it sees.
    pub(crate) fn size_grids(&mut self) {
        let mut radius: Vec<Option<T>> = vec![None; self.slots.len()];
        for p in self.setup_passes.iter().chain(&self.passes) {
            let u = p.usage();
            let Some(b) = u.b.filter(|_| u.is_pair && !u.initial) else {
                continue;
            };
            let r = pair_kernel::<K, T, D>(&self.slots, u.a, b).radius;
            radius[b] = Some(radius[b].map_or(r, |q: T| if r > q { r } else { q }));
        }
        for (s, r) in self.slots.iter_mut().zip(radius) {
            let Some(r) = r.filter(|&r| r != s.grid.radius()) else {
                continue;
            };
            s.grid = CellGrid::new(r);
            if let Some(p) = &self.periodic {
                s.grid.set_periodic(p.clone());
            }
            s.grid_built = false;
        }
    }
}
