//! `periodic`: the axes along which the scene wraps round (the Taylor-Green vortex's two,
//! a channel's one): a particle that leaves the box through one face enters through the
//! other, and the neighbour search sees across the faces.

use crate::{input, Kernel, Real, Result, Scene};
use serde::Deserialize;

/// `periodic = { lower = [...], upper = [...], axes = ["x"] }`: the box's corners (every
/// particle inside it along the periodic axes; the other axes' bounds are not read) and
/// the axes that wrap round.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PeriodicSection {
    pub lower: Vec<f64>,
    pub upper: Vec<f64>,
    pub axes: Vec<Axis>,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Axis {
    X,
    Y,
    Z,
}

impl Axis {
    fn index(self) -> usize {
        self as usize
    }
    fn name(self) -> &'static str {
        ["x", "y", "z"][self.index()]
    }
}

impl PeriodicSection {
    /// What can be checked before the scene is built (`Scene::set_periodic` checks that
    /// the box is at least three kernel supports long).
    pub fn check(&self, dimension: usize) -> Result<()> {
        for (key, corner) in [("lower", &self.lower), ("upper", &self.upper)] {
            if corner.len() != dimension || corner.iter().any(|c| !c.is_finite()) {
                return input(format!(
                    "`periodic.{key}` must be {dimension} finite coordinates, got {corner:?}"
                ));
            }
        }
        if let Some(k) = (0..dimension).find(|&k| self.lower[k] >= self.upper[k]) {
            return input(format!(
                "`periodic`: the box's lower corner {:?} must be below its upper corner {:?} on \
                 every axis (axis {k} is not)",
                self.lower, self.upper
            ));
        }
        if self.axes.is_empty() {
            return input("`periodic.axes` names no axis: give one or more of \"x\", \"y\", \"z\"");
        }
        for (i, a) in self.axes.iter().enumerate() {
            if a.index() >= dimension {
                return input(format!(
                    "`periodic.axes`: a {dimension}D scene has no axis {}",
                    a.name()
                ));
            }
            if self.axes[..i].contains(a) {
                return input(format!("`periodic.axes` names the axis {} twice", a.name()));
            }
        }
        Ok(())
    }

    /// Makes `scene` periodic (its systems all added), every particle inside the box
    /// along the periodic axes.
    pub fn apply<T: Real, const D: usize, K: Kernel>(
        &self,
        scene: &mut Scene<T, D, K>,
    ) -> Result<()> {
        self.check(D)?;
        let axes: Vec<usize> = self.axes.iter().map(|a| a.index()).collect();
        for s in 0..scene.system_count() {
            for (i, x) in scene.positions(s).iter().enumerate() {
                let outside = |a: &&Axis| {
                    let k = a.index();
                    !(x[k].f64() >= self.lower[k] && x[k].f64() < self.upper[k])
                };
                if let Some(a) = self.axes.iter().find(outside) {
                    let k = a.index();
                    return input(format!(
                        "`periodic`: particle {i} of `{}` at {:?} is outside the box along {} \
                         ({} to {}): the box must hold every particle",
                        scene.name(s),
                        x.as_slice(),
                        a.name(),
                        self.lower[k],
                        self.upper[k]
                    ));
                }
            }
        }
        scene
            .set_periodic(
                std::array::from_fn(|k| self.lower[k]),
                std::array::from_fn(|k| self.upper[k]),
                &axes,
            )
            .map_err(|e| super::particles::keyed("periodic", e))
    }

    /// What it is, for `sph check`.
    pub fn describe(&self) -> String {
        let axes: Vec<&str> = self.axes.iter().map(|a| a.name()).collect();
        format!(
            "periodic along {} in the box from {:?} to {:?}",
            axes.join(" and "),
            self.lower,
            self.upper
        )
    }
}
