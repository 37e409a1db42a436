//! A closed polygon in 2D: a list of corners, the last joined to the first.

use super::{segment_distance, Shape};
use crate::error::{input, Result};

/// A simple closed polygon (its edges do not cross), in either orientation.
#[derive(Clone, Debug)]
pub struct Polygon {
    corners: Vec<[f64; 2]>,
}

/// Polygons above this many corners skip the test for crossing edges (it takes
/// `corners^2` steps).
const CROSSING_CHECK_LIMIT: usize = 20_000;

impl Polygon {
    /// A polygon through `corners`; a last corner equal to the first is dropped.
    pub fn new(mut corners: Vec<[f64; 2]>) -> Result<Self> {
        if corners.len() > 1 && corners.first() == corners.last() {
            corners.pop();
        }
        if corners.len() < 3 {
            return input(format!(
                "a polygon needs at least 3 corners, got {}",
                corners.len()
            ));
        }
        if let Some(i) = corners
            .iter()
            .position(|c| !(c[0].is_finite() && c[1].is_finite()))
        {
            return input(format!(
                "corner {i} of the polygon is not a finite point: {:?}",
                corners[i]
            ));
        }
        let n = corners.len();
        for i in 0..n {
            if corners[i] == corners[(i + 1) % n] {
                return input(format!(
                    "corners {i} and {} of the polygon are the same point {:?}: remove one",
                    (i + 1) % n,
                    corners[i]
                ));
            }
        }
        let p = Polygon { corners };
        if n <= CROSSING_CHECK_LIMIT {
            p.check_simple()?;
        }
        if p.area().abs() == 0.0 {
            return input("the polygon encloses no area: its corners are on one line");
        }
        Ok(p)
    }

    pub fn corners(&self) -> &[[f64; 2]] {
        &self.corners
    }

    /// The signed area (positive for corners counter-clockwise).
    pub fn area(&self) -> f64 {
        let n = self.corners.len();
        0.5 * (0..n)
            .map(|i| {
                let (a, b) = (self.corners[i], self.corners[(i + 1) % n]);
                a[0] * b[1] - b[0] * a[1]
            })
            .sum::<f64>()
    }

    fn edge(&self, i: usize) -> ([f64; 2], [f64; 2]) {
        (self.corners[i], self.corners[(i + 1) % self.corners.len()])
    }

    /// Two edges that are not neighbours must not touch.
    fn check_simple(&self) -> Result<()> {
        let n = self.corners.len();
        let cross = |o: [f64; 2], a: [f64; 2], b: [f64; 2]| {
            (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])
        };
        for i in 0..n {
            let (a, b) = self.edge(i);
            for j in i + 2..n {
                if i == 0 && j == n - 1 {
                    continue; // neighbours through the closing edge
                }
                let (c, d) = self.edge(j);
                let (d1, d2) = (cross(a, b, c), cross(a, b, d));
                let (d3, d4) = (cross(c, d, a), cross(c, d, b));
                if d1 * d2 <= 0.0 && d3 * d4 <= 0.0 {
                    // Touching in a point or overlapping on a line (collinear edges whose
                    // boxes overlap) both count.
                    let collinear_apart = d1 == 0.0
                        && d2 == 0.0
                        && (a[0].max(b[0]) < c[0].min(d[0])
                            || c[0].max(d[0]) < a[0].min(b[0])
                            || a[1].max(b[1]) < c[1].min(d[1])
                            || c[1].max(d[1]) < a[1].min(b[1]));
                    if !collinear_apart {
                        return input(format!(
                            "the polygon's edges {i} ({a:?} to {b:?}) and {j} ({c:?} to {d:?}) cross: \
                             a polygon's corners must go round its boundary once"
                        ));
                    }
                }
            }
        }
        Ok(())
    }

    /// Whether `p` is inside, by its winding number (robust on either orientation).
    pub fn contains(&self, p: [f64; 2]) -> bool {
        let mut winding = 0i32;
        for i in 0..self.corners.len() {
            let (a, b) = self.edge(i);
            let side = (b[0] - a[0]) * (p[1] - a[1]) - (p[0] - a[0]) * (b[1] - a[1]);
            if a[1] <= p[1] {
                if b[1] > p[1] && side > 0.0 {
                    winding += 1;
                }
            } else if b[1] <= p[1] && side < 0.0 {
                winding -= 1;
            }
        }
        winding != 0
    }
}

impl Shape<2> for Polygon {
    fn bounds(&self) -> ([f64; 2], [f64; 2]) {
        let mut lo = self.corners[0];
        let mut hi = lo;
        for c in &self.corners {
            for k in 0..2 {
                lo[k] = lo[k].min(c[k]);
                hi[k] = hi[k].max(c[k]);
            }
        }
        (lo, hi)
    }
    fn signed_distance(&self, p: [f64; 2], within: f64) -> f64 {
        let d = (0..self.corners.len())
            .map(|i| {
                let (a, b) = self.edge(i);
                segment_distance(p, a, b)
            })
            .fold(f64::INFINITY, f64::min)
            .min(within);
        if self.contains(p) {
            -d
        } else {
            d
        }
    }
    fn contains(&self, p: [f64; 2]) -> bool {
        Polygon::contains(self, p)
    }
}
