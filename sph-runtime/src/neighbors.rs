//! Neighbour search. Every strategy answers the same question (which points lie strictly
//! within `radius` of x) with the same arithmetic, so their answers are identical sets.

use crate::periodic::Periodic;
use crate::{Real, Vector};
use rayon::prelude::*;

/// Points per rayon task in the grid build (below it, splitting costs more than it gains).
const GRID_CHUNK: usize = 4096;

pub trait NeighborSearch<T: Real, const D: usize>: Send + Sync {
    /// Rebuilds the structure for these points (called whenever they have moved).
    fn update(&mut self, points: &[Vector<T, D>]);
    /// Calls `f(j, x - x_j, |x - x_j|^2)` for every point j with |x - x_j| < radius.
    fn for_each_neighbor<F: FnMut(usize, Vector<T, D>, T)>(&self, x: &Vector<T, D>, f: F);
}

/// The reference: tests every point.
pub struct AllPairs<T: Real, const D: usize> {
    radius2: T,
    points: Vec<Vector<T, D>>,
}

impl<T: Real, const D: usize> AllPairs<T, D> {
    pub fn new(radius: T) -> Self {
        AllPairs {
            radius2: radius * radius,
            points: Vec::new(),
        }
    }
}

impl<T: Real, const D: usize> NeighborSearch<T, D> for AllPairs<T, D> {
    fn update(&mut self, points: &[Vector<T, D>]) {
        self.points = points.to_vec();
    }
    fn for_each_neighbor<F: FnMut(usize, Vector<T, D>, T)>(&self, x: &Vector<T, D>, mut f: F) {
        for (j, p) in self.points.iter().enumerate() {
            let r = x - p;
            let r2 = r.norm_squared();
            if r2 < self.radius2 {
                f(j, r, r2);
            }
        }
    }
}

/// A uniform grid of cells at least `radius` wide, particles sorted by cell (a stable
/// counting sort, so the order of neighbours, and hence every sum, is deterministic).
/// The box is the points' bounding box, recomputed on every update, so points may go
/// anywhere. Sorted copies of the positions keep the distance tests cache-friendly.
/// Along periodic axes the grid spans the box with a whole number of cells, cell indices
/// wrap, and distances take the nearest image.
#[derive(Clone)]
pub struct CellGrid<T: Real, const D: usize> {
    radius: T,
    radius2: T,
    /// 1 / the cells' width along each axis (`coord` multiplies: every query of every
    /// pair pass takes D cell coordinates).
    inv_cell: [f64; D],
    periodic: Periodic,
    origin: [f64; D],
    dims: [usize; D],
    /// `cell_start[c]..cell_start[c + 1]` are the sorted slots of cell c.
    cell_start: Vec<u32>,
    sorted: Vec<u32>,
    sorted_x: Vec<Vector<T, D>>,
    cell_of: Vec<u32>,
    /// How many cells away a neighbour may be: 2 (cells of half the support) without
    /// periodic axes, 1 with them (the periodic loop wraps three cells an axis).
    reach: i64,
}

impl<T: Real, const D: usize> CellGrid<T, D> {
    pub fn new(radius: T) -> Self {
        CellGrid {
            radius,
            radius2: radius * radius,
            inv_cell: [1.0 / radius.f64(); D],
            periodic: Periodic::default(),
            origin: [0.0; D],
            dims: [1; D],
            cell_start: vec![0, 0],
            sorted: Vec::new(),
            sorted_x: Vec::new(),
            cell_of: Vec::new(),
            reach: 1,
        }
    }

    pub fn radius(&self) -> T {
        self.radius
    }

    /// The points in cell order as the last `update` sorted them: slot s of the sorted
    /// arrays holds point `order()[s]`.
    pub fn order(&self) -> &[u32] {
        &self.sorted
    }

    /// Wraps cells and distances across the faces of this box (see `Scene::set_periodic`).
    pub fn set_periodic(&mut self, periodic: Periodic) {
        self.periodic = periodic;
    }

    pub fn cells(&self) -> usize {
        self.dims.iter().product()
    }

    /// The cell coordinate along axis k: the floor of (x - origin) / cell, written so
    /// that it inlines (`f64::floor` is a libm call without SSE4.1); the same integer for
    /// every finite quotient. The grid's build and its queries both take it, so a point
    /// on a cell's face is in one cell for both.
    #[inline(always)]
    fn coord(&self, x: &Vector<T, D>, k: usize) -> i64 {
        let q = (x[k].f64() - self.origin[k]) * self.inv_cell[k];
        let t = q as i64;
        t - ((t as f64) > q) as i64
    }

    /// The cell index along axis k: wrapped on periodic axes, clamped on the others.
    #[inline(always)]
    fn cell_index(&self, x: &Vector<T, D>, k: usize) -> usize {
        let c = self.coord(x, k);
        if self.is_periodic(k) {
            c.rem_euclid(self.dims[k] as i64) as usize
        } else {
            (c.max(0) as usize).min(self.dims[k] - 1)
        }
    }

    fn is_periodic(&self, k: usize) -> bool {
        self.periodic.axis(k).is_some()
    }

    /// The neighbour loop across periodic faces: up to three cells per axis, wrapped,
    /// each scanned on its own, and the nearest image of every distance.
    fn for_each_neighbor_periodic<F: FnMut(usize, Vector<T, D>, T)>(
        &self,
        x: &Vector<T, D>,
        radius2: T,
        mut f: F,
    ) {
        let mut cells = [[0usize; 3]; D];
        let mut count = [0usize; D];
        for k in 0..D {
            let n = self.dims[k] as i64;
            let c = self.coord(x, k);
            if self.is_periodic(k) {
                let c = c.rem_euclid(n);
                for (q, d) in [-1i64, 0, 1].iter().enumerate() {
                    cells[k][q] = (c + d).rem_euclid(n) as usize;
                }
                count[k] = 3;
            } else {
                let (l, h) = ((c - 1).max(0), (c + 1).min(n - 1));
                if l > h {
                    return;
                }
                for (q, v) in (l..=h).enumerate() {
                    cells[k][q] = v as usize;
                }
                count[k] = (h - l + 1) as usize;
            }
        }
        let mut idx = [0usize; D];
        loop {
            let mut c = 0usize;
            let mut stride = 1usize;
            for k in 0..D {
                c += cells[k][idx[k]] * stride;
                stride *= self.dims[k];
            }
            let (start, end) = (self.cell_start[c] as usize, self.cell_start[c + 1] as usize);
            for s in start..end {
                let r = self.periodic.nearest(x - self.sorted_x[s]);
                let r2 = r.norm_squared();
                if r2 < radius2 {
                    f(self.sorted[s] as usize, r, r2);
                }
            }
            let mut k = 0;
            loop {
                if k == D {
                    return;
                }
                if idx[k] + 1 < count[k] {
                    idx[k] += 1;
                    break;
                }
                idx[k] = 0;
                k += 1;
            }
        }
    }
}

impl<T: Real, const D: usize> NeighborSearch<T, D> for CellGrid<T, D> {
    fn update(&mut self, points: &[Vector<T, D>]) {
        let n = points.len();
        // The bounding box and each point's cell in parallel; the counting sort after them
        // is integer work over the points, once.
        let (mut lo, mut hi) = points
            .par_iter()
            .with_min_len(GRID_CHUNK)
            .fold(
                || ([f64::INFINITY; D], [f64::NEG_INFINITY; D]),
                |(mut lo, mut hi), p| {
                    for k in 0..D {
                        let v = p[k].f64();
                        lo[k] = lo[k].min(v);
                        hi[k] = hi[k].max(v);
                    }
                    (lo, hi)
                },
            )
            .reduce(
                || ([f64::INFINITY; D], [f64::NEG_INFINITY; D]),
                |(mut lo, mut hi), (l, h)| {
                    for k in 0..D {
                        lo[k] = lo[k].min(l[k]);
                        hi[k] = hi[k].max(h[k]);
                    }
                    (lo, hi)
                },
            );
        if n == 0 || lo.iter().chain(hi.iter()).any(|v| !v.is_finite()) {
            // Nothing to find (non-finite points are reported by the watchdog).
            lo = [0.0; D];
            hi = [0.0; D];
        }
        // Without periodic axes, cells of half the support: the 5^D cells around a point
        // hold 2.0 (2D) to 3.7 (3D) times the particles inside its support, where 3^D
        // cells of the support would hold 2.9 to 6.4 times. A margin keeps every pair
        // within `radius` at most `reach` cells apart even after rounding; a cap on the
        // cell count keeps sparse clouds from exhausting memory (larger cells stay
        // correct, only slower).
        self.reach = if self.periodic.is_empty() { 2 } else { 1 };
        let mut cell = self.radius.f64() / self.reach as f64 * (1.0 + 1e-6);
        let limit = (8 * n).max(1 << 16) as f64;
        let periodic_cells: f64 = self.periodic.axes.iter().map(|a| a.cells as f64).product();
        loop {
            let cells: f64 = (0..D)
                .filter(|&k| !self.is_periodic(k))
                .map(|k| ((hi[k] - lo[k]) / cell).floor() + 1.0)
                .product::<f64>()
                * periodic_cells;
            if cells <= limit.max(periodic_cells) {
                break;
            }
            cell *= (cells / limit).powf(1.0 / D as f64).max(1.01);
        }
        for k in 0..D {
            self.inv_cell[k] = 1.0 / cell;
            self.origin[k] = lo[k];
            self.dims[k] = ((hi[k] - lo[k]) / cell).floor() as usize + 1;
        }
        // Periodic axes: the box, in whole cells of at least the support radius.
        for a in &self.periodic.axes {
            self.origin[a.axis] = a.lo;
            self.dims[a.axis] = a.cells;
            self.inv_cell[a.axis] = a.cells as f64 / a.length;
        }
        let ncells = self.cells();
        self.cell_start.clear();
        self.cell_start.resize(ncells + 1, 0);
        self.cell_of.resize(n, 0);
        let mut cell_of = std::mem::take(&mut self.cell_of);
        let grid = &*self;
        cell_of
            .par_iter_mut()
            .zip(points.par_iter())
            .with_min_len(GRID_CHUNK)
            .for_each(|(c, p)| {
                let mut cell = 0usize;
                let mut stride = 1usize;
                for k in 0..D {
                    cell += grid.cell_index(p, k) * stride;
                    stride *= grid.dims[k];
                }
                *c = cell as u32;
            });
        self.cell_of = cell_of;
        for &c in &self.cell_of {
            self.cell_start[c as usize + 1] += 1;
        }
        for c in 0..ncells {
            self.cell_start[c + 1] += self.cell_start[c];
        }
        self.sorted.resize(n, 0);
        self.sorted_x.resize(n, Vector::zeros());
        let mut fill: Vec<u32> = self.cell_start[..ncells].to_vec();
        for (i, &c) in self.cell_of.iter().enumerate() {
            let slot = fill[c as usize] as usize;
            fill[c as usize] += 1;
            self.sorted[slot] = i as u32;
            self.sorted_x[slot] = points[i];
        }
    }

    #[inline]
    fn for_each_neighbor<F: FnMut(usize, Vector<T, D>, T)>(&self, x: &Vector<T, D>, f: F) {
        self.for_each_neighbor_within(x, self.radius2, f)
    }
}

impl<T: Real, const D: usize> CellGrid<T, D> {
    /// `for_each_neighbor` within a smaller radius than the grid's (`radius2`, squared): a
    /// pass whose support is smaller than the largest one searching this grid.
    #[inline]
    pub fn for_each_neighbor_within<F: FnMut(usize, Vector<T, D>, T)>(
        &self,
        x: &Vector<T, D>,
        radius2: T,
        mut f: F,
    ) {
        if !self.periodic.is_empty() {
            return self.for_each_neighbor_periodic(x, radius2, f);
        }
        for &(start, end) in self.rows(x).runs() {
            for s in start as usize..end as usize {
                let r = x - self.sorted_x[s];
                let r2 = r.norm_squared();
                if r2 < radius2 {
                    f(self.sorted[s] as usize, r, r2);
                }
            }
        }
    }
}

/// The candidates of one query, non-periodic grids only: up to 5^(D-1) runs of sorted
/// slots (`CellGrid::rows`), each the cells of one row along axis 0 (which are
/// contiguous), in the order `for_each_neighbor` visits them.
#[derive(Clone, Copy, Debug)]
pub struct Rows {
    pub runs: [(u32, u32); 25],
    pub count: usize,
}

impl Rows {
    #[inline(always)]
    pub fn runs(&self) -> &[(u32, u32)] {
        &self.runs[..self.count]
    }
}

impl<T: Real, const D: usize> CellGrid<T, D> {
    /// Whether `rows` serves this grid (no periodic axis).
    pub fn has_rows(&self) -> bool {
        self.periodic.is_empty()
    }

    /// The candidate runs of sorted slots for a query at x (see `Rows`); the caller
    /// tests `sorted_positions()[s]` against its radius and takes `order()[s]`. The
    /// same candidates, in the same order, as `for_each_neighbor_within`.
    #[inline(always)]
    pub fn rows(&self, x: &Vector<T, D>) -> Rows {
        const { assert!(D <= 3, "grids of up to three dimensions") };
        let mut out = Rows {
            runs: [(0, 0); 25],
            count: 0,
        };
        let mut lo = [0usize; D];
        let mut hi = [0usize; D];
        for k in 0..D {
            let c = self.coord(x, k);
            let l = (c - self.reach).max(0);
            let h = (c + self.reach).min(self.dims[k] as i64 - 1);
            if l > h {
                return out;
            }
            lo[k] = l as usize;
            hi[k] = h as usize;
        }
        let mut idx = lo;
        loop {
            let mut row = 0usize;
            let mut stride = 1usize;
            for (k, &i) in idx.iter().enumerate() {
                row += if k == 0 { 0 } else { i * stride };
                stride *= self.dims[k];
            }
            out.runs[out.count] = (
                self.cell_start[row + lo[0]],
                self.cell_start[row + hi[0] + 1],
            );
            out.count += 1;
            let mut k = 1;
            loop {
                if k == D {
                    return out;
                }
                if idx[k] < hi[k] {
                    idx[k] += 1;
                    break;
                }
                idx[k] = lo[k];
                k += 1;
            }
        }
    }

    /// The positions in cell order (slot s holds point `order()[s]`).
    pub fn sorted_positions(&self) -> &[Vector<T, D>] {
        &self.sorted_x
    }
}

/// Neighbours found once and kept, for terms in the initial configuration (total
/// Lagrangian methods, whose neighbours never change): `list[start[i]..start[i + 1]]` are
/// the neighbours of particle i, in the cell grid's (deterministic) order.
#[derive(Clone, Debug, Default)]
pub struct NeighborList {
    pub start: Vec<u32>,
    pub list: Vec<u32>,
}

impl NeighborList {
    /// The neighbours in `b` within `radius` of each point of `a`.
    pub fn build<T: Real, const D: usize>(
        a: &[Vector<T, D>],
        b: &[Vector<T, D>],
        radius: T,
    ) -> Self {
        let mut grid = CellGrid::new(radius);
        grid.update(b);
        let mut out = NeighborList {
            start: Vec::with_capacity(a.len() + 1),
            list: Vec::new(),
        };
        out.start.push(0);
        for x in a {
            grid.for_each_neighbor(x, |j, _, _| out.list.push(j as u32));
            out.start.push(out.list.len() as u32);
        }
        out
    }

    pub fn neighbors(&self, i: usize) -> &[u32] {
        &self.list[self.start[i] as usize..self.start[i + 1] as usize]
    }
}
