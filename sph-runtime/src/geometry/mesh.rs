//! A closed triangulated surface in 3D, from an STL file (binary or ASCII).
//!
//! Inside or outside is the parity of the crossings of a ray along +x (through a point
//! moved by a tiny irrational offset across the ray, so that it meets no edge or vertex
//! of a mesh aligned with the lattice); the distance is the nearest triangle's, searched
//! in a grid of cells. Both look only at the triangles near the point.

use super::Shape;
use crate::error::{input, Error, Result};
use std::path::Path;

type P3 = [f64; 3];

/// A closed surface of triangles: each edge is shared by an even number of them.
pub struct TriangleMesh {
    vertices: Vec<P3>,
    triangles: Vec<[usize; 3]>,
    lower: P3,
    upper: P3,
    /// The triangles whose (y, z) box overlaps each bin of a grid over the (y, z) box:
    /// the candidates for a ray along x.
    rays: Bins<2>,
    /// The triangles whose box overlaps each cell of a grid over the box: the candidates
    /// for the nearest.
    cells: Bins<3>,
    /// The ray's offset across itself, in y and z.
    nudge: [f64; 2],
}

/// Triangle indices by cell of a regular grid, in one array (`start[c]..start[c + 1]`).
struct Bins<const N: usize> {
    lower: [f64; N],
    size: [f64; N],
    count: [usize; N],
    start: Vec<u32>,
    items: Vec<u32>,
}

impl<const N: usize> Bins<N> {
    /// `boxes[i]` is triangle i's (lower, upper) in the grid's axes.
    fn new(
        lower: [f64; N],
        upper: [f64; N],
        per_axis: usize,
        boxes: &[([f64; N], [f64; N])],
    ) -> Self {
        let size = std::array::from_fn(|k| ((upper[k] - lower[k]) / per_axis as f64).max(1e-300));
        let mut bins = Bins {
            lower,
            size,
            count: [per_axis; N],
            start: Vec::new(),
            items: Vec::new(),
        };
        let ranges: Vec<_> = boxes
            .iter()
            .map(|(lo, hi)| (bins.cell_of(*lo), bins.cell_of(*hi)))
            .collect();
        // Count per cell, sum the counts into starts, then place.
        let mut start = vec![0u32; per_axis.pow(N as u32) + 1];
        for &(a, b) in &ranges {
            for_range(bins.count, a, b, |c| start[c + 1] += 1);
        }
        for c in 1..start.len() {
            start[c] += start[c - 1];
        }
        let mut items = vec![0u32; start[start.len() - 1] as usize];
        let mut next = start.clone();
        for (i, &(a, b)) in ranges.iter().enumerate() {
            for_range(bins.count, a, b, |c| {
                items[next[c] as usize] = i as u32;
                next[c] += 1;
            });
        }
        bins.start = start;
        bins.items = items;
        bins
    }
    /// The cell index per axis of `p`, clamped into the grid.
    fn cell_of(&self, p: [f64; N]) -> [usize; N] {
        std::array::from_fn(|k| {
            let i = ((p[k] - self.lower[k]) / self.size[k]).floor();
            i.clamp(0.0, (self.count[k] - 1) as f64) as usize
        })
    }
    fn flat(&self, c: [usize; N]) -> usize {
        flat(self.count, c)
    }
    fn items(&self, cell: usize) -> &[u32] {
        &self.items[self.start[cell] as usize..self.start[cell + 1] as usize]
    }
}

fn flat<const N: usize>(count: [usize; N], c: [usize; N]) -> usize {
    (0..N).rev().fold(0, |acc, k| acc * count[k] + c[k])
}

/// Calls `f` with the flat index of every cell from `a` to `b` (inclusive, per axis).
fn for_range<const N: usize>(
    count: [usize; N],
    a: [usize; N],
    b: [usize; N],
    mut f: impl FnMut(usize),
) {
    let mut c = a;
    loop {
        f(flat(count, c));
        let mut k = 0;
        loop {
            if k == N {
                return;
            }
            if c[k] < b[k] {
                c[k] += 1;
                break;
            }
            c[k] = a[k];
            k += 1;
        }
    }
}

fn sub(a: P3, b: P3) -> P3 {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}
fn dot(a: P3, b: P3) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}
fn along(a: P3, d: P3, t: f64) -> P3 {
    [a[0] + t * d[0], a[1] + t * d[1], a[2] + t * d[2]]
}

/// The point of triangle (a, b, c) nearest to p (Ericson, Real-Time Collision Detection,
/// 5.1.5: by the Voronoi regions of the corners, edges and face).
fn closest_on_triangle(p: P3, a: P3, b: P3, c: P3) -> P3 {
    let (ab, ac, ap) = (sub(b, a), sub(c, a), sub(p, a));
    let (d1, d2) = (dot(ab, ap), dot(ac, ap));
    if d1 <= 0.0 && d2 <= 0.0 {
        return a;
    }
    let bp = sub(p, b);
    let (d3, d4) = (dot(ab, bp), dot(ac, bp));
    if d3 >= 0.0 && d4 <= d3 {
        return b;
    }
    let vc = d1 * d4 - d3 * d2;
    if vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0 {
        return along(a, ab, d1 / (d1 - d3));
    }
    let cp = sub(p, c);
    let (d5, d6) = (dot(ab, cp), dot(ac, cp));
    if d6 >= 0.0 && d5 <= d6 {
        return c;
    }
    let vb = d5 * d2 - d1 * d6;
    if vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0 {
        return along(a, ac, d2 / (d2 - d6));
    }
    let va = d3 * d6 - d5 * d4;
    if va <= 0.0 && d4 - d3 >= 0.0 && d5 - d6 >= 0.0 {
        return along(b, sub(c, b), (d4 - d3) / ((d4 - d3) + (d5 - d6)));
    }
    let denom = 1.0 / (va + vb + vc);
    along(along(a, ab, vb * denom), ac, vc * denom)
}

impl TriangleMesh {
    /// Reads a binary or ASCII STL file.
    pub fn from_stl(path: impl AsRef<Path>) -> Result<Self> {
        let path = path.as_ref();
        let shown = path.display().to_string();
        let file = std::fs::File::open(path).map_err(|e| Error::Io(shown.clone(), e))?;
        let mut reader = std::io::BufReader::new(file);
        let mesh = stl_io::read_stl(&mut reader).map_err(|e| {
            Error::Input(format!(
                "{shown} is not an STL file that could be read (binary or ASCII): {e}"
            ))
        })?;
        // stl_io joins vertices of the same bits; -0.0 and 0.0 are joined here too (+ 0.0
        // makes both 0.0), so that a face on a coordinate plane does not open an edge.
        let mut index = std::collections::HashMap::new();
        let mut vertices: Vec<P3> = Vec::new();
        let joined: Vec<usize> = mesh
            .vertices
            .iter()
            .map(|v| {
                let p = [v[0] as f64 + 0.0, v[1] as f64 + 0.0, v[2] as f64 + 0.0];
                *index.entry(p.map(f64::to_bits)).or_insert_with(|| {
                    vertices.push(p);
                    vertices.len() - 1
                })
            })
            .collect();
        let triangles = mesh
            .faces
            .iter()
            .map(|f| f.vertices.map(|v| joined[v]))
            .collect();
        Self::new(vertices, triangles).map_err(|e| match e {
            Error::Input(m) => Error::Input(format!("{shown}: {m}")),
            e => e,
        })
    }

    /// A mesh of `triangles`, each three indices into `vertices`. A triangle with a
    /// vertex twice (no area: it neither crosses a ray nor is nearest) is dropped.
    pub fn new(vertices: Vec<P3>, mut triangles: Vec<[usize; 3]>) -> Result<Self> {
        triangles.retain(|t| t[0] != t[1] && t[1] != t[2] && t[2] != t[0]);
        if triangles.is_empty() {
            return input("the surface has no triangles");
        }
        if let Some(i) = vertices
            .iter()
            .position(|v| v.iter().any(|x| !x.is_finite()))
        {
            return input(format!(
                "vertex {i} of the surface is not finite: {:?}",
                vertices[i]
            ));
        }
        if let Some(t) = triangles
            .iter()
            .position(|t| t.iter().any(|&v| v >= vertices.len()))
        {
            return input(format!(
                "triangle {t} names a vertex beyond the {} there are",
                vertices.len()
            ));
        }
        check_closed(&vertices, &triangles)?;
        let mut lower = vertices[triangles[0][0]];
        let mut upper = lower;
        for t in &triangles {
            for &v in t {
                for k in 0..3 {
                    lower[k] = lower[k].min(vertices[v][k]);
                    upper[k] = upper[k].max(vertices[v][k]);
                }
            }
        }
        let boxes: Vec<(P3, P3)> = triangles
            .iter()
            .map(|t| {
                let mut lo = vertices[t[0]];
                let mut hi = lo;
                for &v in &t[1..] {
                    for k in 0..3 {
                        lo[k] = lo[k].min(vertices[v][k]);
                        hi[k] = hi[k].max(vertices[v][k]);
                    }
                }
                (lo, hi)
            })
            .collect();
        // About a triangle or a few per bin; at most 256 bins per axis for the rays and
        // 64 for the cells (a quarter of a million cells).
        let n = triangles.len() as f64;
        let ray_bins = (n.sqrt().ceil() as usize).clamp(1, 256);
        let cell_bins = (n.cbrt().ceil() as usize * 2).clamp(1, 64);
        let yz = |p: P3| [p[1], p[2]];
        let rays = Bins::new(
            yz(lower),
            yz(upper),
            ray_bins,
            &boxes
                .iter()
                .map(|(l, h)| (yz(*l), yz(*h)))
                .collect::<Vec<_>>(),
        );
        let cells = Bins::new(lower, upper, cell_bins, &boxes);
        let extent = (0..3).map(|k| upper[k] - lower[k]).fold(0.0, f64::max);
        let nudge = [
            0.754_877_666_246_692_7 * 1e-7 * extent,
            0.569_840_290_998_053_2 * 1e-7 * extent,
        ];
        Ok(TriangleMesh {
            vertices,
            triangles,
            lower,
            upper,
            rays,
            cells,
            nudge,
        })
    }

    /// The mesh scaled by `scale` about the origin, then moved by `offset` (an STL in
    /// millimetres takes a scale of 0.001).
    pub fn transformed(self, scale: f64, offset: P3) -> Result<Self> {
        if !(scale > 0.0 && scale.is_finite()) || offset.iter().any(|x| !x.is_finite()) {
            return input(format!(
                "a surface's scale must be positive and its offset finite, got scale {scale} and offset {offset:?}"
            ));
        }
        let vertices = self
            .vertices
            .iter()
            .map(|v| std::array::from_fn(|k| v[k] * scale + offset[k]))
            .collect();
        Self::new(vertices, self.triangles)
    }

    pub fn triangle_count(&self) -> usize {
        self.triangles.len()
    }

    fn corners(&self, t: u32) -> [P3; 3] {
        let t = self.triangles[t as usize];
        [
            self.vertices[t[0]],
            self.vertices[t[1]],
            self.vertices[t[2]],
        ]
    }

    /// The parity of the crossings of the ray from `p` (nudged across) along +x.
    pub fn contains(&self, p: P3) -> bool {
        if (0..3).any(|k| p[k] < self.lower[k] || p[k] > self.upper[k]) {
            return false;
        }
        let (y, z) = (p[1] + self.nudge[0], p[2] + self.nudge[1]);
        let bin = self.rays.flat(self.rays.cell_of([y, z]));
        let mut crossings = 0u32;
        for &t in self.rays.items(bin) {
            let [a, b, c] = self.corners(t);
            // Twice the signed areas, in (y, z), of the triangle's corners seen from the ray.
            let area = |u: P3, v: P3| (u[1] - y) * (v[2] - z) - (u[2] - z) * (v[1] - y);
            let (wa, wb, wc) = (area(b, c), area(c, a), area(a, b));
            let inside = (wa > 0.0 && wb > 0.0 && wc > 0.0) || (wa < 0.0 && wb < 0.0 && wc < 0.0);
            if inside {
                let x = (wa * a[0] + wb * b[0] + wc * c[0]) / (wa + wb + wc);
                if x > p[0] {
                    crossings += 1;
                }
            }
        }
        crossings % 2 == 1
    }

    /// The distance from `p` to the nearest triangle, where it is at most `within`.
    fn distance(&self, p: P3, within: f64) -> f64 {
        let lo = std::array::from_fn(|k| p[k] - within);
        let hi = std::array::from_fn(|k| p[k] + within);
        if (0..3).any(|k| hi[k] < self.lower[k] || lo[k] > self.upper[k]) {
            return within;
        }
        let mut best2 = within * within;
        let (a, b) = (self.cells.cell_of(lo), self.cells.cell_of(hi));
        for_range(self.cells.count, a, b, |cell| {
            for &t in self.cells.items(cell) {
                let [a, b, c] = self.corners(t);
                let q = closest_on_triangle(p, a, b, c);
                let d = sub(p, q);
                best2 = best2.min(dot(d, d));
            }
        });
        best2.sqrt()
    }
}

/// Every edge must be shared by an even number of triangles (two, on a manifold surface):
/// an edge of one triangle only is a hole, and a ray through it would see one crossing.
fn check_closed(vertices: &[P3], triangles: &[[usize; 3]]) -> Result<()> {
    let mut edges: Vec<(usize, usize)> = triangles
        .iter()
        .flat_map(|t| (0..3).map(move |i| (t[i].min(t[(i + 1) % 3]), t[i].max(t[(i + 1) % 3]))))
        .collect();
    edges.sort_unstable();
    let mut open = Vec::new();
    for run in edges.chunk_by(|a, b| a == b) {
        if run.len() % 2 == 1 {
            open.push(run[0]);
        }
    }
    if let Some(&(a, b)) = open.first() {
        return input(format!(
            "the surface is not closed: {} edges belong to an odd number of triangles (one from {:?} to {:?}); \
             a surface to fill must enclose its volume without holes (close them in the CAD tool, or with MeshLab's \
             or Blender's hole filling)",
            open.len(),
            vertices[a],
            vertices[b]
        ));
    }
    Ok(())
}

impl Shape<3> for TriangleMesh {
    fn bounds(&self) -> (P3, P3) {
        (self.lower, self.upper)
    }
    fn signed_distance(&self, p: P3, within: f64) -> f64 {
        let d = self.distance(p, within);
        if self.contains(p) {
            -d
        } else {
            d
        }
    }
    fn contains(&self, p: P3) -> bool {
        TriangleMesh::contains(self, p)
    }
}
