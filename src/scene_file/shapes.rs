//! The shapes a scene file names, into `sph::geometry` shapes of the scene's dimension.

use crate::geometry::{
    difference, intersection, union, Ball, Cuboid, Polygon, Shape, TriangleMesh,
};
use crate::{input, Error, Result};
use serde::Deserialize;
use std::path::{Path, PathBuf};

/// A shape in a file: `{ box = { lower = [0, 0], upper = [1, 0.6] } }`, `{ ball = { center =
/// [0.5, 0.3], radius = 0.1 } }`, `{ polygon = [[0, 0], [1, 0], [0.5, 1]] }` (2D),
/// `{ stl = { file = "hull.stl", scale = 0.001, offset = [0, 0, 0] } }` (3D; the file
/// relative to the scene file), and `{ union = [A, B, ...] }`, `{ intersection = [...] }`,
/// `{ difference = [A, B, ...] }` (A less the others) of any of them.
#[derive(Clone, Debug, Deserialize)]
#[serde(rename_all = "lowercase", deny_unknown_fields)]
pub enum ShapeSpec {
    #[serde(rename = "box")]
    Cuboid {
        lower: Vec<f64>,
        upper: Vec<f64>,
    },
    Ball {
        center: Vec<f64>,
        radius: f64,
    },
    Polygon(Vec<[f64; 2]>),
    Stl {
        file: PathBuf,
        #[serde(default = "unit_scale")]
        scale: f64,
        #[serde(default)]
        offset: [f64; 3],
    },
    Union(Vec<ShapeSpec>),
    Intersection(Vec<ShapeSpec>),
    Difference(Vec<ShapeSpec>),
}

fn unit_scale() -> f64 {
    1.0
}

/// A shape of dimension E where the scene's dimension D is E (checked where it is made).
struct Fixed<S, const E: usize>(S);

impl<S: Shape<E>, const E: usize, const D: usize> Shape<D> for Fixed<S, E> {
    fn bounds(&self) -> ([f64; D], [f64; D]) {
        let (l, u) = self.0.bounds();
        (std::array::from_fn(|k| l[k]), std::array::from_fn(|k| u[k]))
    }
    fn signed_distance(&self, p: [f64; D], within: f64) -> f64 {
        self.0
            .signed_distance(std::array::from_fn(|k| p[k]), within)
    }
    fn contains(&self, p: [f64; D]) -> bool {
        self.0.contains(std::array::from_fn(|k| p[k]))
    }
}

impl ShapeSpec {
    /// What it is, in a few words (for `sph check`).
    pub fn describe(&self) -> String {
        let list = |v: &[ShapeSpec]| {
            v.iter()
                .map(|s| s.describe())
                .collect::<Vec<_>>()
                .join(", ")
        };
        match self {
            ShapeSpec::Cuboid { lower, upper } => format!("box {lower:?} to {upper:?}"),
            ShapeSpec::Ball { center, radius } => format!("ball at {center:?}, radius {radius}"),
            ShapeSpec::Polygon(c) => format!("polygon of {} corners", c.len()),
            ShapeSpec::Stl { file, .. } => format!("STL {}", file.display()),
            ShapeSpec::Union(v) => format!("union of ({})", list(v)),
            ShapeSpec::Intersection(v) => format!("intersection of ({})", list(v)),
            ShapeSpec::Difference(v) => format!("difference of ({})", list(v)),
        }
    }

    /// The shape in D dimensions; `at` names the key for errors, `dir` is the folder files
    /// are relative to.
    pub fn shape<const D: usize>(&self, dir: &Path, at: &str) -> Result<Box<dyn Shape<D>>> {
        let located = |e: Error| match e {
            Error::Input(m) => Error::Input(format!("`{at}`: {m}")),
            e => e,
        };
        let point = |v: &[f64], what: &str| -> Result<[f64; D]> {
            if v.len() != D {
                return input(format!(
                    "`{at}`: the {what} has {} coordinates, where a {D}D scene needs {D}",
                    v.len()
                ));
            }
            Ok(std::array::from_fn(|k| v[k]))
        };
        let parts = |v: &[ShapeSpec], least: usize| -> Result<Vec<Box<dyn Shape<D>>>> {
            if v.len() < least {
                return input(format!(
                    "`{at}` needs at least {least} shapes, got {}",
                    v.len()
                ));
            }
            v.iter()
                .enumerate()
                .map(|(i, s)| s.shape::<D>(dir, &format!("{at}.{i}")))
                .collect()
        };
        Ok(match self {
            ShapeSpec::Cuboid { lower, upper } => Box::new(
                Cuboid::new(point(lower, "lower corner")?, point(upper, "upper corner")?)
                    .map_err(located)?,
            ),
            ShapeSpec::Ball { center, radius } => {
                Box::new(Ball::new(point(center, "centre")?, *radius).map_err(located)?)
            }
            ShapeSpec::Polygon(corners) => {
                if D != 2 {
                    return input(format!(
                        "`{at}`: a polygon is a 2D shape; in 3D use an STL surface"
                    ));
                }
                Box::new(Fixed::<_, 2>(
                    Polygon::new(corners.clone()).map_err(located)?,
                ))
            }
            ShapeSpec::Stl {
                file,
                scale,
                offset,
            } => {
                if D != 3 {
                    return input(format!(
                        "`{at}`: an STL surface is a 3D shape; in 2D use a polygon"
                    ));
                }
                let mesh = TriangleMesh::from_stl(dir.join(file))
                    .and_then(|m| m.transformed(*scale, *offset))
                    .map_err(located)?;
                Box::new(Fixed::<_, 3>(mesh))
            }
            ShapeSpec::Union(v) => Box::new(union(parts(v, 1)?)?),
            ShapeSpec::Intersection(v) => Box::new(intersection(parts(v, 1)?)?),
            ShapeSpec::Difference(v) => {
                let mut all = parts(v, 2)?;
                let first = all.remove(0);
                Box::new(difference(first, union(all)?))
            }
        })
    }
}
