//! Open boundaries, the runtime's half: boundary zones and the particles that cross them.
//! A zone is a face (a segment in 2D, a parallelogram in 3D), its inward normal and a
//! depth; its particles form a system of their own, of the fluid's type. At every step
//! boundary, in storage order (so the same for any thread count):
//!
//! - a zone particle that crossed the face into the domain is copied into the fluid; an
//!   inflow or a bidirectional zone keeps it, moved back by the depth (the zone refills its
//!   last layer), an outflow lets it go;
//! - a fluid particle that crossed the face into the zone leaves the fluid: into an outflow
//!   or a bidirectional zone as a zone particle; into an inflow, it is removed;
//! - a zone particle that left through the outer face (depth behind the face) is removed.
//!
//! The references of the zone's boundary model (velocity, pressure, density) are fields of
//! the zone's particles, set here from functions of position and time. What the zone
//! particles' state is, from the fluid and the references, is the boundary model's: DSL
//! passes in `methods` (`sph::methods::open_boundary`).

use crate::error::{input, Result};
use crate::scene::population::set_particle;
use crate::scene::Scene;
use crate::storage::NEW;
use crate::{Kernel, Real, Vector};

/// What a zone does with the particles that cross it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ZoneKind {
    Inflow,
    Outflow,
    /// Either way, particle by particle (as TrixiParticles' `BidirectionalFlow`): what
    /// crosses into the domain is refilled, what comes from it joins the zone.
    Bidirectional,
}

impl ZoneKind {
    /// A zone particle that crossed into the domain stays in the zone, a depth back.
    fn refills(self) -> bool {
        self != ZoneKind::Outflow
    }
    /// A fluid particle that crossed into the zone becomes a zone particle (else it is
    /// removed).
    fn takes_fluid(self) -> bool {
        self != ZoneKind::Inflow
    }
}

/// A function of a zone particle's position and the time.
pub type Of<const D: usize, V> = Box<dyn Fn(&[f64; D], f64) -> V + Send + Sync>;

/// A reference of the boundary model, written into a field of every zone particle at each
/// step boundary: a function of the particle's position and the time.
pub enum Reference<const D: usize> {
    Scalar(&'static str, Of<D, f64>),
    Vector(&'static str, Of<D, [f64; D]>),
}

/// The geometry of a zone: its face, through `origin` and spanned by `edges` (D - 1 of
/// them), its unit normal pointing into the fluid's domain, and its depth behind the face.
#[derive(Clone, Debug)]
pub struct BoundaryZone<const D: usize> {
    pub kind: ZoneKind,
    pub origin: [f64; D],
    pub edges: Vec<[f64; D]>,
    pub normal: [f64; D],
    pub depth: f64,
}

fn dot<const D: usize>(a: &[f64; D], b: &[f64; D]) -> f64 {
    (0..D).map(|k| a[k] * b[k]).sum()
}

impl<const D: usize> BoundaryZone<D> {
    /// A zone behind the face `face` (D corners: in 2D the segment's two ends, in 3D three
    /// corners of a parallelogram, the first between the other two), its normal pointing
    /// into the domain (`inward`, normalised here; it must be normal to the face), `depth`
    /// deep (a few particle layers: at least the kernel's support).
    pub fn new(kind: ZoneKind, face: [[f64; D]; D], inward: [f64; D], depth: f64) -> Result<Self> {
        let origin = face[0];
        let edges: Vec<[f64; D]> = face[1..]
            .iter()
            .map(|p| std::array::from_fn(|k| p[k] - origin[k]))
            .collect();
        let norm = dot(&inward, &inward).sqrt();
        if !(norm > 0.0 && norm.is_finite()) {
            return input(format!(
                "a boundary zone's inward normal must be a non-zero vector, got {inward:?}"
            ));
        }
        let normal = inward.map(|c| c / norm);
        for e in &edges {
            let length = dot(e, e).sqrt();
            if length == 0.0 || length.is_nan() {
                return input(format!(
                    "a boundary zone's face {face:?} has corners that coincide: give distinct corners"
                ));
            }
            if dot(e, &normal).abs() > 1e-6 * length {
                return input(format!(
                    "a boundary zone's inward normal {inward:?} is not normal to its face {face:?}"
                ));
            }
        }
        if !(depth > 0.0 && depth.is_finite()) {
            return input(format!(
                "a boundary zone's depth must be positive, got {depth}"
            ));
        }
        Ok(BoundaryZone {
            kind,
            origin,
            edges,
            normal,
            depth,
        })
    }

    /// The signed distance of `x` from the face along the inward normal (negative behind it,
    /// in the zone).
    pub fn distance(&self, x: &[f64; D]) -> f64 {
        let r: [f64; D] = std::array::from_fn(|k| x[k] - self.origin[k]);
        dot(&r, &self.normal)
    }

    /// Whether `x` lies within the face's extent (its projection on the face's plane falls
    /// on the face).
    pub fn beside_face(&self, x: &[f64; D]) -> bool {
        let r: [f64; D] = std::array::from_fn(|k| x[k] - self.origin[k]);
        self.edges.iter().all(|e| {
            let s = dot(&r, e) / dot(e, e);
            (0.0..=1.0).contains(&s)
        })
    }

    /// Whether `x` is inside the zone: beside the face and behind it, within the depth.
    pub fn contains(&self, x: &[f64; D]) -> bool {
        let d = self.distance(x);
        d < 0.0 && d >= -self.depth && self.beside_face(x)
    }
}

/// A zone of a scene: its geometry, the zone's system and the fluid's, the references,
/// and the particles and mass that crossed it so far.
pub struct OpenBoundary<const D: usize> {
    pub zone: BoundaryZone<D>,
    pub zone_system: usize,
    pub fluid: usize,
    pub references: Vec<Reference<D>>,
    /// The field whose sums are the mass that crossed (`m`).
    pub mass_field: &'static str,
    pub flux: Flux,
}

/// What crossed a zone's face so far: particles and mass into the domain (inflow zone
/// particles turned fluid), out of it (fluid turned zone particles, or fluid flowing back
/// into an inflow zone), and zone particles removed at the outer face.
#[derive(Clone, Copy, Debug, Default)]
pub struct Flux {
    pub particles_in: u64,
    pub mass_in: f64,
    pub particles_out: u64,
    pub mass_out: f64,
    pub removed: u64,
}

fn position<T: Real, const D: usize>(x: &Vector<T, D>) -> [f64; D] {
    std::array::from_fn(|k| x[k].f64())
}

impl<T: Real, const D: usize, K: Kernel> Scene<T, D, K> {
    /// Adds a zone between system `zone_system` (its particles, of the fluid's type: an
    /// empty system for an outflow) and the fluid `fluid`. The zone system's count changes
    /// during the run, and so does the fluid's (see `set_capacity`). The references are
    /// written into the zone particles' fields at every step boundary, before the first
    /// evaluation included.
    pub fn add_open_boundary(
        &mut self,
        zone: BoundaryZone<D>,
        zone_system: usize,
        fluid: usize,
        references: Vec<Reference<D>>,
        mass_field: &'static str,
    ) -> Result<usize> {
        let fields = self.slots[zone_system].system.fields();
        for r in &references {
            let (Reference::Scalar(name, _) | Reference::Vector(name, _)) = r;
            if !fields.iter().any(|f| f.name == *name && f.per_particle()) {
                return input(format!(
                    "the open boundary's reference `{name}` is not a per-particle field of system `{}`",
                    self.slots[zone_system].name
                ));
            }
        }
        if self.slots[zone_system].system.type_name() != self.slots[fluid].system.type_name() {
            return input(format!(
                "the zone system `{}` is a {} but the fluid `{}` a {}: a zone's particles are of the fluid's type",
                self.slots[zone_system].name,
                self.slots[zone_system].system.type_name(),
                self.slots[fluid].name,
                self.slots[fluid].system.type_name()
            ));
        }
        let x = self.slots[zone_system].system.positions();
        if let Some(i) = x.iter().position(|p| !zone.contains(&position(p))) {
            return input(format!(
                "particle {i} of zone system `{}` at {:?} is not inside its zone (behind the face, within {} of it)",
                self.slots[zone_system].name,
                position(&x[i]),
                zone.depth
            ));
        }
        self.open_boundaries.push(OpenBoundary {
            zone,
            zone_system,
            fluid,
            references,
            mass_field,
            flux: Flux::default(),
        });
        self.slots[zone_system].dynamic = true;
        self.slots[fluid].dynamic = true;
        self.prepared = false;
        Ok(self.open_boundaries.len() - 1)
    }

    /// What crossed open boundary `index` (in the order `add_open_boundary` added them).
    pub fn flux(&self, index: usize) -> Flux {
        self.open_boundaries[index].flux
    }

    /// The number of open boundaries.
    pub fn open_boundary_count(&self) -> usize {
        self.open_boundaries.len()
    }

    /// At a step boundary at time `t`: moves, adds and removes the particles that crossed
    /// a zone's faces, then writes the references. Returns whether any particle came or went.
    pub(crate) fn exchange_particles(&mut self, t: f64) -> Result<bool> {
        let mut changed = false;
        for b in 0..self.open_boundaries.len() {
            changed |= self.exchange_at(b)?;
        }
        self.write_references(t);
        Ok(changed)
    }

    fn exchange_at(&mut self, b: usize) -> Result<bool> {
        let (zone, z, f) = {
            let ob = &self.open_boundaries[b];
            (ob.zone.clone(), ob.zone_system, ob.fluid)
        };
        let mass_field = self.open_boundaries[b].mass_field;
        let mass_of = |scene: &Self, system: usize, i: usize| {
            scene
                .field(system, mass_field)
                .map_or(0.0, |m| m.get(i, 0).f64())
        };
        // Fluid particles behind the face: into an outflow zone, or back into an inflow zone.
        let fluid_x = self.slots[f].system.positions();
        let entered: Vec<usize> = (0..fluid_x.len())
            .filter(|&i| {
                let x = position(&fluid_x[i]);
                zone.distance(&x) < 0.0 && zone.beside_face(&x)
            })
            .collect();
        // Zone particles in front of the face (into the domain) or behind the outer face.
        let zone_x = self.slots[z].system.positions();
        let (mut crossed, mut gone) = (Vec::new(), Vec::new());
        for (i, p) in zone_x.iter().enumerate() {
            let d = zone.distance(&position(p));
            if d >= 0.0 {
                crossed.push(i);
            } else if d < -zone.depth {
                gone.push(i);
            }
        }
        if entered.is_empty() && crossed.is_empty() && gone.is_empty() {
            return Ok(false);
        }
        let (nf, nz) = (self.slots[f].system.len(), self.slots[z].system.len());
        // New particles join in the order of the ids they come from (and so take ids in
        // that order), whatever the storage order: the CPU sorts its storage by cell, the
        // GPU keeps it, and both give the same particles the same ids.
        let (entered_by_id, crossed_by_id) =
            (self.in_id_order(f, &entered), self.in_id_order(z, &crossed));
        let mut flux = self.open_boundaries[b].flux;
        flux.removed += gone.len() as u64;
        for &i in &crossed_by_id {
            flux.particles_in += 1;
            flux.mass_in += mass_of(self, z, i);
        }
        for &i in &entered_by_id {
            flux.particles_out += 1;
            flux.mass_out += mass_of(self, f, i);
        }
        // The crossed zone particles join the fluid at its end.
        let mut fluid_order: Vec<u32> = (0..nf as u32).collect();
        fluid_order.extend(std::iter::repeat_n(NEW, crossed.len()));
        self.regather(f, &fluid_order)?;
        for (k, &i) in crossed_by_id.iter().enumerate() {
            self.copy_particle(z, i, f, nf + k);
        }
        // The zone keeps the crossed a depth back, or lets them go; it loses the gone, and
        // takes the entered fluid particles at its end.
        let mut leaving = gone;
        if zone.kind.refills() {
            self.shift_back(z, &crossed, &zone);
        } else {
            leaving.extend(&crossed);
            leaving.sort_unstable();
        }
        let mut zone_order = keep_all_but(nz, &leaving);
        let first_new = zone_order.len();
        if zone.kind.takes_fluid() {
            zone_order.extend(std::iter::repeat_n(NEW, entered.len()));
        }
        self.regather(z, &zone_order)?;
        if zone.kind.takes_fluid() {
            for (k, &i) in entered_by_id.iter().enumerate() {
                self.copy_particle(f, i, z, first_new + k);
            }
        }
        self.regather(f, &keep_all_but(nf + crossed.len(), &entered))?;
        self.open_boundaries[b].flux = flux;
        Ok(true)
    }

    /// The slots `which` of system `system`, in the order of their particles' ids.
    fn in_id_order(&self, system: usize, which: &[usize]) -> Vec<usize> {
        let s = &self.slots[system];
        let mut v = which.to_vec();
        v.sort_unstable_by_key(|&i| s.creation_index(i));
        v
    }

    /// Moves the zone particles `which` a depth back along the zone's normal.
    fn shift_back(&mut self, z: usize, which: &[usize], zone: &BoundaryZone<D>) {
        let pos = self.slots[z]
            .system
            .fields()
            .iter()
            .position(|f| f.role == crate::Role::Position)
            .expect("a system has a position");
        let x: Vec<Vec<T>> = {
            let p = self.slots[z].system.positions();
            which
                .iter()
                .map(|&i| {
                    (0..D)
                        .map(|k| p[i][k] - T::of(zone.depth * zone.normal[k]))
                        .collect()
                })
                .collect()
        };
        for (&i, x) in which.iter().zip(&x) {
            set_particle(self.slots[z].system.field_data_mut(pos), i, x);
        }
    }

    /// Writes every zone's references into its particles' fields at time `t`.
    pub(crate) fn write_references(&mut self, t: f64) {
        for ob in &self.open_boundaries {
            let slot = &mut self.slots[ob.zone_system];
            let x: Vec<[f64; D]> = slot.system.positions().iter().map(position).collect();
            for r in &ob.references {
                let (Reference::Scalar(name, _) | Reference::Vector(name, _)) = r;
                let Some(field) = slot.system.fields().iter().position(|f| f.name == *name) else {
                    continue;
                };
                if !slot.system.is_allocated(field) {
                    continue;
                }
                for (i, p) in x.iter().enumerate() {
                    let values: Vec<T> = match r {
                        Reference::Scalar(_, f) => vec![T::of(f(p, t))],
                        Reference::Vector(_, f) => f(p, t).iter().map(|&c| T::of(c)).collect(),
                    };
                    set_particle(slot.system.field_data_mut(field), i, &values);
                }
            }
        }
    }
}

/// The slots 0..n without those in `removed` (ascending), in order.
fn keep_all_but(n: usize, removed: &[usize]) -> Vec<u32> {
    let mut out = Vec::with_capacity(n - removed.len());
    let mut r = removed.iter().peekable();
    for i in 0..n {
        if r.peek() == Some(&&i) {
            r.next();
        } else {
            out.push(i as u32);
        }
    }
    out
}
