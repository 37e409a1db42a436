//! What a scene file measures besides the VTK series: `[[probes]]` (fields at points and
//! along lines), `[[surface]]` (the free surface's height at stations) and `[[forces]]`
//! (the force of the fluid on the walls), each written as CSV into the output folder at
//! the end of the run (`sph_runtime::probes`).

use super::SceneFile;
use crate::callbacks::Callback;
use crate::probes::{FieldProbes, Line, SurfaceHeight, WallForce};
use crate::{input, Kernel, Real, Result, Scene};
use serde::Deserialize;
use std::collections::BTreeMap;
use std::path::Path;

/// `[[probes]]`: fields of a system at named points and along lines.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ProbeSection {
    /// The tables' names: `<name>_points.csv`, `<name>_<line>.csv`.
    pub name: String,
    /// The system sampled [default: fluid].
    #[serde(default = "fluid")]
    pub system: String,
    /// Per-particle fields (`p`, `rho`, `v`, ...): `sph check` lists a system's fields.
    pub fields: Vec<String>,
    /// Named points: `points = { P1 = [x, y], P2 = [x, y] }`.
    #[serde(default)]
    pub points: BTreeMap<String, Vec<f64>>,
    /// Lines: `lines = [{ name = "mid", from = [x, y], to = [x, y], points = 50 }]`.
    #[serde(default)]
    pub lines: Vec<LineSection>,
    /// Seconds between samples [default: the output interval].
    pub every: Option<f64>,
}

#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LineSection {
    pub name: String,
    pub from: Vec<f64>,
    pub to: Vec<f64>,
    #[serde(default = "fifty")]
    pub points: usize,
}

/// `[[surface]]`: the free surface's height above stations (their horizontal coordinates:
/// one number in 2D, two in 3D).
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SurfaceSection {
    pub name: String,
    #[serde(default = "fluid")]
    pub system: String,
    pub stations: Vec<Vec<f64>>,
    /// The search's range along the vertical [default: the particles' lowest and highest
    /// positions, the top raised by the spacing].
    pub bottom: Option<f64>,
    pub top: Option<f64>,
    /// The search's step [default: a quarter of the spacing].
    pub resolution: Option<f64>,
    pub every: Option<f64>,
}

/// `[[forces]]`: the force one system's particles exert on another's (the fluid on the
/// walls, by default).
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ForceSection {
    pub name: String,
    #[serde(default = "wall")]
    pub on: String,
    #[serde(default = "fluid")]
    pub by: String,
    pub every: Option<f64>,
}

fn fluid() -> String {
    "fluid".into()
}
fn wall() -> String {
    "wall".into()
}
fn fifty() -> usize {
    50
}

fn system<T: Real, const D: usize, K: Kernel>(
    scene: &Scene<T, D, K>,
    section: &str,
    name: &str,
) -> Result<usize> {
    scene.index_of(name).ok_or_else(|| {
        let known: Vec<&str> = (0..scene.system_count()).map(|i| scene.name(i)).collect();
        crate::Error::Input(format!(
            "{section}: no system `{name}`; the scene has {}",
            known.join(", ")
        ))
    })
}

fn point<const D: usize>(section: &str, what: &str, p: &[f64], dims: usize) -> Result<[f64; D]> {
    if p.len() != dims {
        return input(format!(
            "{section}: {what} has {} coordinates, a {D}D scene's take {dims}",
            p.len()
        ));
    }
    Ok(std::array::from_fn(|c| p.get(c).copied().unwrap_or(0.0)))
}

/// The scene file's measurements as callbacks, writing into `out`; each checked against
/// the built scene (systems, fields, coordinates). `every` is the default interval.
pub fn measurements<T: Real, const D: usize, K: Kernel>(
    file: &SceneFile,
    scene: &Scene<T, D, K>,
    out: &Path,
    every: f64,
) -> Result<Vec<Box<dyn Callback<T, D, K>>>> {
    let mut callbacks: Vec<Box<dyn Callback<T, D, K>>> = Vec::new();
    for p in &file.probes {
        let section = format!("[[probes]] `{}`", p.name);
        let points = p
            .points
            .iter()
            .map(|(name, x)| {
                Ok((
                    name.clone(),
                    point::<D>(&section, &format!("point `{name}`"), x, D)?,
                ))
            })
            .collect::<Result<Vec<_>>>()?;
        let lines = p
            .lines
            .iter()
            .map(|l| {
                let what = format!("line `{}`", l.name);
                Ok(Line {
                    name: l.name.clone(),
                    from: point::<D>(&section, &what, &l.from, D)?,
                    to: point::<D>(&section, &what, &l.to, D)?,
                    points: l.points,
                })
            })
            .collect::<Result<Vec<_>>>()?;
        let s = system(scene, &section, &p.system)?;
        let probes = FieldProbes::new(
            &p.name,
            s,
            p.fields.clone(),
            points,
            lines,
            p.every.unwrap_or(every),
        )?
        .writing_into(out);
        probes
            .check(scene)
            .map_err(|e| crate::Error::Input(format!("{section}: {e}")))?;
        callbacks.push(Box::new(probes));
    }
    for h in &file.surface {
        let section = format!("[[surface]] `{}`", h.name);
        let stations = h
            .stations
            .iter()
            .map(|x| point::<D>(&section, "a station", x, D - 1))
            .collect::<Result<Vec<_>>>()?;
        let (lo, hi) = vertical_extent(scene);
        let range = (h.bottom.unwrap_or(lo), h.top.unwrap_or(hi + file.spacing));
        let resolution = h.resolution.unwrap_or(file.spacing / 4.0);
        let s = system(scene, &section, &h.system)?;
        let surface = SurfaceHeight::new(
            &h.name,
            s,
            stations,
            range,
            resolution,
            h.every.unwrap_or(every),
        )?
        .writing_into(out);
        surface
            .check(scene)
            .map_err(|e| crate::Error::Input(format!("{section}: {e}")))?;
        callbacks.push(Box::new(surface));
    }
    for f in &file.forces {
        let section = format!("[[forces]] `{}`", f.name);
        let (on, by) = (
            system(scene, &section, &f.on)?,
            system(scene, &section, &f.by)?,
        );
        scene
            .force_terms(on, by)
            .map_err(|e| crate::Error::Input(format!("{section}: {e}")))?;
        let force = WallForce::new(&f.name, on, by, f.every.unwrap_or(every))?.writing_into(out);
        callbacks.push(Box::new(force));
    }
    Ok(callbacks)
}

/// The lowest and highest particle along the vertical (the last axis), over all systems.
fn vertical_extent<T: Real, const D: usize, K: Kernel>(scene: &Scene<T, D, K>) -> (f64, f64) {
    (0..scene.system_count())
        .flat_map(|s| scene.positions(s).iter().map(|x| x[D - 1].f64()))
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), z| {
            (lo.min(z), hi.max(z))
        })
}

/// One line per measurement, for `sph check`.
pub fn describe(file: &SceneFile, out: &Path, every: f64) -> Vec<String> {
    let mut lines = Vec::new();
    let at = |e: Option<f64>| e.unwrap_or(every);
    for p in &file.probes {
        lines.push(format!(
            "  probes `{}` of `{}`: {} at {} points and {} lines, every {} s, into {}",
            p.name,
            p.system,
            p.fields.join(", "),
            p.points.len(),
            p.lines.len(),
            at(p.every),
            out.join(format!("{}_*.csv", p.name)).display()
        ));
    }
    for h in &file.surface {
        lines.push(format!(
            "  surface height `{}` of `{}` at {} stations, every {} s, into {}",
            h.name,
            h.system,
            h.stations.len(),
            at(h.every),
            out.join(format!("{}.csv", h.name)).display()
        ));
    }
    for f in &file.forces {
        lines.push(format!(
            "  force `{}` of `{}` on `{}`, every {} s, into {}",
            f.name,
            f.by,
            f.on,
            at(f.every),
            out.join(format!("{}.csv", f.name)).display()
        ));
    }
    lines
}
