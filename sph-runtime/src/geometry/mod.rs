//! A user's geometry: regions of space (`Shape`) from boxes, balls, closed polygons and
//! closed STL surfaces, combined by union, difference and intersection (as TrixiParticles'
//! `ComplexShape`), sampled into particles on a lattice: the interior filled, and layers of
//! wall particles around it; and particle sets read from CSV and VTK files.
//!
//! Every shape answers one question, its signed distance (negative inside), which makes
//! the combinations one line each and the sampling one loop for all of them.

mod csg;
mod mesh;
mod particle_set;
mod polygon;
mod sampling;

pub use csg::{difference, intersection, union, Ball, Cuboid, Difference, Intersection, Union};
pub use mesh::TriangleMesh;
pub use particle_set::{ParticleField, ParticleSet};
pub use polygon::Polygon;
pub use sampling::{fill, wall_layers, Lattice};

/// A region of space with a closed boundary.
pub trait Shape<const D: usize>: Send + Sync {
    /// The smallest axis-aligned box that holds the region: (lower corner, upper corner).
    fn bounds(&self) -> ([f64; D], [f64; D]);
    /// The distance from `p` to the region's boundary, negative inside, clamped to
    /// [-`within`, `within`]: the sampling needs the distance only within a few spacings
    /// of the boundary, and the sign everywhere (so the sign is exact at any distance).
    fn signed_distance(&self, p: [f64; D], within: f64) -> f64;
    /// Whether `p` is inside (where only the sign is wanted: filling).
    fn contains(&self, p: [f64; D]) -> bool {
        self.signed_distance(p, f64::MIN_POSITIVE) < 0.0
    }
}

impl<const D: usize> Shape<D> for Box<dyn Shape<D>> {
    fn bounds(&self) -> ([f64; D], [f64; D]) {
        self.as_ref().bounds()
    }
    fn signed_distance(&self, p: [f64; D], within: f64) -> f64 {
        self.as_ref().signed_distance(p, within)
    }
    fn contains(&self, p: [f64; D]) -> bool {
        self.as_ref().contains(p)
    }
}

/// The distance from `p` to the segment from `a` to `b`, in any dimension.
pub(crate) fn segment_distance<const D: usize>(p: [f64; D], a: [f64; D], b: [f64; D]) -> f64 {
    let ab: [f64; D] = std::array::from_fn(|k| b[k] - a[k]);
    let ap: [f64; D] = std::array::from_fn(|k| p[k] - a[k]);
    let len2: f64 = ab.iter().map(|x| x * x).sum();
    let t = if len2 > 0.0 {
        (ab.iter().zip(&ap).map(|(x, y)| x * y).sum::<f64>() / len2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    (0..D)
        .map(|k| (ap[k] - t * ab[k]).powi(2))
        .sum::<f64>()
        .sqrt()
}

#[cfg(test)]
mod tests;
