//! Granular matter (DEM): the walls' geometry and the measures of a pile (energy, overlap,
//! slope). The grains' material, passes and step are the method's own
//! (`sph::methods::dem::scheme`), re-exported here.

use crate::methods::dem::*;
pub use crate::methods::dem::{
    add_dem_terms, add_grains, grain_mass, set_friction_rate, smoothing_length_for, step_size,
    ContactKind, ContactLaw, DemTerms, FrictionModel, GrainMaterial,
};
use crate::neighbors::{CellGrid, NeighborSearch};
use crate::{input, Handle, Kernel, Real, Result, Scene, Vector};

/// Adds flat walls on faces of the box `lo`..`hi`, each `(axis, upper)` (`upper` false: the
/// face at `lo[axis]`), facing inwards, tiled with tiles of side about `tile`.
pub fn add_walls<T: Real, const D: usize, K: Kernel>(
    scene: &mut Scene<T, D, K>,
    name: &str,
    lo: [f64; D],
    hi: [f64; D],
    faces: &[(usize, bool)],
    tile: f64,
    largest_grain: f64,
) -> Result<Handle<DemWall<T, D>>> {
    if !(tile > 0.0 && tile.is_finite()) || (0..D).any(|k| hi[k] <= lo[k] || hi[k].is_nan()) {
        return input(format!(
            "walls need a positive tile size and a box with hi > lo, got tile {tile}, {lo:?} to {hi:?}"
        ));
    }
    // A grain touching a tile is within sqrt(R^2 + (D - 1) (tile / 2)^2) of its centre.
    let reach = scene.kernel().radius.f64();
    let half = 0.5 * tile;
    let need = (largest_grain.powi(2) + (D - 1) as f64 * half * half).sqrt();
    if need > reach {
        return input(format!(
            "wall tiles of side {tile} m are too large for the neighbour search ({reach} m): \
             use tiles of side at most {} m",
            2.0 * ((reach * reach - largest_grain.powi(2)).max(0.0) / (D - 1).max(1) as f64).sqrt()
        ));
    }
    let (mut x, mut normal, mut t1, mut t2, mut id) = (vec![], vec![], vec![], vec![], vec![]);
    let unit = |k: usize| Vector::<T, D>::from_fn(|i, _| if i == k { T::one() } else { T::zero() });
    for (face, &(axis, upper)) in faces.iter().enumerate() {
        if axis >= D {
            return input(format!("a wall face on axis {axis} in {D} dimensions"));
        }
        let others: Vec<usize> = (0..D).filter(|&k| k != axis).collect();
        let counts: Vec<usize> = others
            .iter()
            .map(|&k| ((hi[k] - lo[k]) / tile).ceil().max(1.0) as usize)
            .collect();
        let total: usize = counts.iter().product();
        for index in 0..total {
            let mut c = [0.0; D];
            c[axis] = if upper { hi[axis] } else { lo[axis] };
            let mut rest = index;
            for (o, &k) in others.iter().enumerate() {
                let i = rest % counts[o];
                rest /= counts[o];
                c[k] = lo[k] + (i as f64 + 0.5) * tile;
            }
            x.push(Vector::<T, D>::from_fn(|k, _| T::of(c[k])));
            let sign = if upper { -T::one() } else { T::one() };
            normal.push(unit(axis) * sign);
            t1.push(others.first().map_or(Vector::zeros(), |&k| unit(k)));
            t2.push(others.get(1).map_or(Vector::zeros(), |&k| unit(k)));
            id.push(T::of(face as f64));
        }
    }
    let mut w = DemWall::<T, D>::new(x);
    w.normal = normal;
    w.t1 = t1;
    w.t2 = t2;
    w.half = T::of(half);
    w.id = id;
    Ok(scene.add(name, w))
}

/// Kinetic energy of translation and rotation (1/2 I |omega|^2 = 1/4 I |W|^2).
pub fn kinetic_energy<T: Real, const D: usize>(g: &DemParticles<T, D>) -> f64 {
    let spin = |i: usize| {
        g.spin
            .get(i)
            .map_or(0.0, |w| w.map(|v| v.f64()).norm_squared())
    };
    (0..g.x.len())
        .map(|i| {
            0.5 * g.m[i].f64() * g.v[i].map(|v| v.f64()).norm_squared()
                + 0.25 * g.inertia[i].f64() * spin(i)
        })
        .sum()
}

/// The grains' mean and largest speed (m/s): how fast a settled heap still creeps.
pub fn grain_speeds<T: Real, const D: usize>(g: &DemParticles<T, D>) -> (f64, f64) {
    let speeds: Vec<f64> = g.v.iter().map(|v| v.map(|c| c.f64()).norm()).collect();
    let mean = speeds.iter().sum::<f64>() / speeds.len().max(1) as f64;
    (mean, speeds.iter().copied().fold(0.0, f64::max))
}

/// Potential energy in the grains' body force, - sum m g . x.
pub fn potential_energy<T: Real, const D: usize>(g: &DemParticles<T, D>) -> f64 {
    let gv = g.g.map(|v| v.f64());
    (0..g.x.len())
        .map(|i| -g.m[i].f64() * gv.dot(&g.x[i].map(|v| v.f64())))
        .sum()
}

/// The overlaps of a pile: (grain a, grain b or `None` for a wall, overlap), each
/// grain-grain contact once.
pub fn contacts<T: Real, const D: usize>(
    g: &DemParticles<T, D>,
    walls: Option<&DemWall<T, D>>,
) -> Vec<(usize, Option<usize>, f64)> {
    let largest = g.radius.iter().map(|r| r.f64()).fold(0.0, f64::max);
    let mut out = Vec::new();
    let mut grid = CellGrid::new(T::of(2.0 * largest * 1.01));
    grid.update(&g.x);
    for (i, xi) in g.x.iter().enumerate() {
        grid.for_each_neighbor(xi, |j, _, r2| {
            if j > i {
                let overlap = (g.radius[i] + g.radius[j]).f64() - r2.f64().sqrt();
                if overlap > 0.0 {
                    out.push((i, Some(j), overlap));
                }
            }
        });
    }
    if let Some(w) = walls {
        for (i, xi) in g.x.iter().enumerate() {
            for t in 0..w.x.len() {
                let overlap = tile_overlap::<T, D>(
                    *xi - w.x[t],
                    w.normal[t],
                    w.t1[t],
                    w.t2[t],
                    w.half,
                    g.radius[i],
                )
                .f64();
                if overlap > 0.0 {
                    out.push((i, None, overlap));
                }
            }
        }
    }
    out
}

/// The elastic energy stored in the contacts of the linear law, sum k delta^2 / 2.
pub fn elastic_energy<T: Real, const D: usize>(
    g: &DemParticles<T, D>,
    walls: Option<&DemWall<T, D>>,
) -> f64 {
    let k = g.stiffness.f64();
    contacts(g, walls).iter().map(|c| 0.5 * k * c.2 * c.2).sum()
}

/// The largest overlap over the smaller radius of the contact.
pub fn largest_overlap_fraction<T: Real, const D: usize>(
    g: &DemParticles<T, D>,
    walls: Option<&DemWall<T, D>>,
) -> f64 {
    contacts(g, walls)
        .iter()
        .map(|&(i, j, d)| {
            let r = j.map_or(g.radius[i], |j| g.radius[j].min(g.radius[i]));
            d / r.f64()
        })
        .fold(0.0, f64::max)
}
