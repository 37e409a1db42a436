//! Shapes into particles: the lattice points inside a shape (a fluid, a solid), and those
//! outside it within some layers of its boundary (its walls), as TrixiParticles'
//! `ComplexShape` and `sample_boundary` do. A point is a wall point when it is within
//! `layers` spacings of the shape, so the layers round a convex corner of one shape come
//! out rounded; where an intersection or a difference makes the corner, its distance is
//! a bound (`csg`) and the corner stays square.

use super::Shape;
use crate::error::{input, Result};
use crate::{Real, Vector};
use rayon::prelude::*;

/// The points `origin + (i + 1/2) spacing` on every axis, for every integer i. Shapes
/// sampled on one lattice fit together: a box from 0 to L holds its points half a spacing
/// from its faces, and its wall layers go on along the same rows outside.
#[derive(Clone, Copy, Debug)]
pub struct Lattice<const D: usize> {
    pub spacing: f64,
    pub origin: [f64; D],
}

/// More points than a sampling makes (the other set-ups' limit too).
const MOST_POINTS: usize = 200_000_000;

impl<const D: usize> Lattice<D> {
    /// The lattice of `spacing` through the origin of coordinates.
    pub fn new(spacing: f64) -> Result<Self> {
        if !(spacing > 0.0 && spacing.is_finite()) {
            return input(format!(
                "the particle spacing must be positive, got {spacing}"
            ));
        }
        Ok(Lattice {
            spacing,
            origin: [0.0; D],
        })
    }
    /// The same lattice moved so that `origin` is one of its cells' corners.
    pub fn with_origin(mut self, origin: [f64; D]) -> Self {
        self.origin = origin;
        self
    }
    /// The lattice points in the box from `lower` to `upper` grown by `margin`, in order
    /// (x fastest), each with `keep(point)`.
    fn collect<T: Real>(
        &self,
        (lower, upper): ([f64; D], [f64; D]),
        margin: f64,
        keep: impl Fn([f64; D]) -> bool + Sync,
    ) -> Result<Vec<Vector<T, D>>> {
        let dp = self.spacing;
        // Counted in f64 first: far coordinates or a thick margin must give the error, not
        // an overflow.
        let span: f64 = (0..D)
            .map(|k| ((upper[k] - lower[k] + 2.0 * margin) / dp + 3.0).max(1.0))
            .product();
        if span.is_nan() || span > MOST_POINTS as f64 {
            return input(format!(
                "a shape {:?} across at spacing {dp} would take more than {MOST_POINTS} lattice points; \
                 choose a larger spacing",
                std::array::from_fn::<f64, D, _>(|k| upper[k] - lower[k])
            ));
        }
        let first: [i64; D] = std::array::from_fn(|k| {
            ((lower[k] - margin - self.origin[k]) / dp - 0.5).floor() as i64
        });
        let last: [i64; D] = std::array::from_fn(|k| {
            ((upper[k] + margin - self.origin[k]) / dp - 0.5).ceil() as i64
        });
        let counts: [usize; D] = std::array::from_fn(|k| (last[k] - first[k] + 1).max(0) as usize);
        let total = counts
            .iter()
            .try_fold(1usize, |acc, &c| acc.checked_mul(c))
            .filter(|&t| t <= MOST_POINTS);
        let Some(total) = total else {
            return input(format!(
                "a shape {:?} across at spacing {dp} would take more than {MOST_POINTS} lattice points; \
                 choose a larger spacing",
                std::array::from_fn::<f64, D, _>(|k| upper[k] - lower[k])
            ));
        };
        Ok((0..total)
            .into_par_iter()
            .filter_map(|flat| {
                let mut rest = flat;
                let p: [f64; D] = std::array::from_fn(|k| {
                    let i = first[k] + (rest % counts[k]) as i64;
                    rest /= counts[k];
                    self.origin[k] + (i as f64 + 0.5) * dp
                });
                keep(p).then(|| Vector::<T, D>::from_fn(|k, _| T::of(p[k])))
            })
            .collect())
    }
}

/// The lattice points inside `shape`: a fluid's or a solid's particles.
pub fn fill<T: Real, const D: usize>(
    shape: &dyn Shape<D>,
    lattice: Lattice<D>,
) -> Result<Vec<Vector<T, D>>> {
    let points = lattice.collect(shape.bounds(), 0.0, |p| shape.contains(p))?;
    if points.is_empty() {
        return input(format!(
            "the shape holds no lattice point at spacing {}: choose a smaller spacing",
            lattice.spacing
        ));
    }
    Ok(points)
}

/// The lattice points outside `shape` within `layers` spacings of it: the wall particles
/// of a shape that holds a fluid (a tank, a pipe), or that a fluid flows round.
pub fn wall_layers<T: Real, const D: usize>(
    shape: &dyn Shape<D>,
    lattice: Lattice<D>,
    layers: usize,
) -> Result<Vec<Vector<T, D>>> {
    if layers == 0 {
        return input("a wall needs at least one layer of particles");
    }
    let thickness = layers as f64 * lattice.spacing;
    // Outside as `fill` decides it, so that no point on the boundary is both.
    lattice.collect(shape.bounds(), thickness, |p| {
        !shape.contains(p) && shape.signed_distance(p, 2.0 * thickness).abs() < thickness
    })
}
