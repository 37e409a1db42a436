//! Particles that come and go: at step boundaries a system may lose particles and gain
//! new ones (open boundaries move them between a fluid and its zones). Each particle keeps
//! an id for its life (`Slot::creation`, the index at creation for the particles `add`
//! gave), new ones take the next id of their system, and a system stops with an error once
//! it would outgrow its capacity (`Scene::set_capacity`).

use super::Scene;
use crate::error::{input, Result};
use crate::storage::NEW;
use crate::system::FieldDataMut;
use crate::{Kernel, Real};

/// Room a system whose count changes gets, unless `Scene::set_capacity` says: twice its
/// particles at the start, and at least this many.
pub const MIN_CAPACITY: usize = 1024;

impl<T: Real, const D: usize, K: Kernel> Scene<T, D, K> {
    /// The most particles system `system` may hold while its count changes (open
    /// boundaries); by default twice its count at the start (at least `MIN_CAPACITY`).
    pub fn set_capacity(&mut self, system: usize, capacity: usize) {
        self.slots[system].capacity = Some(capacity);
    }

    /// The capacity of system `system` (see `set_capacity`).
    pub fn capacity(&self, system: usize) -> usize {
        let s = &self.slots[system];
        s.capacity
            .unwrap_or_else(|| (2 * s.initial_count).max(MIN_CAPACITY))
    }

    /// The ids of system `system`'s particles, slot by slot: the index at creation of
    /// the particles `add` gave, then the next free number for each particle added since.
    pub fn ids(&self, system: usize) -> Vec<u32> {
        let s = &self.slots[system];
        (0..s.system.len())
            .map(|i| s.creation_index(i) as u32)
            .collect()
    }

    /// Rebuilds system `system`'s storage at a step boundary: new slot s takes old slot
    /// `order[s]`, or a new particle (all zero, with a new id) where it is `storage::NEW`.
    /// Old slots not named are removed. Fails, changing nothing, past the capacity.
    pub(crate) fn regather(&mut self, system: usize, order: &[u32]) -> Result<()> {
        let capacity = self.capacity(system);
        let s = &mut self.slots[system];
        if order.len() > capacity {
            return input(format!(
                "system `{}` needs room for {} particles but its capacity is {capacity}: give it \
                 more (`Scene::set_capacity({system}, {})`, or the example's --capacity)",
                s.name,
                order.len(),
                (order.len() * 2).next_power_of_two()
            ));
        }
        let n = s.system.len();
        let ids: Vec<u32> = order
            .iter()
            .map(|&i| {
                if i == NEW {
                    s.next_id += 1;
                    s.next_id - 1
                } else {
                    s.creation.get(i as usize).copied().unwrap_or(i)
                }
            })
            .collect();
        debug_assert!(order.iter().all(|&i| i == NEW || (i as usize) < n));
        s.system.gather(order, s.allocated);
        s.creation = ids;
        s.grid_built = false;
        s.dynamic = true;
        Ok(())
    }

    /// Copies particle `i` of system `from` into particle `j` of system `to`, a system of
    /// the same type (`add_open_boundary` checks it): every field both allocate.
    pub(crate) fn copy_particle(&mut self, from: usize, i: usize, to: usize, j: usize) {
        let fields = self.slots[to].system.fields();
        for (g, info) in fields.iter().enumerate() {
            let both = [from, to].map(|s| self.slots[s].system.is_allocated(g));
            if !info.per_particle() || both != [true, true] {
                continue;
            }
            let values: Vec<T> = {
                let data = self.slots[from].system.field_data(g);
                (0..data.components()).map(|c| data.get(i, c)).collect()
            };
            set_particle(self.slots[to].system.field_data_mut(g), j, &values);
        }
    }
}

/// Writes particle `j`'s components (row-major for matrices, as `FieldData::get` reads).
pub(crate) fn set_particle<T: Real, const D: usize>(
    field: FieldDataMut<'_, T, D>,
    j: usize,
    values: &[T],
) {
    match field {
        FieldDataMut::Scalar(v) => v[j] = values[0],
        FieldDataMut::Vector(v) => {
            for (k, x) in values.iter().enumerate() {
                v[j][k] = *x;
            }
        }
        FieldDataMut::Matrix(v) => {
            for (k, x) in values.iter().enumerate() {
                v[j][(k / D, k % D)] = *x;
            }
        }
        FieldDataMut::Missing => {}
    }
}

/// Slot order that sorts particles by id (ascending). Ids are unique, so ids all below n
/// are a permutation of 0..n (no particle came or went): its inverse, without a sort.
pub fn by_id(ids: &[u32]) -> Vec<u32> {
    if ids.iter().all(|&id| (id as usize) < ids.len()) {
        return crate::storage::inverse(ids);
    }
    let mut order: Vec<u32> = (0..ids.len() as u32).collect();
    order.sort_unstable_by_key(|&s| ids[s as usize]);
    order
}
