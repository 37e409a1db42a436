//! Output: VTK XML unstructured grids (`.vtu`, one per system and output time) and `.pvd`
//! collections, which ParaView opens as time series. Every file is written to a temporary
//! name and renamed, so an interrupted run never leaves a half-written file behind.

use crate::error::{Error, Result};
use crate::scene::DynSystem;
use crate::system::FieldData;
use crate::Real;
use std::fmt::Write as _;
use std::path::Path;

/// Writes `bytes` to `path` through a temporary file in the same folder.
pub fn write_atomic(path: &Path, bytes: &[u8]) -> Result<()> {
    let io = |e| Error::Io(path.display().to_string(), e);
    if let Some(dir) = path.parent() {
        if !dir.as_os_str().is_empty() {
            std::fs::create_dir_all(dir).map_err(io)?;
        }
    }
    let mut tmp = path.as_os_str().to_owned();
    tmp.push(".tmp");
    std::fs::write(&tmp, bytes).map_err(io)?;
    std::fs::rename(&tmp, path).map_err(io)
}

fn vtk_type<T: Real>() -> &'static str {
    if std::mem::size_of::<T>() == 8 {
        "Float64"
    } else {
        "Float32"
    }
}

/// One system at one time: points (z = 0 in 2D) and every allocated per-particle field;
/// vectors have three components, matrices nine. Particles are written in creation order:
/// storage slot s holds the particle of id `creation[s]` (empty: slot s holds particle s;
/// see `Scene::set_cell_sort`), written by id; with `write_ids` (a system whose particles
/// come and go) the ids are a point field `id`, so ParaView can follow a particle between
/// frames of different counts.
pub fn write_vtu<T: Real, const D: usize>(
    path: &Path,
    sys: &dyn DynSystem<T, D>,
    creation: &[u32],
    write_ids: bool,
    time: f64,
) -> Result<()> {
    let n = sys.len();
    let slot_of: Vec<usize> = if creation.len() == n {
        crate::scene::by_id(creation)
            .into_iter()
            .map(|s| s as usize)
            .collect()
    } else {
        (0..n).collect()
    };
    let ty = vtk_type::<T>();
    let mut s = String::with_capacity(n * 200 + 1024);
    let _ = write!(
        s,
        "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">\n<UnstructuredGrid>\n\
         <FieldData><DataArray type=\"Float64\" Name=\"TimeValue\" NumberOfTuples=\"1\" format=\"ascii\">{time:e}</DataArray></FieldData>\n\
         <Piece NumberOfPoints=\"{n}\" NumberOfCells=\"{n}\">\n<Points>\n<DataArray type=\"{ty}\" NumberOfComponents=\"3\" format=\"ascii\">\n"
    );
    let x = sys.positions();
    for &slot in &slot_of {
        let p = x[slot];
        for k in 0..3 {
            let v = if k < D { p[k] } else { T::zero() };
            let _ = write!(s, "{v:e} ");
        }
        s.push('\n');
    }
    s.push_str("</DataArray>\n</Points>\n<PointData>\n");
    if write_ids {
        s.push_str(
            "<DataArray type=\"UInt32\" Name=\"id\" NumberOfComponents=\"1\" format=\"ascii\">\n",
        );
        for &slot in &slot_of {
            let id = creation.get(slot).map_or(slot as u32, |&c| c);
            let _ = write!(s, "{id} ");
        }
        s.push_str("\n</DataArray>\n");
    }
    for (i, f) in sys.fields().iter().enumerate() {
        // A per-contact field's slots are bookkeeping, not a point field.
        if !f.per_particle()
            || !sys.is_allocated(i)
            || f.role == crate::Role::Position
            || !f.group.is_empty()
        {
            continue;
        }
        let data = sys.field_data(i);
        let (comps, width) = match &data {
            FieldData::Scalar(_) => (1, 1),
            FieldData::Vector(_) => (3, D),
            FieldData::Matrix(_) => (9, D),
            _ => continue,
        };
        let _ = writeln!(
            s,
            "<DataArray type=\"{ty}\" Name=\"{}\" NumberOfComponents=\"{comps}\" format=\"ascii\">",
            f.name
        );
        for &p in &slot_of {
            match comps {
                1 => {
                    let _ = write!(s, "{:e}", data.get(p, 0));
                }
                3 => {
                    for k in 0..3 {
                        let v = if k < width { data.get(p, k) } else { T::zero() };
                        let _ = write!(s, "{v:e} ");
                    }
                }
                _ => {
                    for r in 0..3 {
                        for c in 0..3 {
                            let v = if r < D && c < D {
                                data.get(p, r * D + c)
                            } else {
                                T::zero()
                            };
                            let _ = write!(s, "{v:e} ");
                        }
                    }
                }
            }
            s.push('\n');
        }
        s.push_str("</DataArray>\n");
    }
    s.push_str("</PointData>\n<Cells>\n<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n");
    for p in 0..n {
        let _ = write!(s, "{p} ");
    }
    s.push_str("\n</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n");
    for p in 0..n {
        let _ = write!(s, "{} ", p + 1);
    }
    s.push_str("\n</DataArray>\n<DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n");
    for _ in 0..n {
        s.push_str("1 "); // VTK_VERTEX
    }
    s.push_str("\n</DataArray>\n</Cells>\n</Piece>\n</UnstructuredGrid>\n</VTKFile>\n");
    write_atomic(path, s.as_bytes())
}

/// A `.pvd` collection of (time, file) entries.
pub fn write_pvd(path: &Path, entries: &[(f64, String)]) -> Result<()> {
    let mut s = String::from("<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"1.0\" byte_order=\"LittleEndian\">\n<Collection>\n");
    for (t, f) in entries {
        let _ = writeln!(
            s,
            "<DataSet timestep=\"{t:e}\" group=\"\" part=\"0\" file=\"{f}\"/>"
        );
    }
    s.push_str("</Collection>\n</VTKFile>\n");
    write_atomic(path, s.as_bytes())
}
