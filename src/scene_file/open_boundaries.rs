//! `[[open_boundaries]]`: the inflow, outflow and bidirectional zones of a `[flow]` (the
//! open channels', the vortex street's). Each is a face, the normal pointing from it into
//! the fluid, layers of zone particles behind it, and the velocity and pressure it
//! prescribes, as `scenes::open_flow` builds them.

use super::particles::keyed;
use crate::geometry::{fill, Lattice, Shape};
use crate::methods::open_boundary::BoundaryModel;
use crate::open_boundary::{BoundaryZone, ZoneKind};
use crate::scenes::open_flow::{OpenZone, VelocityProfile};
use crate::{input, Real, Result};
use serde::Deserialize;
use std::sync::Arc;

/// `[[open_boundaries]]`'s keys.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct OpenBoundarySection {
    /// inflow, outflow or bidirectional.
    pub kind: Kind,
    /// The zone system's name [default: its kind].
    pub name: Option<String>,
    /// The face's corners: its two ends in 2D; in 3D three corners of a rectangle, the
    /// second and the third each beside the first.
    pub face: Vec<Vec<f64>>,
    /// The normal pointing from the face into the fluid.
    pub inward: Vec<f64>,
    /// Layers of zone particles behind the face [default: a kernel support's, plus one].
    pub layers: Option<usize>,
    /// The velocity the zone prescribes, in m/s, and its particles start at (with
    /// `profile = "parabolic"`, the velocity at the face's middle).
    pub velocity: Vec<f64>,
    /// uniform, or parabolic (2D: zero at the face's ends) [default: uniform].
    #[serde(default)]
    pub profile: Profile,
    /// The pressure the zone prescribes, in Pa, and its particles start at [default: 0].
    #[serde(default)]
    pub pressure: f64,
    /// The zone takes its velocity from the fluid instead of prescribing it [default: true
    /// for an outflow or a bidirectional zone].
    pub free_velocity: Option<bool>,
    /// The zone takes its pressure and density from the fluid instead of prescribing them
    /// [default: true for an inflow under mirroring].
    pub free_pressure: Option<bool>,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Kind {
    Inflow,
    Outflow,
    Bidirectional,
}

#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Profile {
    #[default]
    Uniform,
    Parabolic,
}

impl Kind {
    fn zone(self) -> ZoneKind {
        match self {
            Kind::Inflow => ZoneKind::Inflow,
            Kind::Outflow => ZoneKind::Outflow,
            Kind::Bidirectional => ZoneKind::Bidirectional,
        }
    }
    fn name(self) -> &'static str {
        match self {
            Kind::Inflow => "inflow",
            Kind::Outflow => "outflow",
            Kind::Bidirectional => "bidirectional",
        }
    }
}

impl OpenBoundarySection {
    /// The zone system's name.
    pub fn system_name(&self) -> String {
        self.name.clone().unwrap_or_else(|| self.kind.name().into())
    }

    /// The checks serde cannot make (`BoundaryZone::new` makes the face's own when built);
    /// `i` is the section's index.
    pub fn check(&self, dimension: usize, i: usize) -> Result<()> {
        let at = |key: &str| format!("`open_boundaries.{i}.{key}`");
        let finite = |v: &[f64]| v.len() == dimension && v.iter().all(|c| c.is_finite());
        if self.face.len() != dimension || !self.face.iter().all(|p| finite(p)) {
            return input(format!(
                "{} must be {dimension} corners of {dimension} finite coordinates each (the \
                 face's ends in 2D; in 3D a rectangle's corner and its two neighbours), got {:?}",
                at("face"),
                self.face
            ));
        }
        for (key, v) in [("inward", &self.inward), ("velocity", &self.velocity)] {
            if !finite(v) {
                return input(format!(
                    "{} must be {dimension} finite components, got {v:?}",
                    at(key)
                ));
            }
        }
        if !self.pressure.is_finite() {
            return input(format!(
                "{} must be finite, got {}",
                at("pressure"),
                self.pressure
            ));
        }
        if self.layers == Some(0) {
            return input(format!("{} must be at least 1", at("layers")));
        }
        if self.profile == Profile::Parabolic && dimension != 2 {
            return input(format!(
                "{}: the parabolic profile is 2D's (zero at the face's two ends); give a 3D \
                 face `profile = \"uniform\"`",
                at("profile")
            ));
        }
        if dimension == 3 {
            let edge = |k: usize| -> Vec<f64> {
                (0..3).map(|c| self.face[k][c] - self.face[0][c]).collect()
            };
            let (a, b) = (edge(1), edge(2));
            let dot: f64 = (0..3).map(|c| a[c] * b[c]).sum();
            let (la, lb) = (
                a.iter().map(|c| c * c).sum::<f64>(),
                b.iter().map(|c| c * c).sum::<f64>(),
            );
            if dot.abs() > 1e-9 * (la * lb).sqrt() {
                return input(format!(
                    "{}: the second and the third corner must each be beside the first, the \
                     edges to them perpendicular (a rectangle)",
                    at("face")
                ));
            }
        }
        Ok(())
    }

    /// The zone and its particles (the lattice points behind the face, `layers` deep,
    /// `default_layers` where the file gives none), and its layers.
    pub fn zone<T: Real, const D: usize>(
        &self,
        i: usize,
        lattice: Lattice<D>,
        default_layers: usize,
        model: BoundaryModel,
    ) -> Result<(OpenZone<T, D>, usize)> {
        let key = format!("open_boundaries.{i}");
        let layers = self.layers.unwrap_or(default_layers);
        let depth = layers as f64 * lattice.spacing;
        let face: [[f64; D]; D] = std::array::from_fn(|c| std::array::from_fn(|k| self.face[c][k]));
        let inward = std::array::from_fn(|k| self.inward[k]);
        let zone =
            BoundaryZone::new(self.kind.zone(), face, inward, depth).map_err(|e| keyed(&key, e))?;
        let x = fill(&ZoneShape(zone.clone()), lattice).map_err(|e| keyed(&key, e))?;
        let u: [f64; D] = std::array::from_fn(|k| self.velocity[k]);
        let velocity: VelocityProfile<D> = match self.profile {
            Profile::Uniform => Arc::new(move |_: &[f64; D]| u),
            Profile::Parabolic => {
                // Across the face from its first end: 4 s (L - s) / L^2, 1 at the middle.
                let (a, b) = (face[0], face[1]);
                let length = (0..D).map(|k| (b[k] - a[k]).powi(2)).sum::<f64>().sqrt();
                let along: [f64; D] = std::array::from_fn(|k| (b[k] - a[k]) / length);
                Arc::new(move |x: &[f64; D]| {
                    let s: f64 = (0..D).map(|k| (x[k] - a[k]) * along[k]).sum();
                    std::array::from_fn(|k| 4.0 * u[k] * s * (length - s) / (length * length))
                })
            }
        };
        let zone = OpenZone {
            name: self.system_name(),
            zone,
            x,
            velocity,
            pressure: self.pressure,
            free_velocity: self.free_velocity.unwrap_or(self.kind != Kind::Inflow),
            free_pressure: self
                .free_pressure
                .unwrap_or(self.kind == Kind::Inflow && model != BoundaryModel::Characteristics),
        };
        Ok((zone, layers))
    }

    /// What the zone `z` (built from this section, `layers` deep) is, for `sph check`.
    pub fn describe<T: Real, const D: usize>(&self, z: &OpenZone<T, D>, layers: usize) -> String {
        let what = |free: bool, what: &str| match free {
            true => format!("its {what} from the fluid"),
            false => format!("its {what} prescribed"),
        };
        format!(
            "{} `{}`: {} particles, {layers} layers behind the face {:?} (inward {:?}); velocity \
             {:?} m/s{}, pressure {} Pa; {}, {}",
            self.kind.name(),
            z.name,
            z.x.len(),
            self.face,
            self.inward,
            self.velocity,
            match self.profile {
                Profile::Uniform => "",
                Profile::Parabolic => " at the middle of a parabola",
            },
            self.pressure,
            what(z.free_velocity, "velocity"),
            what(z.free_pressure, "pressure and density"),
        )
    }
}

/// A zone as a shape to fill: the box behind its face, `depth` deep.
struct ZoneShape<const D: usize>(BoundaryZone<D>);

impl<const D: usize> ZoneShape<D> {
    /// The corners of the box: the face's (its origin and the edges' sums) and the same
    /// moved back by the depth.
    fn corners(&self) -> Vec<[f64; D]> {
        let z = &self.0;
        let mut face = vec![z.origin];
        for e in &z.edges {
            let moved: Vec<[f64; D]> = face
                .iter()
                .map(|p| std::array::from_fn(|k| p[k] + e[k]))
                .collect();
            face.extend(moved);
        }
        let back: Vec<[f64; D]> = face
            .iter()
            .map(|p| std::array::from_fn(|k| p[k] - z.depth * z.normal[k]))
            .collect();
        face.extend(back);
        face
    }
}

impl<const D: usize> Shape<D> for ZoneShape<D> {
    fn bounds(&self) -> ([f64; D], [f64; D]) {
        let c = self.corners();
        (
            std::array::from_fn(|k| c.iter().map(|p| p[k]).fold(f64::INFINITY, f64::min)),
            std::array::from_fn(|k| c.iter().map(|p| p[k]).fold(f64::NEG_INFINITY, f64::max)),
        )
    }
    /// The box's signed distance in its own frame (its edges perpendicular, as the file's
    /// check makes them).
    fn signed_distance(&self, p: [f64; D], within: f64) -> f64 {
        let z = &self.0;
        let r: [f64; D] = std::array::from_fn(|k| p[k] - z.origin[k]);
        let dot = |a: &[f64; D], b: &[f64; D]| (0..D).map(|k| a[k] * b[k]).sum::<f64>();
        // Per axis of the box: how far outside its slab (negative inside).
        let mut outside: Vec<f64> = z
            .edges
            .iter()
            .map(|e| {
                let l = dot(e, e).sqrt();
                let s = dot(&r, e) / l;
                (-s).max(s - l)
            })
            .collect();
        let d = z.distance(&p);
        outside.push(d.max(-z.depth - d));
        let out = outside
            .iter()
            .map(|q| q.max(0.0).powi(2))
            .sum::<f64>()
            .sqrt();
        let inside = outside
            .iter()
            .copied()
            .fold(f64::NEG_INFINITY, f64::max)
            .min(0.0);
        (out + inside).clamp(-within, within)
    }
    /// The zone's own test, as the run makes it.
    fn contains(&self, p: [f64; D]) -> bool {
        self.0.contains(&p)
    }
}
