//! Initial particle arrangements. Errors name the bad value and what would be valid.

use crate::error::{input, Result};
use crate::{Real, Vector};

/// A rectangular tank in 2D: a fluid block of `fluid_size` in the lower-left corner of a
/// tank of inner size `tank_size`, walls of `layers` particle layers on the floor and both
/// sides (open at the top). Particles sit on a lattice of spacing `spacing`, half a spacing
/// away from the inner walls, as in TrixiParticles' `RectangularTank`.
pub struct RectangularTank<T: Real> {
    pub fluid: Vec<Vector<T, 2>>,
    pub wall: Vec<Vector<T, 2>>,
    pub spacing: f64,
    pub fluid_size: [f64; 2],
    pub tank_size: [f64; 2],
}

impl<T: Real> RectangularTank<T> {
    pub fn new(
        spacing: f64,
        fluid_size: [f64; 2],
        tank_size: [f64; 2],
        layers: usize,
    ) -> Result<Self> {
        if !(spacing > 0.0 && spacing.is_finite()) {
            return input(format!(
                "the particle spacing must be positive, got {spacing}"
            ));
        }
        for (name, size) in [("fluid", fluid_size), ("tank", tank_size)] {
            if !(size[0] > 0.0 && size[1] > 0.0 && size.iter().all(|v| v.is_finite())) {
                return input(format!(
                    "the {name} size must be positive in both directions, got {size:?}"
                ));
            }
        }
        if fluid_size[0] > tank_size[0] * (1.0 + 1e-9)
            || fluid_size[1] > tank_size[1] * (1.0 + 1e-9)
        {
            return input(format!(
                "the fluid ({} x {} m) does not fit in the tank ({} x {} m): make the tank larger or the fluid smaller",
                fluid_size[0], fluid_size[1], tank_size[0], tank_size[1]
            ));
        }
        if layers == 0 {
            return input("a tank needs at least one wall layer");
        }
        let count = |len: f64| (len / spacing + 1e-9).round() as i64;
        let (nx, ny) = (count(fluid_size[0]), count(fluid_size[1]));
        if nx < 1 || ny < 1 {
            return input(format!(
                "the spacing {spacing} m is larger than the fluid ({} x {} m): choose a smaller spacing",
                fluid_size[0], fluid_size[1]
            ));
        }
        if nx * ny > 200_000_000 {
            return input(format!(
                "{} fluid particles is more than this machine can hold; choose a larger spacing",
                nx * ny
            ));
        }
        let at = |i: i64, j: i64| {
            Vector::<T, 2>::new(
                T::of((i as f64 + 0.5) * spacing),
                T::of((j as f64 + 0.5) * spacing),
            )
        };
        let mut fluid = Vec::with_capacity((nx * ny) as usize);
        for j in 0..ny {
            for i in 0..nx {
                fluid.push(at(i, j));
            }
        }
        let (tx, ty) = (count(tank_size[0]), count(tank_size[1]));
        let l = layers as i64;
        let mut wall = Vec::new();
        for j in -l..ty {
            for i in -l..tx + l {
                if j < 0 || i < 0 || i >= tx {
                    wall.push(at(i, j));
                }
            }
        }
        Ok(RectangularTank {
            fluid,
            wall,
            spacing,
            fluid_size,
            tank_size,
        })
    }
}

impl<T: Real> RectangularTank<T> {
    /// A single layer of wall particles on the tank's inner faces (floor, both sides, up
    /// to the tank's height), `spacing_ratio` of them per fluid spacing: the walls of
    /// repulsive boundary particles, which stand on the faces instead of behind them.
    pub fn outline(&self, spacing_ratio: f64) -> Result<Vec<Vector<T, 2>>> {
        check_wall_spacing_ratio(spacing_ratio)?;
        let [w, h] = self.tank_size;
        box_faces(w, h, self.spacing / spacing_ratio)
    }
}

/// A repulsive wall's spacing ratio (fluid spacing / wall spacing): at least 1, so that
/// the wall is at least as dense as the fluid and no particle slips between two of its
/// particles.
pub fn check_wall_spacing_ratio(spacing_ratio: f64) -> Result<()> {
    if !(spacing_ratio >= 1.0 && spacing_ratio.is_finite()) {
        return input(format!(
            "the wall spacing ratio (fluid spacing / wall spacing) must be at least 1, got {spacing_ratio}"
        ));
    }
    Ok(())
}

/// Points on the floor and the side faces of an open box [0, width]^(D-1) x [0, height]
/// (the last axis up), evenly about `step` apart along each axis, none twice: a single
/// layer of repulsive wall particles on a tank's inner faces.
pub fn box_faces<T: Real, const D: usize>(
    width: f64,
    height: f64,
    step: f64,
) -> Result<Vec<Vector<T, D>>> {
    check_spacing(step)?;
    for (name, len) in [("width", width), ("height", height)] {
        if !(len > 0.0 && len.is_finite()) {
            return input(format!("the box's {name} must be positive, got {len}"));
        }
    }
    let up = D - 1;
    let segments = |len: f64| (len / step).round().max(1.0) as usize;
    let (nw, nh) = (segments(width), segments(height));
    let mut counts = [nw + 1; D];
    counts[up] = nh + 1;
    let total: usize = counts.iter().product();
    if total > 200_000_000 {
        return input(format!(
            "{total} wall points is more than this machine can hold; choose a larger spacing"
        ));
    }
    let mut x = Vec::new();
    let mut index = [0usize; D];
    for flat in 0..total {
        let mut rest = flat;
        for k in 0..D {
            index[k] = rest % counts[k];
            rest /= counts[k];
        }
        // On the floor, or on a side (the top stays open).
        let on_face = index[up] == 0 || (0..up).any(|k| index[k] == 0 || index[k] == nw);
        if on_face {
            x.push(Vector::<T, D>::from_fn(|k, _| {
                let (n, len) = if k == up { (nh, height) } else { (nw, width) };
                T::of(len * index[k] as f64 / n as f64)
            }));
        }
    }
    Ok(x)
}

fn check_spacing(spacing: f64) -> Result<()> {
    if !(spacing > 0.0 && spacing.is_finite()) {
        return input(format!(
            "the particle spacing must be positive, got {spacing}"
        ));
    }
    Ok(())
}

/// Lattice points `origin + spacing * (i, j, ...)` for `counts` points per axis: a solid's
/// particles, with the outer ones on its surface (as TrixiParticles' `tlsph = true`).
pub fn lattice<T: Real, const D: usize>(
    spacing: f64,
    origin: [f64; D],
    counts: [usize; D],
) -> Result<Vec<Vector<T, D>>> {
    check_spacing(spacing)?;
    let total: usize = counts.iter().product();
    if total > 200_000_000 {
        return input(format!(
            "{total} particles is more than this machine can hold; choose a larger spacing"
        ));
    }
    let mut out = Vec::with_capacity(total);
    for flat in 0..total {
        let mut rest = flat;
        let mut x = Vector::<T, D>::zeros();
        for k in 0..D {
            x[k] = T::of(origin[k] + (rest % counts[k]) as f64 * spacing);
            rest /= counts[k];
        }
        out.push(x);
    }
    Ok(out)
}

/// A disc (2D) or ball (3D) on the lattice of `spacing` through `center`: the lattice
/// points within `radius`, or only those within `shell` of the surface for a hollow one.
pub fn sphere<T: Real, const D: usize>(
    spacing: f64,
    center: [f64; D],
    radius: f64,
    shell: Option<f64>,
) -> Result<Vec<Vector<T, D>>> {
    check_spacing(spacing)?;
    if !(radius > 0.0 && radius.is_finite()) {
        return input(format!("the sphere radius must be positive, got {radius}"));
    }
    if let Some(s) = shell {
        if !(s > 0.0 && s.is_finite()) {
            return input(format!(
                "the shell thickness of a hollow sphere must be positive, got {s}"
            ));
        }
    }
    let n = (radius / spacing).floor() as i64;
    let side = (2 * n + 1) as usize;
    let inner = shell.map_or(-1.0, |s| radius - s);
    let tol = 1e-9 * spacing;
    let mut out = Vec::new();
    for offset in lattice::<f64, D>(1.0, [-(n as f64); D], [side; D])? {
        let d = offset * spacing;
        let r = d.norm();
        if r <= radius + tol && r > inner + tol {
            out.push(Vector::<T, D>::from_fn(|k, _| T::of(center[k] + d[k])));
        }
    }
    if out.is_empty() {
        return input(format!(
            "a sphere of radius {radius} holds no particle at spacing {spacing}: choose a smaller spacing"
        ));
    }
    Ok(out)
}

/// A small deterministic generator (xorshift64*), for reproducible random set-ups (grain
/// sizes, jitter) and tests, without a dependency.
pub struct Random(u64);

impl Random {
    pub fn new(seed: u64) -> Self {
        Random(seed.wrapping_mul(0x9E37_79B9_7F4A_7C15) | 1)
    }
    /// Uniform in [0, 1).
    pub fn uniform(&mut self) -> f64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        (self.0.wrapping_mul(0x2545_F491_4F6C_DD1D) >> 11) as f64 / (1u64 << 53) as f64
    }
    /// A permutation of 0..n (Fisher-Yates): particles in another order of creation.
    pub fn permutation(&mut self, n: usize) -> Vec<u32> {
        let mut order: Vec<u32> = (0..n as u32).collect();
        for i in (1..n).rev() {
            let j = ((self.uniform() * (i + 1) as f64) as usize).min(i);
            order.swap(i, j);
        }
        order
    }
}
