//! The free surface's height along the horizontal axes: at each station, the highest point
//! of the vertical line through it where the kernel sum of the fluid's volume is at least
//! one half (inside the fluid it is about 1, and it falls to 1/2 at the surface), as
//! DualSPHysics' MeasureTool finds a water level.

use super::{schedule, write_into, Sampler};
use crate::callbacks::{Callback, RunState, Schedule};
use crate::error::{input, Result};
use crate::scene::Scene;
use crate::{Kernel, Real};
use std::path::PathBuf;

/// The kernel sum at the surface.
const AT_SURFACE: f64 = 0.5;

/// Samples the height of system `system`'s free surface above each station every `every`
/// seconds: a station is the point's horizontal coordinates (the vertical axis, the last,
/// is ignored), searched from `bottom` to `top` in steps of `resolution` and refined
/// linearly between the last step at or above one half and the first below it. NaN where
/// the fluid does not reach the station. Writes `<dir>/<name>.csv` (time, one column per
/// station) at the end.
pub struct SurfaceHeight<const D: usize> {
    pub name: String,
    pub system: usize,
    pub stations: Vec<[f64; D]>,
    pub bottom: f64,
    pub top: f64,
    pub resolution: f64,
    pub dir: Option<PathBuf>,
    pub rows: Vec<Vec<f64>>,
    at: Schedule,
}

impl<const D: usize> SurfaceHeight<D> {
    pub fn new(
        name: &str,
        system: usize,
        stations: Vec<[f64; D]>,
        (bottom, top): (f64, f64),
        resolution: f64,
        every: f64,
    ) -> Result<Self> {
        let at = schedule(every, &format!("surface height `{name}`"))?;
        if stations.is_empty() {
            return input(format!("surface height `{name}` has no stations"));
        }
        if !(bottom < top && resolution > 0.0 && resolution.is_finite()) {
            return input(format!(
                "surface height `{name}`: the search runs from a bottom below its top in steps \
                 of a positive resolution, got {bottom} to {top} by {resolution}"
            ));
        }
        Ok(SurfaceHeight {
            name: name.to_string(),
            system,
            stations,
            bottom,
            top,
            resolution,
            dir: None,
            rows: Vec::new(),
            at,
        })
    }

    /// The table goes into `dir` at the end of the run.
    pub fn writing_into(mut self, dir: impl Into<PathBuf>) -> Self {
        self.dir = Some(dir.into());
        self
    }

    /// `time`, then the stations' horizontal coordinates (`x=0.5`, or `x=0.5 y=0.2`).
    pub fn header(&self) -> Vec<String> {
        let mut h = vec!["time".to_string()];
        for s in &self.stations {
            let at: Vec<String> = (0..D - 1)
                .map(|c| format!("{}={}", ["x", "y"][c], s[c]))
                .collect();
            h.push(at.join(" "));
        }
        h
    }

    /// Whether the scene (prepared) has what the search reads: the system's `m` and `rho`.
    pub fn check<T: Real, K: Kernel>(&self, scene: &Scene<T, D, K>) -> Result<()> {
        Sampler::new(scene, self.system).map(drop)
    }

    fn height<T: Real>(&self, sampler: &Sampler<'_, T, D>, station: [f64; D]) -> f64 {
        let steps = ((self.top - self.bottom) / self.resolution).ceil() as usize;
        let at = |z: f64| {
            let mut p = station;
            p[D - 1] = z;
            sampler.kernel_sum(p)
        };
        // From the top down: the first step at or above one half is the surface's.
        let mut above = (self.top, at(self.top));
        for k in (0..steps).rev() {
            let z = self.bottom + k as f64 * self.resolution;
            let sum = at(z);
            if sum >= AT_SURFACE {
                let f = (sum - AT_SURFACE) / (sum - above.1).max(1e-300);
                return z + f.clamp(0.0, 1.0) * (above.0 - z);
            }
            above = (z, sum);
        }
        f64::NAN
    }

    fn sample<T: Real, K: Kernel>(&mut self, scene: &mut Scene<T, D, K>, t: f64) -> Result<()> {
        let sampler = Sampler::new(scene, self.system)?;
        let mut row = vec![t];
        row.extend(self.stations.iter().map(|&s| self.height(&sampler, s)));
        self.rows.push(row);
        Ok(())
    }
}

impl<const D: usize> SurfaceHeight<D> {
    /// Writes the table into `dir`.
    pub fn write(&self) -> Result<()> {
        let file = format!("{}.csv", self.name);
        write_into(self.dir.as_deref(), &file, &self.header(), &self.rows)
    }
}

sampled_table!(SurfaceHeight);
