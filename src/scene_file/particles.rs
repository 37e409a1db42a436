//! The particles of a part of a scene file (a fluid, a structure, grains): a shape's
//! lattice points, or a particle file's points and fields.

use super::shapes::ShapeSpec;
use super::SceneSource;
use crate::geometry::{fill, Lattice, ParticleSet};
use crate::{Real, Result, Vector};
use std::path::PathBuf;

/// A part's particles: their positions, the file they came from (with its fields) where
/// they came from one, their box (a file's points grown by half a spacing) and what they
/// are, in words.
pub struct Sampled<T: Real, const D: usize> {
    pub x: Vec<Vector<T, D>>,
    pub set: Option<ParticleSet<D>>,
    pub lower: [f64; D],
    pub upper: [f64; D],
    pub what: String,
}

impl<T: Real, const D: usize> Sampled<T, D> {
    /// The particle file's vector field `name` (velocities `v`), where the particles came
    /// from a file that has it; a field of another size is an error.
    pub fn vector(&self, name: &str) -> Result<Option<Vec<Vector<T, D>>>> {
        self.file_with(name).map(|set| set.vector(name)).transpose()
    }
    /// As `vector`, for a scalar field (pressures `p`).
    pub fn scalar(&self, name: &str) -> Result<Option<Vec<f64>>> {
        self.file_with(name).map(|set| set.scalar(name)).transpose()
    }
    /// The particle file, where the particles came from one with a field `name`.
    fn file_with(&self, name: &str) -> Option<&ParticleSet<D>> {
        let set = self.set.as_ref();
        set.filter(|set| set.fields.iter().any(|f| f.name == name))
    }
}

/// The particles of `geometry` (filled on the lattice) or `particles` (a file relative to
/// the scene file); `at` is the part's key, for errors. The file's checks made sure one
/// of the two is given.
pub fn sample<T: Real, const D: usize>(
    source: &SceneSource,
    lattice: Lattice<D>,
    geometry: &Option<ShapeSpec>,
    particles: &Option<PathBuf>,
    at: &str,
) -> Result<Sampled<T, D>> {
    match (geometry, particles) {
        (Some(g), _) => {
            let key = format!("{at}.geometry");
            let shape = g.shape::<D>(&source.dir, &key)?;
            let x: Vec<Vector<T, D>> = fill(shape.as_ref(), lattice).map_err(|e| keyed(&key, e))?;
            let (lower, upper) = shape.bounds();
            let what = format!("{} particles filling the {}", x.len(), g.describe());
            Ok(Sampled {
                x,
                set: None,
                lower,
                upper,
                what,
            })
        }
        (None, Some(file)) => {
            let set = ParticleSet::<D>::read(source.dir.join(file))?;
            let half = 0.5 * lattice.spacing;
            let mut lower = [f64::INFINITY; D];
            let mut upper = [f64::NEG_INFINITY; D];
            for p in &set.positions {
                for k in 0..D {
                    lower[k] = lower[k].min(p[k] - half);
                    upper[k] = upper[k].max(p[k] + half);
                }
            }
            let what = format!("{} particles from {}", set.len(), set.source);
            Ok(Sampled {
                x: set.positions(),
                set: Some(set),
                lower,
                upper,
                what,
            })
        }
        (None, None) => crate::input(format!(
            "[{at}] needs `geometry` (a shape to fill) or `particles` (a particle file)"
        )),
    }
}

/// `what` and the fields of `given` that are there (`(name, there)`): "2500 particles
/// from f.csv, with their `v` and `p`", for `sph check`.
pub fn with_fields(what: &str, given: &[(&str, bool)]) -> String {
    let there: Vec<String> = given
        .iter()
        .filter(|(_, there)| *there)
        .map(|(name, _)| format!("`{name}`"))
        .collect();
    match there.is_empty() {
        true => what.to_string(),
        false => format!("{what}, with their {}", there.join(" and ")),
    }
}

/// A particle file's pressures `p` (of the part `at`) are finite and above `floor`, the
/// pressure at which the equation of state gives no density.
pub fn check_pressures(p: &[f64], floor: f64, at: &str) -> Result<()> {
    match p
        .iter()
        .enumerate()
        .find(|(_, p)| !(p.is_finite() && **p > floor))
    {
        Some((i, p)) => crate::input(format!(
            "`{at}`: particle {i}'s pressure {p} Pa is not above {floor:.4e} Pa, where the \
             equation of state gives the fluid no density (raise c0, or the pressure)"
        )),
        None => Ok(()),
    }
}

/// An input error prefixed with the key it is about.
pub fn keyed(at: &str, e: crate::Error) -> crate::Error {
    match e {
        crate::Error::Input(m) => crate::Error::Input(format!("`{at}`: {m}")),
        e => e,
    }
}
