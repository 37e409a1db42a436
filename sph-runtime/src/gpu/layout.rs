//! How a system's particle data lies on the device: all its allocated fields, its
//! parameters and its low-storage registers in one `array<f32>`, with a `meta` array of
//! offsets (`meta[0]` = particle count, `meta[1 + field]`, then `meta[1 + fields + r]`
//! for register r), the layout the generated accessors read. A system whose count changes
//! (open boundaries) is laid out at its capacity, `meta[0]` its live count.

use crate::scene::DynSystem;
use crate::system::{FieldData, FieldDataMut, FieldKind};
use crate::wgsl::integrated_fields;
use crate::Real;

pub struct SystemLayout {
    /// Particles live now (`meta[0]`).
    pub n: usize,
    /// Particles the buffers hold room for; what the kernels are dispatched over.
    pub capacity: usize,
    /// Offset (in f32) of each field, `None` when not allocated.
    pub offsets: Vec<Option<u32>>,
    pub allocated: Vec<bool>,
    /// (field, rate field) the integrator advances; register r follows the fields.
    pub integrated: Vec<(usize, usize)>,
    pub meta: Vec<u32>,
    pub words: usize,
}

/// Component `k` of the device's (column-major) order is row `k % D`, column `k / D`;
/// `FieldData::get` numbers row-major.
fn host_component(kind: FieldKind, d: usize, k: usize) -> usize {
    match kind {
        FieldKind::Matrix => (k % d) * d + k / d,
        _ => k,
    }
}

impl SystemLayout {
    /// The layout of `sys`, with room for `capacity` particles (at least its count).
    pub fn new<T: Real, const D: usize>(sys: &dyn DynSystem<T, D>, capacity: usize) -> Self {
        let fields = sys.fields();
        let n = sys.len();
        let capacity = capacity.max(n);
        let allocated: Vec<bool> = (0..fields.len())
            .map(|f| !fields[f].per_particle() || sys.is_allocated(f))
            .collect();
        let mut words = 0usize;
        let mut offsets = Vec::with_capacity(fields.len());
        for (f, info) in fields.iter().enumerate() {
            let c = info.kind.components(D);
            if !allocated[f] {
                offsets.push(None);
                continue;
            }
            offsets.push(Some(words as u32));
            words += if info.per_particle() { c * capacity } else { c };
        }
        let integrated = integrated_fields(fields, &allocated);
        let mut meta = vec![n as u32];
        meta.extend(offsets.iter().map(|o| o.unwrap_or(0)));
        for &(f, _) in &integrated {
            meta.push(words as u32);
            words += fields[f].kind.components(D) * capacity;
        }
        SystemLayout {
            n,
            capacity,
            offsets,
            allocated,
            integrated,
            meta,
            words,
        }
    }

    /// The system's data in device order; registers start at zero.
    pub fn pack<T: Real, const D: usize>(&self, sys: &dyn DynSystem<T, D>) -> Vec<f32> {
        let mut out = vec![0f32; self.words.max(1)];
        for (f, info) in sys.fields().iter().enumerate() {
            let Some(o) = self.offsets[f] else { continue };
            let c = info.kind.components(D);
            let data = sys.field_data(f);
            let count = if info.per_particle() { self.n } else { 1 };
            if matches!(data, FieldData::Missing) {
                continue;
            }
            for i in 0..count {
                for k in 0..c {
                    out[o as usize + c * i + k] =
                        data.get(i, host_component(info.kind, D, k)).f64() as f32;
                }
            }
        }
        out
    }

    /// Writes device data back into the system's per-particle fields.
    pub fn unpack<T: Real, const D: usize>(&self, sys: &mut dyn DynSystem<T, D>, data: &[f32]) {
        let fields = sys.fields();
        for (f, info) in fields.iter().enumerate() {
            let Some(o) = self.offsets[f] else { continue };
            if !info.per_particle() {
                continue;
            }
            let o = o as usize;
            let c = info.kind.components(D);
            let at = |i: usize, k: usize| T::of(data[o + c * i + k] as f64);
            match sys.field_data_mut(f) {
                FieldDataMut::Scalar(v) => {
                    for (i, x) in v.iter_mut().enumerate() {
                        *x = at(i, 0);
                    }
                }
                FieldDataMut::Vector(v) => {
                    for (i, x) in v.iter_mut().enumerate() {
                        for k in 0..D {
                            x[k] = at(i, k);
                        }
                    }
                }
                FieldDataMut::Matrix(v) => {
                    for (i, x) in v.iter_mut().enumerate() {
                        for k in 0..D * D {
                            x[(k % D, k / D)] = at(i, k);
                        }
                    }
                }
                FieldDataMut::Missing => {}
            }
        }
    }

    /// Where every per-particle quantity lies: (offset, components) in f32 of each
    /// allocated per-particle field and each register, what the cell sort moves.
    pub fn particle_ranges(
        &self,
        fields: &[crate::system::FieldInfo],
        d: usize,
    ) -> Vec<(u32, u32)> {
        let mut r: Vec<(u32, u32)> = fields
            .iter()
            .zip(&self.offsets)
            .filter(|(info, _)| info.per_particle())
            .filter_map(|(info, o)| o.map(|o| (o, info.kind.components(d) as u32)))
            .collect();
        let registers = self.meta[1 + fields.len()..].iter();
        r.extend(
            registers
                .zip(&self.integrated)
                .map(|(&o, &(f, _))| (o, fields[f].kind.components(d) as u32)),
        );
        r
    }

    /// Device data in the order of the upload: slot s of `data` holds the particle
    /// uploaded in slot `upload[s]` (the cell sort's record), for every range.
    pub fn to_upload_order(&self, data: &[f32], upload: &[u32], ranges: &[(u32, u32)]) -> Vec<f32> {
        let mut out = data.to_vec();
        for &(o, c) in ranges {
            let (o, c) = (o as usize, c as usize);
            for (s, &u) in upload.iter().enumerate() {
                let u = u as usize;
                out[o + c * u..o + c * u + c].copy_from_slice(&data[o + c * s..o + c * s + c]);
            }
        }
        out
    }

    /// Offset and length (in f32) of a per-particle field on the device, at capacity.
    pub fn range(&self, field: usize, kind: FieldKind, d: usize) -> Option<(u64, u64)> {
        self.offsets[field].map(|o| (o as u64, (kind.components(d) * self.capacity) as u64))
    }

    /// Takes `n` live particles (at most the capacity): `meta[0]`.
    pub fn set_count(&mut self, n: usize) {
        debug_assert!(n <= self.capacity);
        self.n = n;
        self.meta[0] = n as u32;
    }
}
