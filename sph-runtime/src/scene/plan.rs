//! The plan, built once at `prepare`: which fields each system allocates and clears, which
//! systems are searched, the checks on the passes and the initial data, the fixed
//! neighbours of initial-configuration passes, and the set-up passes.

use super::{mask_of, Scene, Slot};
use crate::error::{input, Result};
use crate::neighbors::{NeighborList, NeighborSearch};
use crate::system::{FieldInfo, Role};
use crate::{FieldMask, Kernel, Real, Vector};
use rayon::prelude::*;

/// Per pass: the fields it writes and reads, as bit masks over its systems' fields.
pub(crate) struct PassFields {
    pub(crate) a: usize,
    pub(crate) writes: FieldMask,
    pub(crate) reads_a: FieldMask,
    pub(crate) b: Option<(usize, FieldMask)>,
}

impl<T: Real, const D: usize, K: Kernel> Scene<T, D, K> {
    /// Allocates what the terms use, checks that every pass reads only what it does not
    /// write, that initial data is given and finite. Called before the first evaluation.
    pub fn prepare(&mut self) -> Result<()> {
        if self.prepared {
            return Ok(());
        }
        for s in &mut self.slots {
            s.used = 0;
            s.cleared = 0;
            s.allocated = 0;
            s.searched = false;
        }
        self.size_grids();
        let setup = self.setup_passes.len();
        for (index, p) in self.setup_passes.iter().chain(&self.passes).enumerate() {
            let u = p.usage();
            let name_a = self.slots[u.a].name.clone();
            let fa = self.slots[u.a].system.fields();
            for f in u.writes.iter() {
                let i = fa.iter().position(|x| x.name == *f).unwrap();
                if index >= setup && (u.is_pair || fa[i].role == Role::Derivative) {
                    self.slots[u.a].cleared |= 1 << i;
                }
            }
            let reference = |fields: &[FieldInfo]| {
                fields
                    .iter()
                    .position(|f| f.role == Role::Reference)
                    .map_or(0, |i| 1 << i)
            };
            self.slots[u.a].used |= mask_of(fa, &u.reads_a) | mask_of(fa, &u.writes);
            if u.initial {
                self.slots[u.a].used |= reference(fa);
            }
            if let Some(b) = u.b {
                let fb = self.slots[b].system.fields();
                self.slots[b].used |= mask_of(fb, &u.reads_b);
                if u.initial {
                    self.slots[b].used |= reference(fb);
                } else {
                    self.slots[b].searched = true;
                }
                if u.is_pair {
                    let read_back: Vec<&str> = u
                        .writes
                        .iter()
                        .filter(|w| u.reads_a.contains(w) || (b == u.a && u.reads_b.contains(w)))
                        .copied()
                        .collect();
                    if !read_back.is_empty() {
                        return input(format!(
                            "{}: it reads {:?} of `{name_a}`, which the same pass accumulates; \
                             split the terms into two passes, or read the value in an update",
                            p.describe(&self.slots),
                            read_back
                        ));
                    }
                }
            }
        }
        for l in &self.step_limits {
            let s = &mut self.slots[l.system()];
            s.used |= mask_of(s.system.fields(), l.reads());
        }
        self.check_reads_are_written()?;
        for s in &mut self.slots {
            let fields = s.system.fields();
            let n = s.system.len();
            for (i, f) in fields.iter().enumerate() {
                // Position and velocity always move; a state field (and its derivative)
                // only where a term reads or writes one of them, so a grain's spin costs
                // nothing in a scene without friction.
                if f.role == Role::Param && s.used & (1 << i) != 0 {
                    let data = s.system.field_data(i);
                    if (0..data.components()).any(|c| data.get(0, c).is_unset()) {
                        return input(format!(
                            "parameter `{}` of system `{}` is read by the scene's terms but was \
                             never set: set it (`system.{} = ...`) before running",
                            f.name, s.name, f.name
                        ));
                    }
                }
                let moves = matches!(f.role, Role::Position | Role::Velocity);
                let state_used = f.role == Role::State
                    && crate::system::derivative_index(fields, i)
                        .is_some_and(|d| s.used & (1 << d) != 0);
                if !f.per_particle() || !(moves || state_used || s.used & (1 << i) != 0) {
                    continue;
                }
                s.allocated |= 1 << i;
                if s.system.is_allocated(i) {
                    continue;
                }
                let given = s.system.field_data(i).len();
                if given != 0 {
                    return input(format!(
                        "field `{}` of system `{}` has {given} values for {n} particles",
                        f.name, s.name
                    ));
                }
                // A per-contact field starts from no contact (zero values, free slots).
                if (f.role == Role::State || f.is_given())
                    && f.group.is_empty()
                    && s.used & (1 << i) != 0
                {
                    return input(format!(
                        "field `{}` of system `{}` is used by the scene's terms but was not given: \
                         set it (one value per particle) before running",
                        f.name, s.name
                    ));
                }
                s.system.allocate(i);
            }
        }
        // The zones' references, as the first evaluation needs them.
        self.write_references(0.0);
        self.pass_fields = self
            .passes
            .iter()
            .map(|p| {
                let u = p.usage();
                let fa = self.slots[u.a].system.fields();
                PassFields {
                    a: u.a,
                    writes: mask_of(fa, &u.writes),
                    reads_a: mask_of(fa, &u.reads_a),
                    b: u.b
                        .map(|b| (b, mask_of(self.slots[b].system.fields(), &u.reads_b))),
                }
            })
            .collect();
        *self.born.lock().unwrap() = None;
        self.check_finite(0.0, 0)?;
        self.find_initial_neighbors();
        self.run_setup();
        self.check_finite(0.0, 0)?;
        self.check_neighbor_counts()?;
        if let Some(p) = &self.periodic {
            for s in &self.slots {
                for (i, x) in s.system.positions().iter().enumerate() {
                    let xs: Vec<f64> = x.iter().map(|v| v.f64()).collect();
                    if let Some(axis) = p.axis_outside(&xs) {
                        return input(format!(
                            "particle {i} of system `{}` at {xs:?} is outside the periodic box \
                             along axis {axis}: place every particle inside the box",
                            s.name
                        ));
                    }
                }
            }
        }
        self.prepared = true;
        Ok(())
    }

    /// Refuses a pass that reads a computed field (`#[aux]`, `#[advection]`) of a system
    /// that no earlier pass writes, set-up passes included: it would read zero, or what
    /// the last evaluation left. Fields declared `#[aux(or_zero)]` are meant to read zero
    /// (or the values given) where no pass writes them.
    fn check_reads_are_written(&self) -> Result<()> {
        let mut written = vec![0 as FieldMask; self.slots.len()];
        for p in self.setup_passes.iter().chain(&self.passes) {
            let u = p.usage();
            let reads = std::iter::once((u.a, &u.reads_a)).chain(u.b.map(|b| (b, &u.reads_b)));
            for (s, names) in reads {
                let fields = self.slots[s].system.fields();
                // An update may read what it writes itself (it computes the value first);
                // a pair pass may not, which the check above refuses.
                let own = |name: &str| s == u.a && u.writes.contains(&name);
                for name in names.iter().filter(|n| !own(n)) {
                    let Some(i) = fields.iter().position(|f| f.name == *name) else {
                        continue;
                    };
                    let f = &fields[i];
                    let computed = matches!(f.role, Role::Aux | Role::Advection) && !f.or_zero;
                    if computed && written[s] & (1 << i) == 0 {
                        return input(format!(
                            "{}: it reads `{name}` of `{}`, which no earlier pass writes (set-up \
                             passes included), so it would read zero or the last evaluation's \
                             value: add the pass that computes `{name}` before this one, or, if \
                             zero (or a value you give) is meant, declare the field \
                             `#[aux(or_zero)]`",
                            p.describe(&self.slots),
                            self.slots[s].name
                        ));
                    }
                }
            }
            written[u.a] |= mask_of(self.slots[u.a].system.fields(), &u.writes);
        }
        // A step limit sees the state after a whole evaluation.
        for l in &self.step_limits {
            let s = l.system();
            let fields = self.slots[s].system.fields();
            for name in l.reads() {
                let Some(i) = fields.iter().position(|f| f.name == *name) else {
                    continue;
                };
                let f = &fields[i];
                let computed = matches!(f.role, Role::Aux | Role::Advection) && !f.or_zero;
                if computed && written[s] & (1 << i) == 0 {
                    return input(format!(
                        "the step limit `{}` of `{}` reads `{name}`, which no pass writes: add \
                         the pass that computes it, or declare it `#[aux(or_zero)]`",
                        l.name(),
                        self.slots[s].name
                    ));
                }
            }
        }
        Ok(())
    }

    /// Refuses a scene whose kernel support holds too few neighbours for an SPH sum: per
    /// moving system with a kernel pass over itself, the best-surrounded particle must see at least the
    /// count a square lattice gives at the kernel's smallest working h / dp
    /// (`kernel::lattice_requirement`). The best one, because surface particles see fewer.
    fn check_neighbor_counts(&self) -> Result<()> {
        for (a, slot) in self.slots.iter().enumerate() {
            if !slot.moves() || slot.system.is_empty() {
                continue;
            }
            // (b, the pass's squared support radius).
            let mut current: Vec<(usize, T)> = Vec::new();
            let mut initial: Vec<usize> = Vec::new();
            for p in self.passes.iter().chain(&self.setup_passes) {
                let u = p.usage();
                if let (true, true, Some(b)) = (u.a == a, u.uses_kernel, u.b) {
                    if u.initial {
                        if !initial.contains(&b) {
                            initial.push(b);
                        }
                    } else if !current.iter().any(|c| c.0 == b) {
                        let r = super::pair_kernel::<K, T, D>(&self.slots, a, b).radius_in::<T>();
                        current.push((b, r * r));
                    }
                }
            }
            // Only a system that sums over its own kind (a fluid, a solid): a wall that
            // sums over the fluid beside it sees half a neighbourhood at best.
            if !current.iter().any(|c| c.0 == a) && !initial.contains(&a) {
                continue;
            }
            let (need_h, need) = crate::kernel::member_lattice_requirement::<K>(slot.kernel, D);
            let x = slot.system.positions();
            let reference = slot.reference_positions();
            let best = (0..slot.system.len())
                .into_par_iter()
                .map(|i| {
                    let mut n = 0;
                    for &(b, radius2) in &current {
                        self.slots[b]
                            .grid
                            .for_each_neighbor_within(&x[i], radius2, |_, _, _| n += 1);
                    }
                    if reference.is_some() {
                        for &b in &initial {
                            n += slot
                                .initial_neighbors(b)
                                .map_or(0, |l| l.neighbors(i).len());
                        }
                    }
                    n
                })
                .max()
                .unwrap_or(0);
            if best < need {
                let own = self.kernel_of(a);
                let kernel = own.name;
                return input(format!(
                    "system `{}`: the particle with the most neighbours has {best} within the kernel's support \
                     (radius {:.4e} = {} h, h = {:.4e}), but an SPH sum with {kernel} in {D}D needs at least {need} \
                     (a square lattice has them from h / dp = {need_h}): raise the smoothing length to at least \
                     {need_h} times the particle spacing",
                    slot.name,
                    own.radius,
                    crate::kernel::member_support::<K>(slot.kernel),
                    own.h
                ));
            }
        }
        Ok(())
    }

    /// The fixed neighbours of every (a, b) that an initial-configuration pass visits, once
    /// per pair of systems (their reference positions are given: `prepare` checked them).
    fn find_initial_neighbors(&mut self) {
        for s in &mut self.slots {
            s.initial_neighbors.clear();
        }
        for p in self.setup_passes.iter().chain(&self.passes) {
            let u = p.usage();
            let Some(b) = u.b.filter(|_| u.initial) else {
                continue;
            };
            if self.slots[u.a].initial_neighbors(b).is_some() {
                continue;
            }
            fn reference<T: Real, const D: usize>(s: &Slot<T, D>) -> &[Vector<T, D>] {
                s.reference_positions()
                    .expect("a system of an initial pass has given reference positions")
            }
            let list = NeighborList::build(
                reference(&self.slots[u.a]),
                reference(&self.slots[b]),
                super::pair_kernel::<K, T, D>(&self.slots, u.a, b).radius_in::<T>(),
            );
            self.slots[u.a].initial_neighbors.push((b, list));
        }
    }

    /// Runs the setup passes, from zero in the fields their pair passes accumulate.
    fn run_setup(&mut self) {
        for p in &self.setup_passes {
            let u = p.usage();
            if u.is_pair {
                let fields = self.slots[u.a].system.fields();
                for w in &u.writes {
                    let i = fields.iter().position(|f| f.name == *w).unwrap();
                    self.slots[u.a].system.zero_field(i);
                }
            }
        }
        for s in &mut self.slots {
            if s.searched {
                s.grid.update(s.system.positions());
                s.grid_built = true;
            }
        }
        for p in &self.setup_passes {
            p.run(&mut self.slots);
        }
    }
}
