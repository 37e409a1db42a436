//! Field probes: a system's per-particle fields at named points (one table, a column per
//! point and component) and along lines (one table per line, a row per point and time),
//! interpolated as `Sampler` does, over time.

use super::{schedule, write_into, Sampler};
use crate::callbacks::{Callback, RunState, Schedule};
use crate::error::{input, Result};
use crate::scene::Scene;
use crate::{Kernel, Real};
use std::path::PathBuf;

/// A line of `points` evenly spaced points from `from` to `to` (both ends included).
#[derive(Clone, Debug)]
pub struct Line<const D: usize> {
    pub name: String,
    pub from: [f64; D],
    pub to: [f64; D],
    pub points: usize,
}

impl<const D: usize> Line<D> {
    fn point(&self, k: usize) -> [f64; D] {
        let f = k as f64 / (self.points - 1).max(1) as f64;
        std::array::from_fn(|c| self.from[c] + f * (self.to[c] - self.from[c]))
    }
}

/// Samples fields of one system at points and along lines every `every` seconds, and
/// writes `<dir>/<name>_points.csv` (time, then `<point>.<field>` per component) and
/// `<dir>/<name>_<line>.csv` per line (time, distance along the line, the point's
/// coordinates, the fields, and the kernel sum, about 1 inside the fluid and below 1/2
/// outside it) at the end. A point no particle reaches reads NaN.
pub struct FieldProbes<const D: usize> {
    pub name: String,
    pub system: usize,
    pub fields: Vec<String>,
    pub points: Vec<(String, [f64; D])>,
    pub lines: Vec<Line<D>>,
    /// Where the tables go (none: kept in `point_rows` and `line_rows` only).
    pub dir: Option<PathBuf>,
    pub point_rows: Vec<Vec<f64>>,
    pub line_rows: Vec<Vec<Vec<f64>>>,
    columns: Vec<String>,
    at: Schedule,
}

impl<const D: usize> FieldProbes<D> {
    pub fn new(
        name: &str,
        system: usize,
        fields: Vec<String>,
        points: Vec<(String, [f64; D])>,
        lines: Vec<Line<D>>,
        every: f64,
    ) -> Result<Self> {
        let at = schedule(every, &format!("probes `{name}`"))?;
        if fields.is_empty() || (points.is_empty() && lines.is_empty()) {
            return input(format!(
                "probes `{name}` name no fields or no points and lines: give `fields` and \
                 `points` or `lines`"
            ));
        }
        if let Some(l) = lines.iter().find(|l| l.points < 2) {
            return input(format!(
                "line `{}` of probes `{name}` has {} points: a line needs at least 2",
                l.name, l.points
            ));
        }
        Ok(FieldProbes {
            name: name.to_string(),
            system,
            line_rows: vec![Vec::new(); lines.len()],
            fields,
            points,
            lines,
            dir: None,
            point_rows: Vec::new(),
            columns: Vec::new(),
            at,
        })
    }

    /// The tables go into `dir` at the end of the run.
    pub fn writing_into(mut self, dir: impl Into<PathBuf>) -> Self {
        self.dir = Some(dir.into());
        self
    }

    /// The header of the points' table.
    pub fn point_header(&self) -> Vec<String> {
        let mut h = vec!["time".to_string()];
        for (p, _) in &self.points {
            h.extend(self.columns.iter().map(|c| format!("{p}.{c}")));
        }
        h
    }

    /// The header of a line's table.
    pub fn line_header(&self) -> Vec<String> {
        let mut h = vec!["time".to_string(), "s".to_string()];
        h.extend(["x", "y", "z"][..D].iter().map(|a| a.to_string()));
        h.extend(self.columns.iter().cloned());
        h.push("kernel_sum".into());
        h
    }

    /// Whether the scene (prepared) has what the probes read: an error naming what is
    /// missing, and what there is.
    pub fn check<T: Real, K: Kernel>(&self, scene: &Scene<T, D, K>) -> Result<()> {
        let sampler = Sampler::new(scene, self.system)?;
        self.fields
            .iter()
            .try_for_each(|f| sampler.field(f).map(drop))
    }

    fn sample<T: Real, K: Kernel>(&mut self, scene: &mut Scene<T, D, K>, t: f64) -> Result<()> {
        let sampler = Sampler::new(scene, self.system)?;
        let fields = self
            .fields
            .iter()
            .map(|f| sampler.field(f))
            .collect::<Result<Vec<_>>>()?;
        self.columns = sampler.columns(&fields);
        if !self.points.is_empty() {
            let mut row = vec![t];
            for (_, p) in &self.points {
                row.extend(sampler.at(*p, &fields).0);
            }
            self.point_rows.push(row);
        }
        for (line, rows) in self.lines.iter().zip(&mut self.line_rows) {
            let length: f64 = (0..D)
                .map(|c| (line.to[c] - line.from[c]).powi(2))
                .sum::<f64>()
                .sqrt();
            for k in 0..line.points {
                let p = line.point(k);
                let (values, weight) = sampler.at(p, &fields);
                let mut row = vec![t, length * k as f64 / (line.points - 1) as f64];
                row.extend(p);
                row.extend(values);
                row.push(weight);
                rows.push(row);
            }
        }
        Ok(())
    }

    /// Writes the tables into `dir`.
    pub fn write(&self) -> Result<()> {
        let dir = self.dir.as_deref();
        if !self.points.is_empty() {
            let file = format!("{}_points.csv", self.name);
            write_into(dir, &file, &self.point_header(), &self.point_rows)?;
        }
        for (line, rows) in self.lines.iter().zip(&self.line_rows) {
            let file = format!("{}_{}.csv", self.name, line.name);
            write_into(dir, &file, &self.line_header(), rows)?;
        }
        Ok(())
    }
}

sampled_table!(FieldProbes);
