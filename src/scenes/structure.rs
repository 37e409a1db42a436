//! Elastic structures (TLSPH): the diagnostics of a solid. Its material, passes and
//! coupling are the method's own (`sph::methods::tlsph::scheme`), re-exported here.

use crate::methods::tlsph::TlsphSolid;
pub use crate::methods::tlsph::{add_solid, couple_to_wcsph, ElasticMaterial, SolidSpec};
use crate::{Real, Vector};

/// The largest non-affine residual of a solid's free particles: for each, the least-squares
/// affine map F of its reference neighbours (within `radius` in X) onto their current
/// places, and sqrt(sum |x_ab - F X_ab|^2 / sum |X_ab|^2). An affine deformation (any
/// stretch or rotation) leaves 0 and a smooth bending O(dp / radius of curvature); the
/// particle-scale zig-zags of hourglass modes show as values that grow. Computed from the
/// positions alone, so it is the same whatever the solid's last evaluation left in `f`.
pub fn non_affine_residual<T: Real, const D: usize>(s: &TlsphSolid<T, D>, radius: f64) -> f64 {
    use crate::neighbors::{CellGrid, NeighborSearch};
    let mut grid = CellGrid::<T, D>::new(T::of(radius));
    grid.update(&s.x0);
    let free = |i: usize| s.free.get(i).is_none_or(|f| *f > T::zero());
    let mut worst = 0.0_f64;
    for (a, xa0) in s.x0.iter().enumerate().filter(|(a, _)| free(*a)) {
        let mut neighbours = Vec::new();
        grid.for_each_neighbor(xa0, |b, _, _| {
            if b != a {
                neighbours.push(b);
            }
        });
        let rel = |b: usize| {
            let big = Vector::<f64, D>::from_fn(|k, _| (s.x0[b][k] - xa0[k]).f64());
            let small = Vector::<f64, D>::from_fn(|k, _| (s.x[b][k] - s.x[a][k]).f64());
            (big, small)
        };
        let (mut xx, mut yx) = (
            crate::Matrix::<f64, D>::zeros(),
            crate::Matrix::<f64, D>::zeros(),
        );
        for &b in &neighbours {
            let (big, small) = rel(b);
            xx += big * big.transpose();
            yx += small * big.transpose();
        }
        let Some(inv) = xx.try_inverse() else {
            continue;
        };
        let f = yx * inv;
        let (mut num, mut den) = (0.0_f64, 0.0_f64);
        for &b in &neighbours {
            let (big, small) = rel(b);
            num += (small - f * big).norm_squared();
            den += big.norm_squared();
        }
        if den > 0.0 {
            worst = worst.max((num / den).sqrt());
        }
    }
    worst
}
