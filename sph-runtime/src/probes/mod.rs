//! What a run measures besides its VTK output, each a callback that samples every so many
//! seconds of simulated time and writes its table as CSV at the end:
//! - `FieldProbes`: any per-particle fields of a system at points and along lines,
//!   interpolated from the particles by the Shepard-normalised kernel sum;
//! - `SurfaceHeight`: the free surface's height at stations along the horizontal axes,
//!   where the kernel sum of the fluid's volume falls to one half;
//! - `WallForce`: the force a fluid's particles exert on a wall's or a body's, the sum of
//!   their pair terms (`Scene::force_on`);
//! - `PressureSensors`: the pressure on a gauge's face, averaged over points across it.

/// The callback of a sampled table `$t<D>` (its `at: Schedule`, its `sample(scene, t)`
/// and `write()`): a sample at the start, at each of its times and at the end where the
/// end is past the last, and the tables written at the end.
macro_rules! sampled_table {
    ($t:ident) => {
        impl<T: Real, const D: usize, K: Kernel> Callback<T, D, K> for $t<D> {
            fn next_time(&self) -> Option<f64> {
                Some(self.at.next)
            }
            fn step(&mut self, _: &Scene<T, D, K>, _: &RunState) -> Result<()> {
                Ok(())
            }
            fn start_mut(&mut self, scene: &mut Scene<T, D, K>, state: &RunState) -> Result<()> {
                self.at.start(state.t);
                self.sample(scene, state.t)
            }
            fn step_mut(&mut self, scene: &mut Scene<T, D, K>, state: &RunState) -> Result<()> {
                if self.at.due(state.t) {
                    self.sample(scene, state.t)?;
                }
                Ok(())
            }
            fn finish_mut(&mut self, scene: &mut Scene<T, D, K>, state: &RunState) -> Result<()> {
                if self.at.ends_after_last(state.t) {
                    self.sample(scene, state.t)?;
                }
                self.write()
            }
        }
    };
}

mod fields;
mod forces;
mod sensors;
mod surface;

pub use fields::{FieldProbes, Line};
pub use forces::WallForce;
pub use sensors::{PressureSensors, Sensor};
pub use surface::SurfaceHeight;

use crate::callbacks::Schedule;
use crate::error::{input, Result};
use crate::kernel::KernelNumbers;
use crate::neighbors::{CellGrid, NeighborSearch};
use crate::scene::Scene;
use crate::system::FieldData;
use crate::{Kernel, Real, Vector};
use std::path::Path;

/// A system's particles as an interpolation sees them: f(x) = sum_b f_b W(x - x_b) V_b /
/// sum_b W(x - x_b) V_b, with V_b = m_b / rho_b (the Shepard-normalised kernel sum).
pub(crate) struct Sampler<'a, T: Real, const D: usize> {
    grid: CellGrid<T, D>,
    kernel: KernelNumbers,
    volume: Vec<f64>,
    system: &'a dyn crate::scene::DynSystem<T, D>,
    name: &'a str,
}

impl<'a, T: Real, const D: usize> Sampler<'a, T, D> {
    pub fn new<K: Kernel>(scene: &'a Scene<T, D, K>, system: usize) -> Result<Self> {
        let name = scene.name(system);
        let scalar = |field: &str| match scene.field(system, field) {
            Some(FieldData::Scalar(v)) => Ok(v),
            _ => input(format!(
                "a probe interpolates from the mass `m` and density `rho` of its particles, and \
                 system `{name}` has no per-particle `{field}`"
            )),
        };
        let (m, rho) = (scalar("m")?, scalar("rho")?);
        let volume = m.iter().zip(rho).map(|(m, r)| m.f64() / r.f64()).collect();
        let kernel = scene.kernel_of(system);
        let mut grid = CellGrid::new(kernel.radius_in::<T>());
        if let Some(p) = scene.periodic() {
            grid.set_periodic(p.clone());
        }
        grid.update(scene.positions(system));
        Ok(Sampler {
            grid,
            kernel,
            volume,
            system: scene.system(system),
            name,
        })
    }

    /// The field `field`'s index, checked to hold per-particle values.
    pub fn field(&self, field: &str) -> Result<usize> {
        let fields = self.system.fields();
        match fields.iter().position(|f| f.name == field) {
            Some(i) if fields[i].per_particle() && self.system.is_allocated(i) => Ok(i),
            _ => {
                let known: Vec<&str> = (0..fields.len())
                    .filter(|&i| fields[i].per_particle() && self.system.is_allocated(i))
                    .map(|i| fields[i].name)
                    .collect();
                input(format!(
                    "system `{}` has no per-particle field `{field}` in this scene; it has: {}",
                    self.name,
                    known.join(", ")
                ))
            }
        }
    }

    /// The components of `fields` at `at` (each field's reals in turn), and the kernel sum
    /// of the volumes there; NaN for every component where no particle is in reach.
    pub fn at(&self, at: [f64; D], fields: &[usize]) -> (Vec<f64>, f64) {
        let x = Vector::<T, D>::from_fn(|c, _| T::of(at[c]));
        let data: Vec<&[T]> = fields
            .iter()
            .map(|&f| self.system.field_data(f).as_reals())
            .collect();
        let infos = self.system.fields();
        let widths: Vec<usize> = fields
            .iter()
            .map(|&f| infos[f].kind.components(D))
            .collect();
        let mut sums = vec![0.0; widths.iter().sum()];
        let mut weight = 0.0;
        self.grid.for_each_neighbor(&x, |j, _, r2| {
            let w = self.kernel.w(r2.sqrt().f64()) * self.volume[j];
            weight += w;
            let mut k = 0;
            for (d, &n) in data.iter().zip(&widths) {
                for c in 0..n {
                    sums[k] += w * d[j * n + c].f64();
                    k += 1;
                }
            }
        });
        let values = sums
            .iter()
            .map(|s| if weight > 0.0 { s / weight } else { f64::NAN })
            .collect();
        (values, weight)
    }

    /// The kernel sum of the volumes at `at` (about 1 inside the fluid, 1/2 at its surface).
    pub fn kernel_sum(&self, at: [f64; D]) -> f64 {
        self.at(at, &[]).1
    }

    /// The column names of `fields`: `name`, or `name_x`, `name_y`.. per component.
    pub fn columns(&self, fields: &[usize]) -> Vec<String> {
        let axes = ["x", "y", "z"];
        let infos = self.system.fields();
        let mut out = Vec::new();
        for &f in fields {
            let n = infos[f].kind.components(D);
            let name = infos[f].name;
            match n {
                1 => out.push(name.to_string()),
                _ if n == D => out.extend(axes[..D].iter().map(|a| format!("{name}_{a}"))),
                // nalgebra's matrices are stored column after column: real c is row c % D
                // of column c / D.
                _ => out.extend((0..n).map(|c| format!("{name}_{}{}", axes[c % D], axes[c / D]))),
            }
        }
        out
    }
}

/// Writes a CSV table (through a temporary file): its header, then one line per row,
/// each number as `table_number` writes it.
pub fn write_table(path: &Path, header: &[String], rows: &[Vec<f64>]) -> Result<()> {
    let mut text = header.join(",");
    text.push('\n');
    for row in rows {
        let cells: Vec<String> = row.iter().map(|&v| table_number(v)).collect();
        text.push_str(&cells.join(","));
        text.push('\n');
    }
    crate::vtk::write_atomic(path, text.as_bytes())
}

/// A number in a table: the fewest digits that read back to it exactly, positional where
/// that stays short (1e-4 <= |v| < 1e15, and 0) and in exponent form otherwise.
pub fn table_number(v: f64) -> String {
    if v == 0.0 || !v.is_finite() || (1e-4..1e15).contains(&v.abs()) {
        format!("{v}")
    } else {
        format!("{v:e}")
    }
}

/// Writes a table as `<dir>/<file>` where the callback has a folder (`writing_into`).
pub(crate) fn write_into(
    dir: Option<&Path>,
    file: &str,
    header: &[String],
    rows: &[Vec<f64>],
) -> Result<()> {
    match dir {
        Some(dir) => write_table(&dir.join(file), header, rows),
        None => Ok(()),
    }
}

/// The schedule of a table sampled every `every` seconds, the interval checked.
pub(crate) fn schedule(every: f64, what: &str) -> Result<Schedule> {
    if every > 0.0 && every.is_finite() {
        Ok(Schedule::new(every))
    } else {
        input(format!(
            "{what}: the sampling interval must be a positive number of seconds, got {every}"
        ))
    }
}
