//! Periodic boundaries: along the chosen axes the faces of a box are identified, so a
//! particle leaving through one face re-enters through the opposite one and neighbours are
//! found across it. Both backends use the same rules, written once here: positions are
//! wrapped into [lo, hi) after every move, the neighbour grid has a whole number of cells
//! across the box (wrapping cell indices), and distance vectors take the nearest image.

use crate::error::{input, Result};
use crate::{Real, Vector};
use std::fmt::Write as _;

/// One periodic axis: its extent and the cells of the neighbour grid across it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PeriodicAxis {
    pub axis: usize,
    pub lo: f64,
    pub length: f64,
    /// Grid cells across the box: each at least the kernel's support radius wide.
    pub cells: usize,
}

/// The periodic axes of a scene (the others are open or walled as usual).
#[derive(Clone, Debug, PartialEq, Default)]
pub struct Periodic {
    pub axes: Vec<PeriodicAxis>,
}

impl Periodic {
    /// Periodic along `axes` (by index) of the box `lo`..`hi`, for a kernel whose support
    /// radius is `radius`: the box must be at least three support radii long on each of
    /// them, so that a particle's neighbour cells are three different cells.
    pub fn new(lo: &[f64], hi: &[f64], axes: &[usize], radius: f64) -> Result<Self> {
        let mut out = Vec::new();
        for &axis in axes {
            if axis >= lo.len() || axis >= hi.len() {
                return input(format!(
                    "periodic axis {axis} does not exist in {} dimensions",
                    lo.len()
                ));
            }
            let (l, h) = (lo[axis], hi[axis]);
            if !(l.is_finite() && h.is_finite() && h > l) {
                return input(format!(
                    "the periodic box along axis {axis} must have finite bounds lo < hi, got {l} .. {h}"
                ));
            }
            let length = h - l;
            // A margin keeps rounding from making a cell narrower than the support.
            let cells = (length / (radius * (1.0 + 1e-4))).floor() as usize;
            if cells < 3 {
                return input(format!(
                    "the periodic box is {length} long along axis {axis}, shorter than three \
                     kernel support radii ({}): make the box larger or the smoothing length smaller",
                    3.0 * radius
                ));
            }
            if out.iter().any(|a: &PeriodicAxis| a.axis == axis) {
                return input(format!("periodic axis {axis} is named twice"));
            }
            out.push(PeriodicAxis {
                axis,
                lo: l,
                length,
                cells,
            });
        }
        Ok(Periodic { axes: out })
    }

    pub fn is_empty(&self) -> bool {
        self.axes.is_empty()
    }

    pub fn axis(&self, k: usize) -> Option<&PeriodicAxis> {
        self.axes.iter().find(|a| a.axis == k)
    }

    /// Moves a position into [lo, hi) along the periodic axes.
    #[inline]
    pub fn wrap<T: Real, const D: usize>(&self, x: &mut Vector<T, D>) {
        for a in &self.axes {
            let (lo, len) = (T::of(a.lo), T::of(a.length));
            let mut v = x[a.axis] - len * ((x[a.axis] - lo) / len).floor();
            if v >= lo + len {
                v -= len;
            }
            x[a.axis] = v;
        }
    }

    /// The nearest image of a distance vector between two wrapped positions.
    #[inline(always)]
    pub fn nearest<T: Real, const D: usize>(&self, mut r: Vector<T, D>) -> Vector<T, D> {
        for a in &self.axes {
            let (len, half) = (T::of(a.length), T::of(0.5 * a.length));
            let v = r[a.axis];
            if v > half {
                r[a.axis] = v - len;
            } else if v < -half {
                r[a.axis] = v + len;
            }
        }
        r
    }

    /// The first periodic axis along which x lies outside the box (beyond rounding).
    pub fn axis_outside(&self, x: &[f64]) -> Option<usize> {
        self.axes
            .iter()
            .find(|a| {
                // f32 positions may round a hair outside a face.
                let tol = 1e-6 * a.length;
                x[a.axis] < a.lo - tol || x[a.axis] > a.lo + a.length + tol
            })
            .map(|a| a.axis)
    }

    /// The WGSL of the same rules: `grid_cell` (wrapped on periodic axes), `grid_wrap`,
    /// `nearest_image` and `wrap_position`, with the box baked in as constants.
    pub fn wgsl(&self, dim: usize) -> String {
        let ivec = if dim == 2 { "vec2<i32>" } else { "vec3<i32>" };
        let f = |v: f64| format!("{:e}", v as f32);
        let mut cell = String::new();
        let mut wrap_cell = String::new();
        let mut nearest = String::new();
        let mut wrap_x = String::new();
        for a in &self.axes {
            let (k, n) = (a.axis, a.cells);
            let _ = write!(
                cell,
                " c[{k}] = i32(floor((x[{k}] - {}) * {}));",
                f(a.lo),
                f(a.cells as f64 / a.length)
            );
            let _ = write!(wrap_cell, " w[{k}] = ((w[{k}] % {n}) + {n}) % {n};");
            let _ = write!(
                nearest,
                " if (m[{k}] > {h}) {{ m[{k}] = m[{k}] - {l}; }} else if (m[{k}] < -{h}) {{ m[{k}] = m[{k}] + {l}; }}",
                h = f(0.5 * a.length),
                l = f(a.length)
            );
            let _ = write!(
                wrap_x,
                " y[{k}] = y[{k}] - {l} * floor((y[{k}] - {lo}) / {l}); if (y[{k}] >= {lo} + {l}) {{ y[{k}] = y[{k}] - {l}; }}",
                l = f(a.length),
                lo = f(a.lo)
            );
        }
        format!(
            "fn grid_wrap(c: {ivec}) -> {ivec} {{ var w = c;{wrap_cell} return w; }}\n\
             fn grid_cell(x: VecN, inv_cell: f32) -> {ivec} {{ var c = {ivec}(floor(x * inv_cell));{cell} return grid_wrap(c); }}\n\
             fn nearest_image(r: VecN) -> VecN {{ var m = r;{nearest} return m; }}\n\
             fn wrap_position(x: VecN) -> VecN {{ var y = x;{wrap_x} return y; }}\n"
        )
    }
}
