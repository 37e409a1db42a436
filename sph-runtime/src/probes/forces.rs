//! Forces on a wall or a body: what a fluid's particles exert on another system's, the
//! sum of the pair terms the fluid's passes over that system add to its velocity's rate,
//! times each particle's mass, with the sign turned (Newton's third law: the terms a
//! fluid particle feels from a wall particle are those it exerts on it). Gravity and the
//! fluid's own pairs are other passes, so they are not in it.

use super::{schedule, write_into};
use crate::callbacks::{Callback, RunState, Schedule};
use crate::error::{input, Result};
use crate::neighbors::NeighborSearch;
use crate::scene::Scene;
use crate::system::{derivative_index, FieldData, Role};
use crate::{Kernel, Real};
use std::path::PathBuf;

impl<T: Real, const D: usize, K: Kernel> Scene<T, D, K> {
    /// Whether `force_on(on, by)` can measure (the scene prepared): the passes of `by`
    /// over `on` that write its velocity's rate, that rate's field and the mass's.
    pub fn force_terms(&self, on: usize, by: usize) -> Result<(Vec<usize>, usize, usize)> {
        let (on_name, by_name) = (&self.slots[on].name, &self.slots[by].name);
        if on == by {
            return input("the force of a system on itself is zero: measure it on another one");
        }
        let fields = self.slots[by].system.fields();
        let rate = fields
            .iter()
            .position(|f| f.role == Role::Velocity)
            .and_then(|v| derivative_index(fields, v));
        let mass = fields.iter().position(|f| f.name == "m");
        let system = &self.slots[by].system;
        let (Some(rate), Some(mass)) = (rate, mass) else {
            return input(format!(
                "the force on `{on_name}` is the mass times the velocity's rate of `{by_name}`'s \
                 particles, and `{by_name}` has no velocity or no mass `m`"
            ));
        };
        if !matches!(system.field_data(mass), FieldData::Scalar(_)) {
            return input(format!(
                "the force on `{on_name}` needs a mass `m` per particle of `{by_name}`"
            ));
        }
        let passes: Vec<usize> = (0..self.passes.len())
            .filter(|&i| {
                let u = self.passes[i].usage();
                u.is_pair
                    && !u.initial
                    && u.a == by
                    && u.b == Some(on)
                    && u.writes.contains(&fields[rate].name)
            })
            .collect();
        if passes.is_empty() {
            return input(format!(
                "no term of system `{by_name}` over the particles of `{on_name}` changes its \
                 velocity: there is no force of `{by_name}` on `{on_name}` to measure"
            ));
        }
        Ok((passes, rate, mass))
    }

    /// The force the particles of system `by` exert on those of system `on` (in N, or N/m
    /// in 2D): -sum_i m_i a_i over `by`'s particles, a_i the rate of their velocity that
    /// `by`'s pair passes over `on` give, from the state in storage (the positions now; the
    /// pressures and densities of the last evaluation). The storage is left as it was, bit
    /// for bit, so measuring does not change the run.
    pub fn force_on(&mut self, on: usize, by: usize) -> Result<[f64; D]> {
        self.prepare()?;
        let (passes, rate, mass) = self.force_terms(on, by)?;
        let fields = self.slots[by].system.fields();
        let mut written: Vec<usize> = Vec::new();
        for &p in &passes {
            for name in self.passes[p].usage().writes {
                if let Some(i) = fields.iter().position(|f| f.name == name) {
                    if !written.contains(&i) {
                        written.push(i);
                    }
                }
            }
        }
        let system = &mut self.slots[by].system;
        let saved: Vec<Vec<T>> = written
            .iter()
            .map(|&i| system.field_data(i).as_reals().to_vec())
            .collect();
        written.iter().for_each(|&i| system.zero_field(i));
        // A wall that moves is searched where it is now (its grid is of the last evaluation).
        let grid = self.slots[on].moves().then(|| {
            let kept = self.slots[on].grid.clone();
            let s = &mut self.slots[on];
            s.grid.update(s.system.positions());
            kept
        });
        for &p in &passes {
            self.passes[p].run(&mut self.slots);
        }
        if let Some(kept) = grid {
            self.slots[on].grid = kept;
        }
        let system = &mut self.slots[by].system;
        let mut force = [0.0; D];
        if let (FieldData::Vector(a), FieldData::Scalar(m)) =
            (system.field_data(rate), system.field_data(mass))
        {
            for (a, m) in a.iter().zip(m) {
                for (c, f) in force.iter_mut().enumerate() {
                    *f -= m.f64() * a[c].f64();
                }
            }
        }
        for (&i, values) in written.iter().zip(saved) {
            system
                .field_data_mut(i)
                .into_reals()
                .copy_from_slice(&values);
        }
        Ok(force)
    }
}

/// Samples the force system `by` (a fluid) exerts on system `on` (a wall, a body) every
/// `every` seconds (`Scene::force_on`), and writes `<dir>/<name>.csv` (time, f_x, f_y..)
/// at the end.
pub struct WallForce<const D: usize> {
    pub name: String,
    pub on: usize,
    pub by: usize,
    pub dir: Option<PathBuf>,
    pub rows: Vec<Vec<f64>>,
    at: Schedule,
}

impl<const D: usize> WallForce<D> {
    pub fn new(name: &str, on: usize, by: usize, every: f64) -> Result<Self> {
        Ok(WallForce {
            name: name.to_string(),
            on,
            by,
            dir: None,
            rows: Vec::new(),
            at: schedule(every, &format!("force `{name}`"))?,
        })
    }

    /// The table goes into `dir` at the end of the run.
    pub fn writing_into(mut self, dir: impl Into<PathBuf>) -> Self {
        self.dir = Some(dir.into());
        self
    }

    pub fn header(&self) -> Vec<String> {
        let mut h = vec!["time".to_string()];
        h.extend(["f_x", "f_y", "f_z"][..D].iter().map(|c| c.to_string()));
        h
    }

    fn sample<T: Real, K: Kernel>(&mut self, scene: &mut Scene<T, D, K>, t: f64) -> Result<()> {
        let f = scene.force_on(self.on, self.by)?;
        let mut row = vec![t];
        row.extend(f);
        self.rows.push(row);
        Ok(())
    }
}

impl<const D: usize> WallForce<D> {
    /// Writes the table into `dir`.
    pub fn write(&self) -> Result<()> {
        let file = format!("{}.csv", self.name);
        write_into(self.dir.as_deref(), &file, &self.header(), &self.rows)
    }
}

sampled_table!(WallForce);
