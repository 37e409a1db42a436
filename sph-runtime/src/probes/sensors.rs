//! Pressure sensors: the pressure a fluid exerts on a segment (a wall's gauge), sampled
//! from the particles by a Shepard-normalised kernel interpolation.

use super::Sampler;
use crate::callbacks::{Callback, RunState, Schedule};
use crate::error::Result;
use crate::scene::Scene;
use crate::{Kernel, Real};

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
        let at = super::schedule(every, "pressure sensors")?;
        Ok(PressureSensors {
            sensors,
            rows: Vec::new(),
            system,
            points: 9,
            at,
        })
    }

    /// `time,<name>,...`.
    pub fn header(&self) -> String {
        let mut h = vec!["time".to_string()];
        h.extend(self.sensors.iter().map(|s| s.name.clone()));
        h.join(",")
    }

    fn sample<T: Real, K: Kernel>(&mut self, scene: &Scene<T, D, K>, t: f64) -> Result<()> {
        let sampler = Sampler::new(scene, self.system)?;
        let p = [sampler.field("p")?];
        let mut row = vec![t];
        for s in &self.sensors {
            let (mut sum, mut wet) = (0.0, 0);
            for k in 0..self.points {
                let f = k as f64 / (self.points - 1) as f64;
                let at = std::array::from_fn(|c| s.from[c] + f * (s.to[c] - s.from[c]));
                let (value, weight) = sampler.at(at, &p);
                if weight > 0.0 {
                    sum += value[0];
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
        self.at.start(state.t);
        self.sample(scene, state.t)
    }
    fn step(&mut self, scene: &Scene<T, D, K>, state: &RunState) -> Result<()> {
        if self.at.due(state.t) {
            self.sample(scene, state.t)?;
        }
        Ok(())
    }
}
