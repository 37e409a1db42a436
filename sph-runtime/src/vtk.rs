//! Output: VTK XML unstructured grids (`.vtu`, one per system and output time) and `.pvd`
//! collections, which ParaView opens as time series. Every file is written to a temporary
//! name and renamed, so an interrupted run never leaves a half-written file behind.
//!
//! Four encodings (`VtkFormat`): binary appended data compressed with zlib (the default),
//! the same uncompressed, in base64 or as raw bytes, and ASCII text.

use crate::error::{input, Error, Result};
use crate::scene::DynSystem;
use crate::system::FieldData;
use crate::{Named, Real, Vector};
use std::fmt::Write as _;
use std::path::Path;

/// How a `.vtu` file holds its arrays: after the XML, in its appended section, except as
/// text.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum VtkFormat {
    /// Little-endian bytes in base64 (`<AppendedData encoding="base64">`): what every VTK
    /// reader reads (ParaView, VisIt, meshio, vtkio).
    Binary,
    /// The bytes compressed with zlib (`vtkZLibDataCompressor`, at its fastest level) in
    /// blocks of 32 KiB as VTK writes them, in base64: the smallest (a third of the text
    /// for the dam break's fluid and wall together), and still faster to write than text.
    #[default]
    Compressed,
    /// The bytes as they are (`encoding="raw"`): a quarter smaller than base64 and the
    /// fastest to write; VTK, ParaView and meshio read it, the `vtkio` crate does not.
    Raw,
    /// Text, one number after another: readable, large and slow.
    Ascii,
}

impl Named for VtkFormat {
    const NAMES: &'static [(&'static str, Self)] = &[
        ("binary", VtkFormat::Binary),
        ("compressed", VtkFormat::Compressed),
        ("raw", VtkFormat::Raw),
        ("ascii", VtkFormat::Ascii),
    ];
}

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

/// The numbers of one data array, in the type the file declares.
pub enum Values<T> {
    Real(Vec<T>),
    U32(Vec<u32>),
    I32(Vec<i32>),
    I64(Vec<i64>),
    U8(Vec<u8>),
}

impl<T: Real> Values<T> {
    fn vtk_type(&self) -> &'static str {
        match self {
            Values::Real(_) if std::mem::size_of::<T>() == 8 => "Float64",
            Values::Real(_) => "Float32",
            Values::U32(_) => "UInt32",
            Values::I32(_) => "Int32",
            Values::I64(_) => "Int64",
            Values::U8(_) => "UInt8",
        }
    }
    /// The numbers as text, `per_line` to a line (a point's components).
    fn ascii(&self, s: &mut String, per_line: usize) {
        fn put<V: std::fmt::Display>(s: &mut String, v: &[V], per_line: usize) {
            for (i, x) in v.iter().enumerate() {
                let _ = write!(s, "{x}");
                s.push(if (i + 1) % per_line == 0 { '\n' } else { ' ' });
            }
        }
        match self {
            Values::Real(v) => {
                for (i, x) in v.iter().enumerate() {
                    let _ = write!(s, "{x:e}");
                    s.push(if (i + 1) % per_line == 0 { '\n' } else { ' ' });
                }
            }
            Values::U32(v) => put(s, v, per_line),
            Values::I32(v) => put(s, v, per_line),
            Values::I64(v) => put(s, v, per_line),
            Values::U8(v) => put(s, v, per_line),
        }
    }
    /// Little-endian bytes, as the file's `byte_order` says.
    fn bytes(&self) -> Vec<u8> {
        match self {
            Values::Real(v) => {
                let mut b = Vec::with_capacity(v.len() * std::mem::size_of::<T>());
                for x in v {
                    if std::mem::size_of::<T>() == 8 {
                        b.extend_from_slice(&x.f64().to_le_bytes());
                    } else {
                        b.extend_from_slice(&(x.f64() as f32).to_le_bytes());
                    }
                }
                b
            }
            Values::U32(v) => v.iter().flat_map(|x| x.to_le_bytes()).collect(),
            Values::I32(v) => v.iter().flat_map(|x| x.to_le_bytes()).collect(),
            Values::I64(v) => v.iter().flat_map(|x| x.to_le_bytes()).collect(),
            Values::U8(v) => v.clone(),
        }
    }
}

/// One named point array: `components` numbers per point.
pub struct PointArray<T> {
    pub name: String,
    pub components: usize,
    pub values: Values<T>,
}

/// VTK's block size for compressed arrays (its `vtkXMLWriter` default).
const BLOCK: usize = 32 * 1024;

/// An array as the appended section holds it: its byte count (a UInt64), then its bytes,
/// in base64 together (or raw); compressed, the block header (the count of blocks, the
/// block size, the last partial block's size, each block's compressed size) in base64,
/// then the zlib streams in base64.
fn appended(raw: &[u8], format: VtkFormat) -> Result<Vec<u8>> {
    use base64::Engine as _;
    let b64 = |bytes: &[u8]| {
        base64::engine::general_purpose::STANDARD
            .encode(bytes)
            .into_bytes()
    };
    let mut out = Vec::with_capacity(raw.len() + 8);
    if format != VtkFormat::Compressed {
        out.extend_from_slice(&(raw.len() as u64).to_le_bytes());
        out.extend_from_slice(raw);
        return Ok(if format == VtkFormat::Raw {
            out
        } else {
            b64(&out)
        });
    }
    use std::io::Write as _;
    let mut streams = Vec::new();
    for block in raw.chunks(BLOCK) {
        let mut z = flate2::write::ZlibEncoder::new(Vec::new(), flate2::Compression::fast());
        z.write_all(block)
            .and_then(|_| z.finish())
            .map(|s| streams.push(s))
            .map_err(|e| Error::Io("zlib".into(), e))?;
    }
    // The last block's size. VTK writes 0 where the last block is full, which the vtkio
    // crate reads as an empty block; VTK, ParaView and meshio read the full size as well.
    let last = match raw.len() % BLOCK {
        0 if !raw.is_empty() => BLOCK,
        rest => rest,
    };
    for h in [streams.len(), BLOCK, last] {
        out.extend_from_slice(&(h as u64).to_le_bytes());
    }
    for s in &streams {
        out.extend_from_slice(&(s.len() as u64).to_le_bytes());
    }
    let mut coded = b64(&out);
    coded.extend(b64(&streams.concat()));
    Ok(coded)
}

/// A `.vtu` file of `positions` (z = 0 in 2D) as vertices with `arrays` as point data, at
/// `time` (the file's `TimeValue`).
pub fn write_points<T: Real, const D: usize>(
    path: &Path,
    format: VtkFormat,
    time: f64,
    positions: &[Vector<T, D>],
    arrays: &[PointArray<T>],
) -> Result<()> {
    let n = positions.len();
    for a in arrays {
        let len = match &a.values {
            Values::Real(v) => v.len(),
            Values::U32(v) => v.len(),
            Values::I32(v) => v.len(),
            Values::I64(v) => v.len(),
            Values::U8(v) => v.len(),
        };
        if len != n * a.components {
            return input(format!(
                "the point array `{}` has {len} numbers, where {n} points of {} components need {}",
                a.name,
                a.components,
                n * a.components
            ));
        }
    }
    let points = Values::Real(
        positions
            .iter()
            .flat_map(|p| (0..3).map(move |k| if k < D { p[k] } else { T::zero() }))
            .collect(),
    );
    // Int32 where it holds the indices: 8 bytes a point less than Int64.
    let (connectivity, offsets) = if n < i32::MAX as usize {
        (
            Values::<T>::I32((0..n as i32).collect()),
            Values::<T>::I32((1..=n as i32).collect()),
        )
    } else {
        (
            Values::<T>::I64((0..n as i64).collect()),
            Values::<T>::I64((1..=n as i64).collect()),
        )
    };
    let types = Values::<T>::U8(vec![1; n]); // VTK_VERTEX
    let compressor = if format == VtkFormat::Compressed {
        " compressor=\"vtkZLibDataCompressor\""
    } else {
        ""
    };
    let mut s = String::with_capacity(if format == VtkFormat::Ascii {
        n * 200 + 1024
    } else {
        4096
    });
    let _ = write!(
        s,
        "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\"{compressor}>\n<UnstructuredGrid>\n\
         <FieldData><DataArray type=\"Float64\" Name=\"TimeValue\" NumberOfTuples=\"1\" format=\"ascii\">{time:e}</DataArray></FieldData>\n\
         <Piece NumberOfPoints=\"{n}\" NumberOfCells=\"{n}\">\n"
    );
    let mut data: Vec<u8> = Vec::new();
    let mut array = |s: &mut String, name: Option<&str>, comps: usize, v: &Values<T>| {
        let _ = write!(s, "<DataArray type=\"{}\"", v.vtk_type());
        if let Some(name) = name {
            let _ = write!(s, " Name=\"{name}\"");
        }
        let _ = write!(s, " NumberOfComponents=\"{comps}\"");
        if format == VtkFormat::Ascii {
            s.push_str(" format=\"ascii\">\n");
            v.ascii(s, comps);
            s.push_str("</DataArray>\n");
        } else {
            let _ = writeln!(s, " format=\"appended\" offset=\"{}\"/>", data.len());
            data.extend(appended(&v.bytes(), format)?);
        }
        Ok::<(), Error>(())
    };
    s.push_str("<Points>\n");
    array(&mut s, None, 3, &points)?;
    s.push_str("</Points>\n<PointData>\n");
    for a in arrays {
        array(&mut s, Some(&a.name), a.components, &a.values)?;
    }
    s.push_str("</PointData>\n<Cells>\n");
    array(&mut s, Some("connectivity"), 1, &connectivity)?;
    array(&mut s, Some("offsets"), 1, &offsets)?;
    array(&mut s, Some("types"), 1, &types)?;
    s.push_str("</Cells>\n</Piece>\n</UnstructuredGrid>\n");
    let mut bytes = s.into_bytes();
    if format != VtkFormat::Ascii {
        let encoding = if format == VtkFormat::Raw {
            "raw"
        } else {
            "base64"
        };
        bytes.extend_from_slice(format!("<AppendedData encoding=\"{encoding}\">\n_").as_bytes());
        bytes.extend_from_slice(&data);
        bytes.extend_from_slice(b"\n</AppendedData>\n");
    }
    bytes.extend_from_slice(b"</VTKFile>\n");
    write_atomic(path, &bytes)
}

/// One system at one time: points (z = 0 in 2D) and every allocated per-particle field;
/// vectors have three components, matrices nine. Particles are written in creation order:
/// storage slot s holds the particle of id `creation[s]` (empty: slot s holds particle s;
/// see `Scene::set_cell_sort`), written by id; with `write_ids` (a system whose particles
/// come and go) the ids are a point field `id`, so ParaView can follow a particle between
/// frames of different counts.
pub fn write_vtu<T: Real, const D: usize>(
    path: &Path,
    format: VtkFormat,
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
    let x = sys.positions();
    let positions: Vec<Vector<T, D>> = slot_of.iter().map(|&s| x[s]).collect();
    let mut arrays = Vec::new();
    if write_ids {
        arrays.push(PointArray {
            name: "id".into(),
            components: 1,
            values: Values::U32(
                slot_of
                    .iter()
                    .map(|&slot| creation.get(slot).map_or(slot as u32, |&c| c))
                    .collect(),
            ),
        });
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
        let (components, width) = match &data {
            FieldData::Scalar(_) => (1, 1),
            FieldData::Vector(_) => (3, D),
            FieldData::Matrix(_) => (9, D),
            _ => continue,
        };
        let mut v = Vec::with_capacity(n * components);
        for &p in &slot_of {
            match components {
                1 => v.push(data.get(p, 0)),
                3 => v.extend((0..3).map(|k| if k < width { data.get(p, k) } else { T::zero() })),
                _ => v.extend((0..9).map(|rc| {
                    let (r, c) = (rc / 3, rc % 3);
                    if r < D && c < D {
                        data.get(p, r * D + c)
                    } else {
                        T::zero()
                    }
                })),
            }
        }
        arrays.push(PointArray {
            name: f.name.to_string(),
            components,
            values: Values::Real(v),
        });
    }
    write_points(path, format, time, &positions, &arrays)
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

/// The (time, file) entries of a `.pvd` series `write_pvd` wrote; none where the file
/// does not exist.
pub fn read_pvd(path: &Path) -> Result<Vec<(f64, String)>> {
    let text = match std::fs::read_to_string(path) {
        Ok(text) => text,
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok(Vec::new()),
        Err(e) => return Err(Error::Io(path.display().to_string(), e)),
    };
    let attribute = |line: &str, key: &str| -> Option<String> {
        let start = line.find(&format!("{key}=\""))? + key.len() + 2;
        let len = line[start..].find('"')?;
        Some(line[start..start + len].to_string())
    };
    let mut entries = Vec::new();
    for line in text
        .lines()
        .filter(|l| l.trim_start().starts_with("<DataSet"))
    {
        let t = attribute(line, "timestep").and_then(|t| t.parse::<f64>().ok());
        match (t, attribute(line, "file")) {
            (Some(t), Some(file)) => entries.push((t, file)),
            _ => {
                return input(format!(
                "{}: a line of the series is not `<DataSet timestep=\"..\" file=\"..\"/>`: {line}",
                path.display()
            ))
            }
        }
    }
    Ok(entries)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// `n` points of a 2D block, moved off the lattice as a run moves them (every digit of
    /// an f64 in use), with a scalar, a vector and ids.
    fn block(n: usize) -> (Vec<Vector<f64, 2>>, Vec<PointArray<f64>>) {
        let side = (n as f64).sqrt().ceil() as usize;
        let x: Vec<Vector<f64, 2>> = (0..n)
            .map(|i| {
                let jitter = 1e-3 * (i as f64 * 0.618_033_988_749_895).fract();
                Vector::<f64, 2>::from([
                    (i % side) as f64 * 0.01 + jitter,
                    (i / side) as f64 * 0.01 - jitter,
                ])
            })
            .collect();
        let arrays = vec![
            PointArray {
                name: "id".into(),
                components: 1,
                values: Values::U32((0..n as u32).rev().collect()),
            },
            PointArray {
                name: "rho".into(),
                components: 1,
                values: Values::Real(x.iter().map(|p| 1000.0 + (7.0f64 * p[0]).sin()).collect()),
            },
            PointArray {
                name: "v".into(),
                components: 3,
                values: Values::Real(
                    x.iter()
                        .flat_map(|p| [(3.0f64 * p[1]).cos(), -p[0] / 3.0, 0.0])
                        .collect(),
                ),
            },
        ];
        (x, arrays)
    }

    fn reals(a: &PointArray<f64>) -> Vec<f64> {
        match &a.values {
            Values::Real(v) => v.clone(),
            Values::U32(v) => v.iter().map(|&x| x as f64).collect(),
            _ => unreachable!(),
        }
    }

    /// Each format read back by the `vtkio` crate (a reader we did not write): the
    /// particle count, every field by name and component count, every value exactly. (It
    /// does not read raw appended data.)
    #[test]
    fn every_format_reads_back_in_vtkio_exactly() {
        use vtkio::model::{Attribute, DataSet, Piece};
        let dir = std::env::temp_dir().join(format!("sph-vtk-{}", std::process::id()));
        // 4096 points: each scalar array exactly one block of 32 KiB (the last block full);
        // 5000: every array in several blocks, the last partial.
        for n in [4096, 5000] {
            let (x, arrays) = block(n);
            for format in [VtkFormat::Binary, VtkFormat::Compressed, VtkFormat::Ascii] {
                let path = dir.join(format!("block_{}.vtu", format.name()));
                write_points(&path, format, 0.25, &x, &arrays).unwrap();
                if std::env::var_os("SPH_KEEP_VTK").is_some() {
                    let _ =
                        std::fs::copy(&path, std::env::temp_dir().join(path.file_name().unwrap()));
                }
                let vtk = vtkio::Vtk::import(&path).unwrap();
                let DataSet::UnstructuredGrid { pieces, .. } = vtk.data else {
                    panic!("not an unstructured grid")
                };
                let Piece::Inline(piece) = &pieces[0] else {
                    panic!("not inline")
                };
                let points: Vec<f64> = piece.points.cast_into().unwrap();
                assert_eq!(points.len(), 3 * x.len(), "{format:?}");
                for (p, q) in x.iter().zip(points.chunks(3)) {
                    assert_eq!([p[0], p[1], 0.0], [q[0], q[1], q[2]], "{format:?}");
                }
                assert_eq!(piece.cells.types.len(), x.len());
                let read: Vec<(String, usize, Vec<f64>)> = piece
                    .data
                    .point
                    .iter()
                    .map(|a| match a {
                        Attribute::DataArray(a) => {
                            (a.name.clone(), a.num_comp(), a.data.cast_into().unwrap())
                        }
                        _ => panic!("a field attribute"),
                    })
                    .collect();
                assert_eq!(read.len(), arrays.len());
                for (a, (name, comps, v)) in arrays.iter().zip(&read) {
                    assert_eq!((&a.name, a.components), (name, *comps), "{format:?}");
                    assert_eq!(&reals(a), v, "{format:?}: {name}");
                }
                // Our own reader of particle sets (on vtkio) gives the same.
                let set = crate::geometry::ParticleSet::<2>::read(&path).unwrap();
                assert_eq!(set.positions::<f64>(), x);
                assert_eq!(set.vector::<f64>("v").unwrap().len(), x.len());
            }
        }
        let _ = std::fs::remove_dir_all(&dir);
    }

    /// The sizes are a test (deterministic); the times are printed (`--nocapture`).
    #[test]
    fn every_format_against_ascii_in_size() {
        let dir = std::env::temp_dir().join(format!("sph-vtk-size-{}", std::process::id()));
        let (x, arrays) = block(100_000);
        let mut sizes = Vec::new();
        for format in [
            VtkFormat::Ascii,
            VtkFormat::Binary,
            VtkFormat::Compressed,
            VtkFormat::Raw,
        ] {
            let path = dir.join(format!("block_{}.vtu", format.name()));
            let start = std::time::Instant::now();
            write_points(&path, format, 0.0, &x, &arrays).unwrap();
            let seconds = start.elapsed().as_secs_f64();
            let bytes = std::fs::metadata(&path).unwrap().len();
            println!(
                "{:>10}: {:>10} bytes, {:.1} bytes per point, {:.3} s",
                format.name(),
                bytes,
                bytes as f64 / x.len() as f64,
                seconds
            );
            if std::env::var_os("SPH_KEEP_VTK").is_some() {
                let _ = std::fs::copy(&path, std::env::temp_dir().join(path.file_name().unwrap()));
            }
            sizes.push(bytes);
        }
        // Text spends 23 characters on an f64 of 8 bytes, but only 4 on a zero (the z of
        // 2D data) and a few on an index, where the bytes take 8 and 4; base64 spends 4
        // characters on 3 bytes. Per point here: text 143 characters, raw 69 bytes.
        let [ascii, binary, compressed, raw] = sizes[..].try_into().unwrap();
        let ratio = |a: u64, b: u64| a as f64 / b as f64;
        assert!(ratio(ascii, raw) > 1.9, "ascii {ascii} vs raw {raw}");
        assert!(
            ratio(ascii, binary) > 1.4,
            "ascii {ascii} vs binary {binary}"
        );
        assert!(
            ratio(ascii, compressed) > 2.0,
            "ascii {ascii} vs compressed {compressed}"
        );
        let _ = std::fs::remove_dir_all(&dir);
    }
}
