//! `[[structures]]` (elastic solids, TLSPH) and `[grains]` (discrete elements, DEM) in a
//! scene file: their sections, and what they add to a scene.

use super::particles::{keyed, sample, with_fields};
use super::shapes::ShapeSpec;
use super::{half, named, SceneSource};
use crate::geometry::Lattice;
use crate::methods::dem::{ContactKind, ContactLaw, FrictionModel, GrainMaterial};
use crate::methods::tlsph::StructureDamping;
use crate::methods::wcsph::WcsphFluid;
use crate::scenes::granular_cases::{Granular, GranularNames, WallBox};
use crate::scenes::structure::{add_solid, couple_to_wcsph, ElasticMaterial, SolidSpec};
use crate::{input, Kernel, Real, Result, Scene, Vector};
use serde::Deserialize;
use std::path::PathBuf;

/// `[[structures]]`: an elastic solid (total Lagrangian SPH, St Venant-Kirchhoff), coupled
/// both ways to a `wcsph` fluid where the scene has one. It does not touch the walls: hold
/// it with `clamped`, or keep it clear of them.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct StructureSection {
    /// The system's name, and its VTK series' [default: structure, or structure_N for the
    /// N-th of several, from 1].
    pub name: Option<String>,
    /// A shape whose lattice points are the particles.
    pub geometry: Option<ShapeSpec>,
    /// Or a particle file (`.csv`, `.vtu`, `.vtp`, `.vtk`): its positions, and its field
    /// `v` (the initial velocity) where it has one.
    pub particles: Option<PathBuf>,
    /// The particles inside this shape are held in place (a clamp).
    pub clamped: Option<ShapeSpec>,
    /// kg/m^3.
    pub density: f64,
    /// Young's modulus, Pa.
    pub young: f64,
    /// Poisson's ratio, below 0.5.
    pub poisson: f64,
    /// Ganzenmueller's hourglass penalty coefficient (0: none).
    #[serde(default)]
    pub hourglass: f64,
    /// Its own particle spacing, in metres: its lattice (through the scene's origin) and
    /// its particles' masses [default: the scene's `spacing`].
    pub spacing: Option<f64>,
    /// Its own smoothing length over its spacing [default: the scene's `h_over_dp`].
    pub h_over_dp: Option<f64>,
    /// Velocity damping, 1/s: an acceleration -damping v on every particle, which brings
    /// the structure to rest (a static deflection) [default: 0, none].
    #[serde(default)]
    pub damping: f64,
    /// Adami's moving-wall term in the pressure the structure's particles take from the
    /// fluid (a structure beside a fluid only) [default: true].
    pub moving_wall: Option<bool>,
}

/// `[grains]`: discrete elements (spheres in 3D, discs in 2D) among flat walls, alone in
/// their scene (their neighbour search's radius is the largest grain's diameter).
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GrainSection {
    /// The system's name, and its VTK series' [default: grains].
    pub name: Option<String>,
    /// A shape whose lattice points are the grains' centres.
    pub geometry: Option<ShapeSpec>,
    /// Or a particle file: the centres, each grain's radius in a field `radius` unless
    /// `radius` is given here, and the velocities `v` where it has them.
    pub particles: Option<PathBuf>,
    /// One radius for every grain, in metres [default: the particle file's `radius`].
    pub radius: Option<f64>,
    /// kg/m^3.
    pub density: f64,
    /// Normal contact law: linear (spring-dashpot) or hertz.
    #[serde(default = "linear", deserialize_with = "named")]
    pub contact: ContactKind,
    /// The linear law's normal stiffness (N/m; per metre of thickness in 2D).
    pub stiffness: Option<f64>,
    /// Hertz's law: the grains' Young's modulus (Pa) [default: 1e7] and Poisson's ratio
    /// [default: 0.3].
    pub young: Option<f64>,
    pub poisson: Option<f64>,
    /// Coefficient of restitution, in (0, 1].
    #[serde(default = "half")]
    pub restitution: f64,
    /// Coulomb friction coefficient (0: no friction, no rotation).
    #[serde(default = "half")]
    pub friction: f64,
    /// spring (Cundall & Strack's, kept per contact) or regularised (no contact history).
    #[serde(default = "spring", deserialize_with = "named")]
    pub friction_model: FrictionModel,
    /// Rolling resistance coefficient (0: none).
    #[serde(default = "fifth")]
    pub rolling: f64,
    /// Background damping rate, 1/s (0: none).
    #[serde(default)]
    pub damping: f64,
    /// Time steps per contact time.
    #[serde(default = "thirty")]
    pub steps_per_contact: f64,
    /// The largest fall of a grain, in metres: the contact time is taken at the speed
    /// sqrt(2 g H) it gives [default: the highest grain's top above the lowest wall].
    pub drop_height: Option<f64>,
    /// Or the impact speed the contact time is taken at, in m/s (a grain thrown, or
    /// without gravity).
    pub impact_speed: Option<f64>,
    pub walls: GrainWalls,
}

/// `[grains.walls]`: flat walls on faces of a box (`faces = ["x-", "x+", "y-"]`: the
/// faces at the lower and upper x and the lower y), facing in.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct GrainWalls {
    /// The system's name [default: walls].
    pub name: Option<String>,
    pub lower: Vec<f64>,
    pub upper: Vec<f64>,
    pub faces: Vec<String>,
}

impl StructureSection {
    /// Its system's name: its own, or the default for number `i` of `count`.
    pub fn system_name(&self, i: usize, count: usize) -> String {
        match &self.name {
            Some(n) => n.clone(),
            None if count == 1 => "structure".into(),
            None => format!("structure_{}", i + 1),
        }
    }
}

fn linear() -> ContactKind {
    ContactKind::Linear
}
fn spring() -> FrictionModel {
    FrictionModel::Spring
}
fn fifth() -> f64 {
    0.2
}
fn thirty() -> f64 {
    30.0
}

/// Adds the file's structures to `scene`, each coupled to the WCSPH fluid `fluid` where
/// there is one; returns their system indices and a line each for `sph check`.
pub fn add_structures<T: Real, const D: usize, K: Kernel>(
    source: &SceneSource,
    lattice: Lattice<D>,
    h_over_dp: f64,
    scene: &mut Scene<T, D, K>,
    fluid: Option<usize>,
) -> Result<(Vec<usize>, Vec<String>)> {
    let f = &source.file;
    let mut g = [0.0; D];
    g[D - 1] = -f.gravity();
    let coupled = match fluid {
        Some(i) => match scene.handle::<WcsphFluid<T, D>>(i) {
            Some(h) => Some(h),
            None if !f.structures.is_empty() => {
                return input(format!(
                    "{}: structures couple to a `wcsph` fluid only: set `fluid.method = \"wcsph\"`",
                    source.path.display()
                ))
            }
            None => None,
        },
        None => None,
    };
    let (mut indices, mut lines) = (Vec::new(), Vec::new());
    for (i, s) in f.structures.iter().enumerate() {
        let at = format!("structures.{i}");
        // Its own lattice, through the scene's origin, where it has its own spacing.
        let spacing = s.spacing.unwrap_or(f.spacing);
        let own = Lattice::<D>::new(spacing)?.with_origin(lattice.origin);
        let sampled = sample::<T, D>(source, own, &s.geometry, &s.particles, &at)?;
        let clamped: Vec<bool> = match &s.clamped {
            Some(shape) => {
                let key = format!("{at}.clamped");
                let shape = shape.shape::<D>(&source.dir, &key)?;
                sampled.x.iter().map(|x| shape.contains(array(x))).collect()
            }
            None => Vec::new(),
        };
        let held = clamped.iter().filter(|&&c| c).count();
        if s.clamped.is_some() && held == 0 {
            return input(format!(
                "`{at}.clamped` holds none of the structure's particles"
            ));
        }
        // Velocities where the file has them (a plate started in its bending mode).
        let velocity = sampled.vector("v").map_err(|e| keyed(&at, e))?;
        // The clamp holds its particles by their acceleration: they must start at rest.
        if let Some(v) = &velocity {
            let moving = clamped
                .iter()
                .zip(v)
                .position(|(&c, v)| c && v.norm().f64() > 0.0);
            if let Some(i) = moving {
                return input(format!(
                    "`{at}`: particle {i} is clamped but has the velocity {:?} in the file: \
                     clamped particles start at rest (give them v = 0)",
                    v[i].as_slice()
                ));
            }
        }
        let name = s.system_name(i, f.structures.len());
        let material = ElasticMaterial {
            density: s.density,
            young: s.young,
            poisson: s.poisson,
        };
        let spec = SolidSpec {
            positions: sampled.x,
            clamped,
            spacing,
            material,
            gravity: g,
            hourglass: s.hourglass,
        };
        let h = add_solid(scene, &name, spec).map_err(|e| keyed(&at, e))?;
        let smoothing = s.h_over_dp.unwrap_or(h_over_dp) * spacing;
        scene
            .set_smoothing_length(h, smoothing)
            .map_err(|e| keyed(&at, e))?;
        if s.damping > 0.0 {
            scene.get_mut(h).damping = T::of(s.damping);
            scene.update(h, (StructureDamping,));
        }
        let moving = velocity.is_some();
        if let Some(v) = velocity {
            scene.get_mut(h).v = v;
        }
        if let Some(fl) = coupled {
            couple_to_wcsph(scene, h, fl, s.moving_wall.unwrap_or(true), held > 0);
        } else if s.moving_wall.is_some() {
            return input(format!(
                "`{at}.moving_wall` is the coupling's: the scene has no fluid; leave it out"
            ));
        }
        lines.push(format!(
            "structure `{name}`: {}{}, spacing {spacing} m, h {smoothing} m, density {} kg/m^3, \
             E {} Pa, nu {}{}{}{}",
            with_fields(&sampled.what, &[("v", moving)]),
            if held > 0 {
                format!(" ({held} clamped)")
            } else {
                String::new()
            },
            s.density,
            s.young,
            s.poisson,
            if s.hourglass > 0.0 {
                format!(", hourglass {}", s.hourglass)
            } else {
                String::new()
            },
            if s.damping > 0.0 {
                format!(", damped at {} 1/s", s.damping)
            } else {
                String::new()
            },
            match (coupled.is_some(), s.moving_wall.unwrap_or(true)) {
                (true, true) => ", coupled to the fluid",
                (true, false) => ", coupled to the fluid without the moving-wall term",
                (false, _) => "",
            }
        ));
        indices.push(h.index);
    }
    Ok((indices, lines))
}

/// The grains of the file and their walls: the granular scene (as the DEM examples build
/// theirs, `Granular::new`) and a line for `sph check`.
pub fn grains<T: Real, const D: usize, K: Kernel>(
    source: &SceneSource,
    lattice: Lattice<D>,
    g: &GrainSection,
) -> Result<(Granular<T, D, K>, String)> {
    let f = &source.file;
    let sampled = sample::<f64, D>(source, lattice, &g.geometry, &g.particles, "grains")?;
    let radii = match (g.radius, &sampled.set) {
        (Some(r), _) => vec![r; sampled.x.len()],
        (None, Some(set)) => set
            .scalar::<f64>("radius")
            .map_err(|e| keyed("grains", e))?,
        (None, None) => return input("`grains.radius` is needed where the grains fill a shape"),
    };
    if let Some(bad) = radii.iter().find(|r| !(**r > 0.0 && r.is_finite())) {
        return input(format!("the grains' radii must be positive, got {bad}"));
    }
    // Each law takes its own keys; another's would be silently unused.
    let stiffness = match (g.contact, g.stiffness) {
        (ContactKind::Linear, None) => {
            return input("`grains.stiffness` is needed for the linear contact law (N/m)")
        }
        (ContactKind::Linear, _) if g.young.is_some() || g.poisson.is_some() => {
            return input(
                "`grains.young` and `grains.poisson` are Hertz's: the linear law takes \
                 `stiffness` only (or set `contact = \"hertz\"`)",
            )
        }
        (ContactKind::Hertz, Some(_)) => {
            return input(
                "`grains.stiffness` is the linear law's: Hertz's takes `young` and `poisson` \
                 (or set `contact = \"linear\"`)",
            )
        }
        (_, k) => k.unwrap_or(0.0),
    };
    let (young, poisson) = (g.young.unwrap_or(1e7), g.poisson.unwrap_or(0.3));
    let material = GrainMaterial {
        density: g.density,
        law: ContactLaw::new(g.contact, stiffness, young, poisson),
        restitution: g.restitution,
        friction: g.friction,
        contact_history: g.friction_model == FrictionModel::Spring,
        rolling: g.rolling,
        damping: g.damping,
    };
    material.check().map_err(|e| keyed("grains", e))?;
    if !(g.steps_per_contact >= 5.0 && g.steps_per_contact.is_finite()) {
        return input(format!(
            "`grains.steps_per_contact` must be at least 5 (20 to 50 is usual), got {}",
            g.steps_per_contact
        ));
    }
    let point = |v: &[f64], key: &str| -> Result<[f64; D]> {
        if v.len() != D {
            return input(format!(
                "`grains.walls.{key}` has {} coordinates, where a {D}D scene needs {D}",
                v.len()
            ));
        }
        Ok(std::array::from_fn(|k| v[k]))
    };
    let (lo, hi) = (
        point(&g.walls.lower, "lower")?,
        point(&g.walls.upper, "upper")?,
    );
    let axes = ["x", "y", "z"];
    let mut faces = Vec::new();
    for name in &g.walls.faces {
        let face = (0..D).find_map(|k| {
            [false, true].into_iter().find_map(|upper| {
                let sign = if upper { "+" } else { "-" };
                (*name == format!("{}{sign}", axes[k])).then_some((k, upper))
            })
        });
        match face {
            Some(face) if !faces.contains(&face) => faces.push(face),
            Some(_) => return input(format!("`grains.walls.faces` names `{name}` twice")),
            None => {
                let allowed: Vec<String> = (0..D)
                    .flat_map(|k| [format!("`{}-`", axes[k]), format!("`{}+`", axes[k])])
                    .collect();
                return input(format!(
                    "`grains.walls.faces`: unknown face `{name}`, expected some of {}",
                    allowed.join(", ")
                ));
            }
        }
    }
    if faces.is_empty() {
        return input("`grains.walls.faces` names no face");
    }
    let top = sampled
        .x
        .iter()
        .zip(&radii)
        .map(|(x, r)| x[D - 1] + r)
        .fold(f64::NEG_INFINITY, f64::max);
    let drop =
        match (g.drop_height, g.impact_speed) {
            (Some(_), Some(_)) => return input(
                "`grains.drop_height` and `grains.impact_speed` both set the speed the contact \
                 time is taken at: give one",
            ),
            (_, Some(v)) if !(v > 0.0 && v.is_finite()) => {
                return input(format!(
                    "`grains.impact_speed` must be a positive number, got {v}"
                ))
            }
            (_, Some(_)) => 0.0,
            (Some(h), _) if !(h >= 0.0 && h.is_finite()) => {
                return input(format!(
                    "`grains.drop_height` must be zero or positive, got {h}"
                ))
            }
            (Some(h), _) => h,
            (None, None) if top >= lo[D - 1] => top - lo[D - 1],
            (None, None) => {
                return input(format!(
                    "the grains are all below the walls' lowest face (`grains.walls.lower`, {} m)",
                    lo[D - 1]
                ))
            }
        };
    let positions: Vec<[f64; D]> = sampled
        .x
        .iter()
        .map(|x| std::array::from_fn(|k| x[k]))
        .collect();
    let (smallest, largest) = radii
        .iter()
        .fold((f64::INFINITY, 0.0_f64), |(s, l), &r| (s.min(r), l.max(r)));
    let speed = g
        .impact_speed
        .unwrap_or_else(|| (2.0 * f.gravity() * drop).sqrt());
    let default = GranularNames::default();
    let names = GranularNames {
        grains: g.name.as_deref().unwrap_or(default.grains),
        walls: g.walls.name.as_deref().unwrap_or(default.walls),
    };
    if names.grains == names.walls {
        return input(format!(
            "`grains.name` and `grains.walls.name` are both `{}`: give each its own",
            names.grains
        ));
    }
    let velocity = sampled.vector("v").map_err(|e| keyed("grains", e))?;
    let walls = WallBox { lo, hi, faces };
    let mut case = Granular::<T, D, K>::new(
        positions,
        radii,
        material,
        f.gravity(),
        &walls,
        speed,
        names,
    )?;
    let moving = velocity.is_some();
    if let Some(v) = velocity {
        let v = v.iter().map(|v| v.map(T::of)).collect();
        case.scene.get_mut(case.grains).v = v;
    }
    let line = format!(
        "grains `{}` among the walls `{}`: {}, radii {smallest:.4} to {largest:.4} m, density {} kg/m^3, {} contact, restitution {}, \
         friction {} ({}), rolling {}; contact time {:.3e} s at {speed:.3} m/s, {} steps per contact",
        names.grains,
        names.walls,
        with_fields(&sampled.what, &[("v", moving)]),
        g.density,
        crate::Named::name(&g.contact),
        g.restitution,
        g.friction,
        crate::Named::name(&g.friction_model),
        g.rolling,
        case.contact_time,
        g.steps_per_contact
    );
    Ok((case, line))
}

/// A position as an array, as shapes take it.
fn array<T: Real, const D: usize>(x: &Vector<T, D>) -> [f64; D] {
    std::array::from_fn(|k| x[k].f64())
}
