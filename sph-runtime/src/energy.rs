//! The energy budget: kinetic and gravitational energy of every moving system, and the
//! forms of stored energy a method defines per particle (a fluid's compression, a solid's
//! strain), summed by the runtime and recorded by the `EnergyBudget` callback.

use crate::callbacks::{Callback, RunState, Schedule};
use crate::error::Result;
use crate::scene::{DynSystem, Scene};
use crate::system::{FieldData, Role};
use crate::{Handle, Kernel, ParticleSystem, Real};
use rayon::prelude::*;

/// A stored energy of one system: `per_particle(system, i)` in joules (per metre in 2D).
pub struct EnergyForm<T: Real, const D: usize> {
    pub name: &'static str,
    pub system: usize,
    #[allow(clippy::type_complexity)]
    per_particle: Box<dyn Fn(&dyn DynSystem<T, D>, usize) -> f64 + Send + Sync>,
}

impl<T: Real, const D: usize, K: Kernel> Scene<T, D, K> {
    /// Adds a form of energy system `h` stores (by the method's formula per particle).
    pub fn add_energy<S: ParticleSystem<T, D>>(
        &mut self,
        h: Handle<S>,
        name: &'static str,
        per_particle: impl Fn(&S, usize) -> f64 + Send + Sync + 'static,
    ) {
        self.energy_forms.push(EnergyForm {
            name,
            system: h.index,
            per_particle: Box::new(move |s, i| {
                let s = s
                    .as_any()
                    .downcast_ref::<S>()
                    .expect("a handle points to a system of its own type");
                per_particle(s, i)
            }),
        });
    }

    /// (name, joules) of every form of energy in the scene: `kinetic` (1/2 m |v|^2 of every
    /// moving system with a mass `m`), `potential` (-m g.x of the systems a `gravity` term
    /// acts on) and each added form, summed over systems.
    pub fn energies(&self) -> Vec<(&'static str, f64)> {
        let mut out: Vec<(&'static str, f64)> = vec![("kinetic", 0.0), ("potential", 0.0)];
        let mut add = |name: &'static str, e: f64| match out.iter_mut().find(|o| o.0 == name) {
            Some(o) => o.1 += e,
            None => out.push((name, e)),
        };
        let gravity: Vec<usize> = self
            .passes
            .iter()
            .filter(|p| p.term_names().contains(&"gravity"))
            .map(|p| p.usage().a)
            .collect();
        for (index, slot) in self.slots.iter().enumerate() {
            let s = slot.system.as_ref();
            let fields = s.fields();
            let Some(v) = fields.iter().position(|f| f.role == Role::Velocity) else {
                continue;
            };
            let Some(m) = fields.iter().position(|f| f.name == "m") else {
                continue;
            };
            let (FieldData::Vector(v), FieldData::Scalar(m)) = (s.field_data(v), s.field_data(m))
            else {
                continue;
            };
            let x = s.positions();
            add(
                "kinetic",
                (0..m.len())
                    .into_par_iter()
                    .map(|i| 0.5 * m[i].f64() * v[i].norm_squared().f64())
                    .sum(),
            );
            let g = fields
                .iter()
                .position(|f| f.name == "g")
                .map(|g| s.field_data(g));
            if let (true, Some(FieldData::ParamVector(g))) = (gravity.contains(&index), g) {
                add(
                    "potential",
                    (0..m.len())
                        .into_par_iter()
                        .map(|i| -m[i].f64() * g.dot(&x[i]).f64())
                        .sum(),
                );
            }
        }
        for f in &self.energy_forms {
            let s = self.slots[f.system].system.as_ref();
            add(
                f.name,
                (0..s.len())
                    .into_par_iter()
                    .map(|i| (f.per_particle)(s, i))
                    .sum(),
            );
        }
        out
    }
}

/// The energies against time: `names` and one row (t, each energy, total) per sample.
#[derive(Clone, Debug, Default)]
pub struct EnergyLog {
    pub names: Vec<&'static str>,
    pub rows: Vec<Vec<f64>>,
}

impl EnergyLog {
    /// `time,kinetic,potential,...,total`.
    pub fn header(&self) -> String {
        let mut h = vec!["time"];
        h.extend(&self.names);
        h.push("total");
        h.join(",")
    }

    fn total(row: &[f64]) -> f64 {
        *row.last().unwrap_or(&0.0)
    }

    /// The energy exchanged between forms: the largest change of any one form from its
    /// initial value. The measure the budget's drift is relative to.
    pub fn exchanged(&self) -> f64 {
        let Some(first) = self.rows.first() else {
            return 0.0;
        };
        self.rows
            .iter()
            .flat_map(|r| (1..r.len() - 1).map(move |k| (r[k] - first[k]).abs()))
            .fold(0.0, f64::max)
    }

    /// The total's change from start to end, relative to the energy exchanged.
    pub fn drift(&self) -> f64 {
        match (self.rows.first(), self.rows.last()) {
            (Some(a), Some(b)) => (Self::total(b) - Self::total(a)) / self.exchanged().max(1e-300),
            _ => 0.0,
        }
    }

    /// The largest rise of the total above its lowest value so far, relative to the energy
    /// exchanged: zero where the total never rises (a dissipative run).
    pub fn max_rise(&self) -> f64 {
        let mut low = f64::INFINITY;
        let mut rise: f64 = 0.0;
        for r in &self.rows {
            let e = Self::total(r);
            low = low.min(e);
            rise = rise.max(e - low);
        }
        rise / self.exchanged().max(1e-300)
    }

    /// The largest deviation of the total from its initial value, relative to the energy
    /// exchanged: how well a conservative run's budget closes.
    pub fn max_deviation(&self) -> f64 {
        let Some(first) = self.rows.first() else {
            return 0.0;
        };
        let e0 = Self::total(first);
        self.rows
            .iter()
            .map(|r| (Self::total(r) - e0).abs())
            .fold(0.0, f64::max)
            / self.exchanged().max(1e-300)
    }
}

/// Records `Scene::energies` every `every` seconds of simulated time (and at the end).
pub struct EnergyBudget {
    pub log: EnergyLog,
    at: Schedule,
}

impl EnergyBudget {
    pub fn new(every: f64) -> Self {
        EnergyBudget {
            log: EnergyLog::default(),
            at: Schedule::new(every),
        }
    }

    fn sample<T: Real, const D: usize, K: Kernel>(&mut self, scene: &Scene<T, D, K>, t: f64) {
        let e = scene.energies();
        if self.log.names.is_empty() {
            self.log.names = e.iter().map(|e| e.0).collect();
        }
        let mut row = vec![t];
        row.extend(e.iter().map(|e| e.1));
        row.push(e.iter().map(|e| e.1).sum());
        self.log.rows.push(row);
    }
}

impl<T: Real, const D: usize, K: Kernel> Callback<T, D, K> for EnergyBudget {
    fn next_time(&self) -> Option<f64> {
        Some(self.at.next)
    }
    fn start(&mut self, scene: &Scene<T, D, K>, state: &RunState) -> Result<()> {
        self.at.start(state.t);
        self.sample(scene, state.t);
        Ok(())
    }
    fn step(&mut self, scene: &Scene<T, D, K>, state: &RunState) -> Result<()> {
        if self.at.due(state.t) {
            self.sample(scene, state.t);
        }
        Ok(())
    }
    fn finish(&mut self, scene: &Scene<T, D, K>, state: &RunState) -> Result<()> {
        if self.log.rows.last().is_none_or(|r| r[0] < state.t - 1e-12) {
            self.sample(scene, state.t);
        }
        Ok(())
    }
}
