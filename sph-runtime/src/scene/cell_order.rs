//! The CPU's storage in cell order: at step boundaries the particles of each searched
//! system are sorted by the cell of the neighbour grid (the grid's own stable counting
//! sort), so that a particle's neighbours lie close together in memory. The scene keeps
//! each particle's index at creation, reports and writes particles by it, and restores
//! creation order at the end of a run.

use super::Scene;
use crate::{FieldMask, Kernel, Real};

/// Particles move less than a tenth of their spacing per step, so their memory order
/// decays over many steps; sorting every tenth step costs a fraction of a percent (the
/// gather of every field costs about what an update pass does). Measured on the dam break
/// at a million particles created in random order: 1.1 M particle-RHS/s unsorted, 6.2 M
/// sorted (as fast as the lattice's own order, 6.6 M).
pub const DEFAULT_CELL_SORT: usize = 10;

/// Whether the step about to be taken sorts, counting it in `steps_unsorted`: the first
/// step of a run, then every `every`-th (0: never). The rhythm of both backends.
pub(crate) fn sort_due(steps_unsorted: &mut usize, every: usize) -> bool {
    if every == 0 {
        return false;
    }
    let due = *steps_unsorted == 0;
    *steps_unsorted = (*steps_unsorted + 1) % every;
    due
}

impl<T: Real, const D: usize, K: Kernel> Scene<T, D, K> {
    /// Sorts the CPU's storage by cell on the first step of a run and then every `every`
    /// steps (0: never; `DEFAULT_CELL_SORT`). While a run goes, storage slot i of a sorted
    /// system need not hold the particle created i-th: `Slot::creation_index` says which
    /// it holds; the watchdog,
    /// the crawl guard and the VTK output name and write particles by their index at
    /// creation, and a run ends with the storage back in creation order. Systems with
    /// fixed neighbours (initial-configuration passes) keep their order.
    pub fn set_cell_sort(&mut self, every: usize) {
        self.cell_sort_every = every;
    }

    /// Reorders system `system`'s particles before a run: slot s takes the particle in
    /// slot `order[s]` (a permutation of 0..len), in every field. The new order is the
    /// creation order from then on. Panics if `order` is not a permutation.
    pub fn permute(&mut self, system: usize, order: &[u32]) {
        let s = &mut self.slots[system];
        let n = s.system.len();
        let mut seen = vec![false; n];
        assert!(
            order.len() == n
                && order
                    .iter()
                    .all(|&i| (i as usize) < n && !std::mem::replace(&mut seen[i as usize], true)),
            "Scene::permute takes a permutation of the {n} particles of `{}`",
            s.name
        );
        s.system.gather(order, FieldMask::MAX);
        s.creation.clear();
        s.grid_built = false;
        self.prepared = false;
    }

    /// The index at creation of the particle in slot `i` of system `system`'s storage.
    pub fn creation_index(&self, system: usize, i: usize) -> usize {
        self.slots[system].creation_index(i)
    }

    /// At a step boundary: sorts the searched systems by the cells of their last grid if
    /// a sort is due. A system that does not move is sorted once.
    pub(crate) fn sort_if_due(&mut self) {
        if !sort_due(&mut self.steps_unsorted, self.cell_sort_every) {
            return;
        }
        let start = std::time::Instant::now();
        let orders = self
            .pending_sort
            .take()
            .unwrap_or_else(|| self.sort_orders());
        for (s, order) in self.slots.iter_mut().zip(orders) {
            let Some(order) = order else {
                continue;
            };
            s.system.gather(&order, FieldMask::MAX);
            s.creation = if s.creation.is_empty() {
                order
            } else {
                order.iter().map(|&i| s.creation[i as usize]).collect()
            };
            s.grid_built = false;
        }
        self.times.sorting += start.elapsed().as_secs_f64();
    }

    /// The order each system's storage takes at a sort: by the cells of its last grid
    /// (`None`: it keeps its order).
    pub(crate) fn sort_orders(&self) -> Vec<Option<Vec<u32>>> {
        let sortable = self.sortable();
        self.slots
            .iter()
            .zip(sortable)
            .map(|(s, sortable)| {
                let sorted_for_good = !s.moves() && !s.creation.is_empty();
                if !sortable || !s.grid_built || sorted_for_good {
                    return None;
                }
                let order = s.grid.order();
                (order.len() == s.system.len()).then(|| order.to_vec())
            })
            .collect()
    }

    /// Which systems may be stored in cell order (on either backend): the searched ones
    /// whose indices no fixed neighbour list of an initial-configuration pass holds,
    /// neither as the list's owner nor as its neighbours.
    pub(crate) fn sortable(&self) -> Vec<bool> {
        let fixed: Vec<usize> = self
            .slots
            .iter()
            .flat_map(|s| s.initial_neighbors.iter().map(|(b, _)| *b))
            .collect();
        let sort = self.cell_sort_every > 0;
        (0..self.slots.len())
            .map(|i| {
                let s = &self.slots[i];
                sort && s.searched && s.initial_neighbors.is_empty() && !fixed.contains(&i)
            })
            .collect()
    }

    /// Puts every sorted system's storage back in creation order (the end of a run): by
    /// id, which for a system whose particles came and went keeps the ids it has.
    pub fn restore_creation_order(&mut self) {
        for s in &mut self.slots {
            if s.creation.is_empty() {
                continue;
            }
            let order = super::by_id(&s.creation);
            s.system.gather(&order, FieldMask::MAX);
            s.creation = order.iter().map(|&i| s.creation[i as usize]).collect();
            if s.creation
                .iter()
                .enumerate()
                .all(|(i, &id)| id as usize == i)
            {
                s.creation.clear();
            }
            s.grid_built = false;
        }
        self.steps_unsorted = 0;
        self.pending_sort = None;
    }
}
