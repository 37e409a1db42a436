//! Pressure sensors: the pressure a fluid exerts on a segment (a wall's gauge), sampled
//! from the particles by a Shepard-normalised kernel interpolation.

use crate::callbacks::{Callback, RunState, Schedule};
use crate::error::{input, Result};
use crate::neighbors::{CellGrid, NeighborSearch};
use crate::scene::Scene;
use crate::system::FieldData;
use crate::{Kernel, Real, Vector};

/// A sensor: the segment `from`..`to` (its face; in 2D a gauge's diameter).
#[derive(Clone, Debug)]
pub struct Sensor<const D: usize> {
    pub name: String,
    pub from: [f64; D],
    pub to: [f64; D],
}

/// Samples the pressure `p` of a fluid system at its sensors every `every` seconds: at
/// `points` points along each segment, p(x) = sum_b p_b W(x - x_b) V_b / sum_b W V_b with
/// V_b = m_b / rho_b, averaged over the points the fluid reaches (0 where it reaches
/// none: a dry gauge). `rows` holds (t, one pressure per sensor).
pub struct PressureSensors<const D: usize> {
    pub sensors: Vec<Sensor<D>>,
    pub rows: Vec<Vec<f64>>,
    system: usize,
    points: usize,
    at: Schedule,
}

impl<const D: usize> PressureSensors<D> {
    pub fn new(system: usize, sensors: Vec<Sensor<D>>, every: f64) -> Result<Self> {
        if !(every > 0.0 && every.is_finite()) {
            return input(format!(
                "the sensors' sampling interval must be positive, got {every}"
            ));
        }
        Ok(PressureSensors {
            sensors,
            rows: Vec::new(),
            system,
            points: 9,
            at: Schedule::new(every),
        })
    }

    /// `time,<name>,...`.
    pub fn header(&self) -> String {
        let mut h = vec!["time".to_string()];
        h.extend(self.sensors.iter().map(|s| s.name.clone()));
        h.join(",")
    }

    fn sample<T: Real, K: Kernel>(&mut self, scene: &Scene<T, D, K>, t: f64) -> Result<()> {
        let slot = &scene.slots[self.system];
        let scalar = |name: &str| match scene.field(self.system, name) {
            Some(FieldData::Scalar(v)) => Ok(v),
            _ => input(format!(
                "pressure sensors: system `{}` has no per-particle `{name}`",
                slot.name
            )),
        };
        let (p, m, rho) = (scalar("p")?, scalar("m")?, scalar("rho")?);
        let x = slot.system.positions();
        let kernel = scene.kernel_of(self.system);
        let mut grid = CellGrid::new(kernel.radius_in::<T>());
        grid.update(x);
        let mut row = vec![t];
        for s in &self.sensors {
            let (mut sum, mut wet) = (0.0, 0);
            for k in 0..self.points {
                let f = k as f64 / (self.points - 1) as f64;
                let at =
                    Vector::<T, D>::from_fn(|c, _| T::of(s.from[c] + f * (s.to[c] - s.from[c])));
                let (mut pw, mut w) = (0.0, 0.0);
                grid.for_each_neighbor(&at, |j, _, r2| {
                    let wv = kernel.w(r2.sqrt().f64()) * m[j].f64() / rho[j].f64();
                    pw += p[j].f64() * wv;
                    w += wv;
                });
                if w > 0.0 {
                    sum += pw / w;
                    wet += 1;
                }
            }
            row.push(if wet > 0 { sum / wet as f64 } else { 0.0 });
        }
        self.rows.push(row);
        Ok(())
    }
}

impl<T: Real, const D: usize, K: Kernel> Callback<T, D, K> for PressureSensors<D> {
    fn next_time(&self) -> Option<f64> {
        Some(self.at.next)
    }
    fn start(&mut self, scene: &Scene<T, D, K>, state: &RunState) -> Result<()> {
        self.at.start();
        self.sample(scene, state.t)
    }
    fn step(&mut self, scene: &Scene<T, D, K>, state: &RunState) -> Result<()> {
        if self.at.due(state.t) {
            self.sample(scene, state.t)?;
        }
        Ok(())
    }
}
