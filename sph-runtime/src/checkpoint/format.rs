//! The checkpoint file: a magic line, the version, the contents in little-endian binary
//! (lengths before lists, every real as an f64, which holds an f32 exactly), and a CRC-32
//! of all that comes before it, so that a truncated or damaged file is refused.

use super::{Checkpoint, SystemState};
use crate::error::{input, Result};
use crate::open_boundary::Flux;
use std::path::Path;

const MAGIC: &[u8] = b"sph checkpoint\n";
const VERSION: u32 = 1;

struct Writer(Vec<u8>);

impl Writer {
    fn u8(&mut self, v: u8) {
        self.0.push(v);
    }
    fn u32(&mut self, v: u32) {
        self.0.extend_from_slice(&v.to_le_bytes());
    }
    fn u64(&mut self, v: u64) {
        self.0.extend_from_slice(&v.to_le_bytes());
    }
    fn f64(&mut self, v: f64) {
        self.0.extend_from_slice(&v.to_le_bytes());
    }
    fn len(&mut self, n: usize) {
        self.u64(n as u64);
    }
    fn str(&mut self, s: &str) {
        self.len(s.len());
        self.0.extend_from_slice(s.as_bytes());
    }
    fn u32s(&mut self, v: &[u32]) {
        self.len(v.len());
        v.iter().for_each(|&x| self.u32(x));
    }
    fn f64s(&mut self, v: &[f64]) {
        self.len(v.len());
        v.iter().for_each(|&x| self.f64(x));
    }
}

struct Reader<'a> {
    bytes: &'a [u8],
    at: usize,
    path: &'a Path,
}

impl<'a> Reader<'a> {
    fn take(&mut self, n: usize) -> Result<&'a [u8]> {
        match self.bytes.get(self.at..self.at.saturating_add(n)) {
            Some(b) => {
                self.at += n;
                Ok(b)
            }
            None => input(format!(
                "{}: the checkpoint ends early (at byte {} of {}): the file is damaged",
                self.path.display(),
                self.at,
                self.bytes.len()
            )),
        }
    }
    fn u8(&mut self) -> Result<u8> {
        Ok(self.take(1)?[0])
    }
    fn u32(&mut self) -> Result<u32> {
        Ok(u32::from_le_bytes(self.take(4)?.try_into().unwrap()))
    }
    fn u64(&mut self) -> Result<u64> {
        Ok(u64::from_le_bytes(self.take(8)?.try_into().unwrap()))
    }
    fn f64(&mut self) -> Result<f64> {
        Ok(f64::from_le_bytes(self.take(8)?.try_into().unwrap()))
    }
    /// A count of items of `size` bytes each, checked against what is left (a damaged
    /// count must not allocate the machine's memory).
    fn len(&mut self, size: usize) -> Result<usize> {
        let n = self.u64()?;
        let left = (self.bytes.len() - self.at) as u64;
        if n.saturating_mul(size as u64) > left {
            return input(format!(
                "{}: the checkpoint names {n} items where {left} bytes are left: the file is damaged",
                self.path.display()
            ));
        }
        Ok(n as usize)
    }
    fn str(&mut self) -> Result<String> {
        let n = self.len(1)?;
        String::from_utf8(self.take(n)?.to_vec()).or_else(|_| {
            input(format!(
                "{}: a name in the checkpoint is not UTF-8: the file is damaged",
                self.path.display()
            ))
        })
    }
    fn u32s(&mut self) -> Result<Vec<u32>> {
        let n = self.len(4)?;
        (0..n).map(|_| self.u32()).collect()
    }
    fn f64s(&mut self) -> Result<Vec<f64>> {
        let n = self.len(8)?;
        (0..n).map(|_| self.f64()).collect()
    }
}

pub(super) fn encode(c: &Checkpoint) -> Vec<u8> {
    let mut w = Writer(MAGIC.to_vec());
    w.u32(VERSION);
    w.len(c.scene.len());
    c.scene.iter().for_each(|l| w.str(l));
    w.str(&c.integrator);
    w.f64(c.t);
    w.u64(c.step);
    w.f64(c.dt);
    w.f64(c.first_dt);
    w.u64(c.rhs_evaluations);
    w.u8(c.fresh as u8);
    w.u64(c.steps_unsorted as u64);
    w.len(c.systems.len());
    for s in &c.systems {
        w.str(&s.name);
        w.u64(s.len as u64);
        w.u32(s.next_id);
        w.u8(s.dynamic as u8);
        w.u32s(&s.creation);
        match &s.pending_sort {
            Some(order) => {
                w.u8(1);
                w.u32s(order);
            }
            None => w.u8(0),
        }
        w.len(s.fields.len());
        for (name, values) in &s.fields {
            w.str(name);
            w.f64s(values);
        }
    }
    w.len(c.fluxes.len());
    for f in &c.fluxes {
        w.u64(f.particles_in);
        w.f64(f.mass_in);
        w.u64(f.particles_out);
        w.f64(f.mass_out);
        w.u64(f.removed);
    }
    let crc = crc32fast::hash(&w.0);
    w.u32(crc);
    w.0
}

pub(super) fn decode(bytes: &[u8], path: &Path) -> Result<Checkpoint> {
    let where_ = path.display();
    if !bytes.starts_with(MAGIC) {
        return input(format!(
            "{where_} is not a checkpoint of sph (it does not start with `sph checkpoint`)"
        ));
    }
    let body = bytes.len().checked_sub(4).filter(|&n| n >= MAGIC.len());
    let Some(body) = body else {
        return input(format!("{where_}: the checkpoint is truncated"));
    };
    let stored = u32::from_le_bytes(bytes[body..].try_into().unwrap());
    if crc32fast::hash(&bytes[..body]) != stored {
        return input(format!(
            "{where_}: the checkpoint's checksum does not match its contents: the file is \
             damaged or was cut short (a checkpoint is only renamed into place once complete, \
             so this one was changed afterwards)"
        ));
    }
    let mut r = Reader {
        bytes: &bytes[..body],
        at: MAGIC.len(),
        path,
    };
    let version = r.u32()?;
    if version != VERSION {
        return input(format!(
            "{where_}: the checkpoint is of version {version}, this build reads version {VERSION}"
        ));
    }
    let lines = r.len(8)?;
    let scene = (0..lines).map(|_| r.str()).collect::<Result<_>>()?;
    let integrator = r.str()?;
    let (t, step, dt, first_dt) = (r.f64()?, r.u64()?, r.f64()?, r.f64()?);
    let rhs_evaluations = r.u64()?;
    let fresh = r.u8()? != 0;
    let steps_unsorted = r.u64()? as usize;
    let count = r.len(8)?;
    let mut systems = Vec::with_capacity(count);
    for _ in 0..count {
        let name = r.str()?;
        let len = r.u64()? as usize;
        let next_id = r.u32()?;
        let dynamic = r.u8()? != 0;
        let creation = r.u32s()?;
        let pending_sort = match r.u8()? {
            0 => None,
            _ => Some(r.u32s()?),
        };
        let n = r.len(8)?;
        let fields = (0..n)
            .map(|_| Ok((r.str()?, r.f64s()?)))
            .collect::<Result<_>>()?;
        systems.push(SystemState {
            name,
            len,
            next_id,
            dynamic,
            creation,
            pending_sort,
            fields,
        });
    }
    let n = r.len(40)?;
    let fluxes = (0..n)
        .map(|_| {
            Ok(Flux {
                particles_in: r.u64()?,
                mass_in: r.f64()?,
                particles_out: r.u64()?,
                mass_out: r.f64()?,
                removed: r.u64()?,
            })
        })
        .collect::<Result<_>>()?;
    if r.at != body {
        return input(format!(
            "{where_}: {} bytes follow the checkpoint's contents: the file is damaged",
            body - r.at
        ));
    }
    Ok(Checkpoint {
        scene,
        integrator,
        t,
        step,
        dt,
        first_dt,
        rhs_evaluations,
        fresh,
        steps_unsorted,
        systems,
        fluxes,
    })
}
