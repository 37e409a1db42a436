//! Boxes and balls, and the combinations of any shapes. A union's signed distance is the
//! least of its parts', an intersection's the largest, a difference's that of the first
//! and the second's complement. The sign is exact, and so is the size outside a union;
//! elsewhere the size is a bound from below, exact but near the edges where two parts
//! meet: there the wall layers round a convex corner come out square, not rounded (what a
//! tank's corner wants).

use super::Shape;
use crate::error::{input, Result};

/// An axis-aligned box from `lower` to `upper`.
#[derive(Clone, Debug)]
pub struct Cuboid<const D: usize> {
    pub lower: [f64; D],
    pub upper: [f64; D],
}

impl<const D: usize> Cuboid<D> {
    pub fn new(lower: [f64; D], upper: [f64; D]) -> Result<Self> {
        for k in 0..D {
            if !(lower[k].is_finite() && upper[k].is_finite() && upper[k] > lower[k]) {
                return input(format!(
                    "a box needs each upper corner coordinate above the lower one, got lower {lower:?} and upper {upper:?}"
                ));
            }
        }
        Ok(Cuboid { lower, upper })
    }
}

impl<const D: usize> Shape<D> for Cuboid<D> {
    fn bounds(&self) -> ([f64; D], [f64; D]) {
        (self.lower, self.upper)
    }
    fn signed_distance(&self, p: [f64; D], within: f64) -> f64 {
        // Per axis, how far p is outside the slab (negative: inside it).
        let q: [f64; D] = std::array::from_fn(|k| (self.lower[k] - p[k]).max(p[k] - self.upper[k]));
        let outside = q.iter().map(|x| x.max(0.0).powi(2)).sum::<f64>().sqrt();
        let inside = q.iter().copied().fold(f64::NEG_INFINITY, f64::max).min(0.0);
        (outside + inside).clamp(-within, within)
    }
}

/// A disc (2D) or ball (3D).
#[derive(Clone, Debug)]
pub struct Ball<const D: usize> {
    pub center: [f64; D],
    pub radius: f64,
}

impl<const D: usize> Ball<D> {
    pub fn new(center: [f64; D], radius: f64) -> Result<Self> {
        if !(radius > 0.0 && radius.is_finite()) || center.iter().any(|c| !c.is_finite()) {
            return input(format!(
                "a ball needs a finite centre and a positive radius, got centre {center:?} and radius {radius}"
            ));
        }
        Ok(Ball { center, radius })
    }
}

impl<const D: usize> Shape<D> for Ball<D> {
    fn bounds(&self) -> ([f64; D], [f64; D]) {
        (
            std::array::from_fn(|k| self.center[k] - self.radius),
            std::array::from_fn(|k| self.center[k] + self.radius),
        )
    }
    fn signed_distance(&self, p: [f64; D], within: f64) -> f64 {
        let r = (0..D)
            .map(|k| (p[k] - self.center[k]).powi(2))
            .sum::<f64>()
            .sqrt();
        (r - self.radius).clamp(-within, within)
    }
}

/// The points in any of the parts.
pub struct Union<const D: usize>(pub Vec<Box<dyn Shape<D>>>);
/// The points in all of the parts.
pub struct Intersection<const D: usize>(pub Vec<Box<dyn Shape<D>>>);
/// The points of `from` that are not in `minus` (a tank's water minus an obstacle).
pub struct Difference<const D: usize> {
    pub from: Box<dyn Shape<D>>,
    pub minus: Box<dyn Shape<D>>,
}

pub fn union<const D: usize>(parts: Vec<Box<dyn Shape<D>>>) -> Result<Union<D>> {
    if parts.is_empty() {
        return input("a union needs at least one shape");
    }
    Ok(Union(parts))
}

pub fn intersection<const D: usize>(parts: Vec<Box<dyn Shape<D>>>) -> Result<Intersection<D>> {
    if parts.is_empty() {
        return input("an intersection needs at least one shape");
    }
    Ok(Intersection(parts))
}

pub fn difference<const D: usize>(
    from: impl Shape<D> + 'static,
    minus: impl Shape<D> + 'static,
) -> Difference<D> {
    Difference {
        from: Box::new(from),
        minus: Box::new(minus),
    }
}

/// The box around the boxes of `parts` (`outer`), or their common part.
fn joined<const D: usize>(parts: &[Box<dyn Shape<D>>], outer: bool) -> ([f64; D], [f64; D]) {
    let mut it = parts.iter().map(|s| s.bounds());
    let (mut lo, mut hi) = it.next().expect("checked at construction");
    for (l, h) in it {
        for k in 0..D {
            if outer {
                lo[k] = lo[k].min(l[k]);
                hi[k] = hi[k].max(h[k]);
            } else {
                lo[k] = lo[k].max(l[k]);
                hi[k] = hi[k].min(h[k]);
            }
        }
    }
    (lo, hi)
}

impl<const D: usize> Shape<D> for Union<D> {
    fn bounds(&self) -> ([f64; D], [f64; D]) {
        joined(&self.0, true)
    }
    fn signed_distance(&self, p: [f64; D], within: f64) -> f64 {
        self.0
            .iter()
            .map(|s| s.signed_distance(p, within))
            .fold(f64::INFINITY, f64::min)
    }
    fn contains(&self, p: [f64; D]) -> bool {
        self.0.iter().any(|s| s.contains(p))
    }
}

impl<const D: usize> Shape<D> for Intersection<D> {
    fn bounds(&self) -> ([f64; D], [f64; D]) {
        joined(&self.0, false)
    }
    fn signed_distance(&self, p: [f64; D], within: f64) -> f64 {
        self.0
            .iter()
            .map(|s| s.signed_distance(p, within))
            .fold(f64::NEG_INFINITY, f64::max)
    }
    fn contains(&self, p: [f64; D]) -> bool {
        self.0.iter().all(|s| s.contains(p))
    }
}

impl<const D: usize> Shape<D> for Difference<D> {
    fn bounds(&self) -> ([f64; D], [f64; D]) {
        self.from.bounds()
    }
    fn signed_distance(&self, p: [f64; D], within: f64) -> f64 {
        self.from
            .signed_distance(p, within)
            .max(-self.minus.signed_distance(p, within))
    }
    fn contains(&self, p: [f64; D]) -> bool {
        self.from.contains(p) && !self.minus.contains(p)
    }
}
