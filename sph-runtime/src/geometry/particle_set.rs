//! Particle sets from files: a relaxed set, another code's output, or a run of ours to
//! start from. CSV with a header (as ParaView's "Save Data" writes it) and VTK (`.vtu`,
//! `.vtp` and legacy `.vtk`, read by the `vtkio` crate): the positions and every field.

use crate::error::{input, Error, Result};
use crate::{Real, Vector};
use std::path::Path;

/// One per-particle field of a set: `components` numbers per particle.
#[derive(Clone, Debug, PartialEq)]
pub struct ParticleField {
    pub name: String,
    pub components: usize,
    pub values: Vec<f64>,
}

/// Particles read from a file: their positions and fields, in the file's order.
#[derive(Clone, Debug)]
pub struct ParticleSet<const D: usize> {
    pub positions: Vec<[f64; D]>,
    pub fields: Vec<ParticleField>,
    /// The file it came from, for messages.
    pub source: String,
}

impl<const D: usize> ParticleSet<D> {
    /// Reads a set by the file's extension: `.csv`, or `.vtu`, `.vtp`, `.vtk`.
    pub fn read(path: impl AsRef<Path>) -> Result<Self> {
        let path = path.as_ref();
        match path.extension().and_then(|e| e.to_str()) {
            Some("csv") => Self::read_csv(path),
            Some("vtu" | "vtp" | "vtk") => Self::read_vtk(path),
            other => input(format!(
                "{}: a particle set is read from .csv, .vtu, .vtp or .vtk, not {}",
                path.display(),
                other.map_or("a file without an extension".into(), |e| format!(".{e}"))
            )),
        }
    }

    /// A CSV table with a header: the positions in columns `x`, `y` (and `z` in 3D), or
    /// ParaView's `Points:0`, `Points:1`, `Points:2`; a column `name:k` is component k of
    /// the field `name`, any other column a scalar field. A 2D set may have a third
    /// coordinate column only if it is zero throughout.
    pub fn read_csv(path: impl AsRef<Path>) -> Result<Self> {
        let path = path.as_ref();
        let shown = path.display().to_string();
        let mut reader = csv::ReaderBuilder::new()
            .trim(csv::Trim::All)
            .from_path(path)
            .map_err(|e| csv_error(&shown, e))?;
        let header: Vec<String> = reader
            .headers()
            .map_err(|e| csv_error(&shown, e))?
            .iter()
            .map(str::to_string)
            .collect();
        // Each column: the field (index into `names`, "" for the positions) and component.
        let mut columns: Vec<(String, usize)> = Vec::with_capacity(header.len());
        for h in &header {
            let (name, comp) = match h.rsplit_once(':') {
                Some((n, k)) if k.parse::<usize>().is_ok_and(|k| k < 64) => {
                    (n.to_string(), k.parse().unwrap())
                }
                _ => match h.as_str() {
                    "x" => ("Points".into(), 0),
                    "y" => ("Points".into(), 1),
                    "z" => ("Points".into(), 2),
                    _ => (h.clone(), 0),
                },
            };
            if columns.contains(&(name.clone(), comp)) {
                return input(format!("{shown}: the header names column `{h}` twice"));
            }
            columns.push((name, comp));
        }
        let mut names: Vec<(String, usize)> = Vec::new(); // (name, components)
        for (n, k) in &columns {
            match names.iter_mut().find(|(m, _)| m == n) {
                Some(e) => e.1 = e.1.max(k + 1),
                None => names.push((n.clone(), k + 1)),
            }
        }
        for (n, c) in &names {
            for k in 0..*c {
                if !columns.contains(&(n.clone(), k)) {
                    let what = if n == "Points" {
                        "the positions".to_string()
                    } else {
                        format!("field `{n}`")
                    };
                    return input(format!(
                        "{shown}: {what} has a column for component {} but none for component {k}",
                        c - 1
                    ));
                }
            }
        }
        let Some(&(_, pos_comps)) = names.iter().find(|(n, _)| n == "Points") else {
            return input(format!(
                "{shown}: no position columns; the header needs `x`, `y`{} (or ParaView's `Points:0`, ...), \
                 and has {}",
                if D == 3 { ", `z`" } else { "" },
                header.join(", ")
            ));
        };
        let mut values: Vec<Vec<f64>> = vec![Vec::new(); names.len()];
        for (row, record) in reader.records().enumerate() {
            let record = record.map_err(|e| csv_error(&shown, e))?;
            let line = record.position().map_or(row as u64 + 2, |p| p.line());
            if record.len() != columns.len() {
                return input(format!(
                    "{shown}, line {line}: {} values where the header has {} columns",
                    record.len(),
                    columns.len()
                ));
            }
            for (f, (name, comps)) in names.iter().enumerate() {
                for k in 0..*comps {
                    let col = columns
                        .iter()
                        .position(|c| c.0 == *name && c.1 == k)
                        .unwrap();
                    let text = &record[col];
                    let v: f64 = text.parse().map_err(|_| {
                        Error::Input(format!(
                            "{shown}, line {line}, column `{}`: `{text}` is not a number",
                            header[col]
                        ))
                    })?;
                    if !v.is_finite() {
                        return input(format!(
                            "{shown}, line {line}, column `{}`: the value {v} is not finite; \
                             a particle set must be finite everywhere",
                            header[col]
                        ));
                    }
                    values[f].push(v);
                }
            }
        }
        let fields: Vec<ParticleField> = names
            .into_iter()
            .zip(values)
            .map(|((name, components), values)| ParticleField {
                name,
                components,
                values,
            })
            .collect();
        Self::from_parts(&shown, pos_comps, fields)
    }

    /// A VTK file's points and point data: an unstructured grid or poly data, its pieces one
    /// after another.
    pub fn read_vtk(path: impl AsRef<Path>) -> Result<Self> {
        use vtkio::model::{Attribute, DataSet};
        let path = path.as_ref();
        let shown = path.display().to_string();
        let mut vtk = vtkio::Vtk::import(path)
            .map_err(|e| Error::Input(format!("{shown} could not be read as a VTK file: {e}")))?;
        vtk.load_all_pieces()
            .map_err(|e| Error::Input(format!("{shown}: a piece of it could not be read: {e}")))?;
        let pieces: Vec<(vtkio::IOBuffer, vtkio::model::Attributes)> = match vtk.data {
            DataSet::UnstructuredGrid { pieces, .. } => pieces
                .into_iter()
                .filter_map(|p| match p {
                    vtkio::model::Piece::Inline(p) => Some((p.points, p.data)),
                    _ => None,
                })
                .collect(),
            DataSet::PolyData { pieces, .. } => pieces
                .into_iter()
                .filter_map(|p| match p {
                    vtkio::model::Piece::Inline(p) => Some((p.points, p.data)),
                    _ => None,
                })
                .collect(),
            _ => {
                return input(format!(
                    "{shown}: particles are read from an unstructured grid (.vtu) or poly data (.vtp), \
                     and this file holds another kind of data set"
                ))
            }
        };
        let mut fields: Vec<ParticleField> = vec![ParticleField {
            name: "Points".into(),
            components: 3,
            values: Vec::new(),
        }];
        for (i, (points, data)) in pieces.into_iter().enumerate() {
            let Some(points) = points.cast_into::<f64>() else {
                return input(format!("{shown}: the points of piece {i} are not numbers"));
            };
            let n = points.len() / 3;
            fields[0].values.extend(points);
            for a in data.point {
                let Attribute::DataArray(a) = a else { continue };
                let components = a.num_comp();
                let Some(v) = a.data.cast_into::<f64>() else {
                    continue; // bits, strings: nothing a particle field holds
                };
                if v.len() != n * components {
                    return input(format!(
                        "{shown}: the point data `{}` has {} values for {n} points of {components} components",
                        a.name,
                        v.len()
                    ));
                }
                match fields.iter_mut().find(|f| f.name == a.name) {
                    Some(f) if f.components == components => f.values.extend(v),
                    Some(_) => {
                        return input(format!(
                            "{shown}: the point data `{}` has a different number of components in piece {i}",
                            a.name
                        ))
                    }
                    None if i == 0 => fields.push(ParticleField {
                        name: a.name,
                        components,
                        values: v,
                    }),
                    None => {
                        return input(format!(
                            "{shown}: the point data `{}` is in piece {i} but not in the first",
                            a.name
                        ))
                    }
                }
            }
        }
        let n = fields[0].values.len() / 3;
        if let Some(f) = fields.iter().find(|f| f.values.len() != n * f.components) {
            return input(format!(
                "{shown}: the point data `{}` is missing in some pieces",
                f.name
            ));
        }
        for f in &fields {
            if let Some(i) = f.values.iter().position(|v| !v.is_finite()) {
                return input(format!(
                    "{shown}: `{}` of particle {} is {}: a particle set must be finite everywhere",
                    f.name,
                    i / f.components,
                    f.values[i]
                ));
            }
        }
        Self::from_parts(&shown, 3, fields)
    }

    /// The set from its columns, the positions (`Points`, `pos_comps` per particle) taken
    /// out of the fields and checked against the dimension.
    fn from_parts(shown: &str, pos_comps: usize, mut fields: Vec<ParticleField>) -> Result<Self> {
        let at = fields
            .iter()
            .position(|f| f.name == "Points")
            .expect("the caller found it");
        let points = fields.remove(at);
        if pos_comps < D {
            return input(format!(
                "{shown}: the positions have {pos_comps} coordinates, where a {D}D scene needs {D}"
            ));
        }
        let n = points.values.len() / pos_comps;
        if pos_comps > D {
            for (i, p) in points.values.chunks(pos_comps).enumerate() {
                if let Some(k) = (D..pos_comps).find(|&k| p[k] != 0.0) {
                    return input(format!(
                        "{shown}: particle {i} has coordinate {k} = {}, where a {D}D scene needs it 0 \
                         (is the set from a 3D run, or in another plane?)",
                        p[k]
                    ));
                }
            }
        }
        if n == 0 {
            return input(format!("{shown} holds no particles"));
        }
        let positions = points
            .values
            .chunks(pos_comps)
            .map(|p| std::array::from_fn(|k| p[k]))
            .collect();
        Ok(ParticleSet {
            positions,
            fields,
            source: shown.to_string(),
        })
    }

    pub fn len(&self) -> usize {
        self.positions.len()
    }

    pub fn is_empty(&self) -> bool {
        self.positions.is_empty()
    }

    /// The positions, in the scene's precision.
    pub fn positions<T: Real>(&self) -> Vec<Vector<T, D>> {
        self.positions
            .iter()
            .map(|p| Vector::<T, D>::from_fn(|k, _| T::of(p[k])))
            .collect()
    }

    /// The field `name`, or an error that lists the fields there are.
    pub fn field(&self, name: &str) -> Result<&ParticleField> {
        self.fields.iter().find(|f| f.name == name).ok_or_else(|| {
            let there: Vec<&str> = self.fields.iter().map(|f| f.name.as_str()).collect();
            Error::Input(format!(
                "{} has no field `{name}`; it has {}",
                self.source,
                if there.is_empty() {
                    "none".to_string()
                } else {
                    there.join(", ")
                }
            ))
        })
    }

    /// A scalar field's values, one per particle.
    pub fn scalar<T: Real>(&self, name: &str) -> Result<Vec<T>> {
        let f = self.field(name)?;
        if f.components != 1 {
            return input(format!(
                "{}: the field `{name}` has {} components, not one",
                self.source, f.components
            ));
        }
        Ok(f.values.iter().map(|&v| T::of(v)).collect())
    }

    /// A vector field's values (the first D components; in 2D a third must be zero).
    pub fn vector<T: Real>(&self, name: &str) -> Result<Vec<Vector<T, D>>> {
        let f = self.field(name)?;
        if f.components < D {
            return input(format!(
                "{}: the field `{name}` has {} components, where a {D}D vector needs {D}",
                self.source, f.components
            ));
        }
        let c = f.components;
        if let Some(i) = f
            .values
            .chunks(c)
            .position(|v| v[D..].iter().any(|&x| x != 0.0))
        {
            return input(format!(
                "{}: the field `{name}` of particle {i} has a non-zero component beyond the {D} a {D}D vector has",
                self.source
            ));
        }
        Ok(f.values
            .chunks(c)
            .map(|v| Vector::<T, D>::from_fn(|k, _| T::of(v[k])))
            .collect())
    }
}

fn csv_error(shown: &str, e: csv::Error) -> Error {
    let at = e
        .position()
        .map_or(String::new(), |p| format!(", line {}", p.line()));
    Error::Input(format!("{shown}{at}: {e}"))
}
