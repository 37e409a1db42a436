//! `[flow]`: a viscous flow without a free surface (the Taylor-Green vortex, the cavity,
//! the channel): EDAC or WCSPH with the summation density, a physical viscosity and the
//! transport velocity, among no-slip dummy walls that may move (a lid), as the viscous
//! examples build theirs (`scenes::fluid::add_viscous_fluid`); between open boundaries
//! (`[[open_boundaries]]`) as the open channels and the vortex street build theirs
//! (`scenes::open_flow::add_open_flow`).

use super::build::dummy_wall;
use super::particles::{check_pressures, sample, with_fields};
use super::{named, SceneSource, ShapeSpec};
use crate::geometry::Lattice;
use crate::methods::open_boundary::BoundaryModel;
use crate::methods::wcsph::TaitFluid;
use crate::scenes::fluid::{add_viscous_fluid, FlowModel, PhysicalViscosity, Scheme, ViscousFluid};
use crate::scenes::open_flow::{add_open_flow, zone_layers, FluidStart};
use crate::scenes::tank::WallModel;
use crate::{input, Kernel, Named, Real, Result, Scene, Vector};
use serde::Deserialize;
use std::path::PathBuf;

/// `[flow]`'s keys: the scheme and its terms, the material, and the particles.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FlowSection {
    /// edac or wcsph [default: edac].
    #[serde(default = "edac", deserialize_with = "named")]
    pub method: Scheme,
    /// A shape whose lattice points are the particles.
    pub geometry: Option<ShapeSpec>,
    /// Or a particle file: its positions, and its fields `v` (the initial velocity) and
    /// `p` (the initial pressure) where it has them.
    pub particles: Option<PathBuf>,
    /// The rest density, in kg/m^3.
    #[serde(default = "super::water")]
    pub rho0: f64,
    /// The sound speed, in m/s: ten times the largest speed keeps the density within 1 %.
    pub c0: f64,
    /// The largest speed the flow reaches, in m/s (the transport velocity's background
    /// pressure step and the shifting scale by it).
    pub u_max: f64,
    /// The kinematic viscosity, in m^2/s.
    pub nu: f64,
    /// adami or morris [default: adami].
    #[serde(default = "adami", deserialize_with = "named")]
    pub viscosity: PhysicalViscosity,
    /// The transport-velocity formulation (Adami et al. 2013) [default: true].
    #[serde(default = "yes")]
    pub transport_velocity: bool,
    /// Particle shifting everywhere (Sun et al. 2017) [default: false].
    #[serde(default)]
    pub shifting: bool,
    /// EDAC: the neighbours' average pressure subtracted in the pressure gradient
    /// [default: true].
    pub average_pressure: Option<bool>,
    /// EDAC's pressure damping, nu_edac = edac_alpha h c0 / 8 [default: 0.5].
    pub edac_alpha: Option<f64>,
    /// The body force per unit mass, in m/s^2, that drives the flow (a channel's)
    /// [default: none].
    pub body_force: Option<Vec<f64>>,
    /// The velocity the particles start at, in m/s, where the particle file gives none
    /// [default: at rest].
    pub initial_velocity: Option<Vec<f64>>,
    /// How the `[[open_boundaries]]`' particles take their state from the fluid:
    /// characteristics, mirroring or mirroring-zeroth-order [default: characteristics].
    #[serde(default, deserialize_with = "super::named_option")]
    pub open_boundary_model: Option<BoundaryModel>,
}

fn edac() -> Scheme {
    Scheme::Edac
}
fn adami() -> PhysicalViscosity {
    PhysicalViscosity::Adami
}
fn yes() -> bool {
    true
}

impl FlowSection {
    /// The checks serde cannot make.
    pub fn check(&self, dimension: usize) -> Result<()> {
        super::positive(&[
            ("flow.rho0", Some(self.rho0)),
            ("flow.c0", Some(self.c0)),
            ("flow.u_max", Some(self.u_max)),
            ("flow.nu", Some(self.nu)),
        ])?;
        super::at_least_zero(&[("flow.edac_alpha", self.edac_alpha)])?;
        if self.method == Scheme::Wcsph
            && (self.edac_alpha.is_some() || self.average_pressure.is_some())
        {
            return input(
                "`flow.edac_alpha` and `flow.average_pressure` are EDAC's: leave them out with \
                 `method = \"wcsph\"`",
            );
        }
        if self.viscosity == PhysicalViscosity::None {
            return input(
                "`flow.viscosity`: a [flow] is viscous, give it \"adami\" or \"morris\" (a flow \
                 without viscosity is a [fluid])",
            );
        }
        for (key, v) in [
            ("body_force", &self.body_force),
            ("initial_velocity", &self.initial_velocity),
        ] {
            if let Some(v) = v {
                if v.len() != dimension || v.iter().any(|c| !c.is_finite()) {
                    return input(format!(
                        "`flow.{key}` must be {dimension} finite components, got {v:?}"
                    ));
                }
            }
        }
        super::one_source("[flow]", &self.geometry, &self.particles)
    }

    /// The flow model, EDAC's keys at `FlowModel::default`'s values where not given.
    fn model(&self) -> FlowModel {
        let default = FlowModel::default();
        FlowModel {
            scheme: self.method,
            viscosity: self.viscosity,
            transport_velocity: self.transport_velocity,
            shifting: self.shifting,
            average_pressure: self.average_pressure.unwrap_or(default.average_pressure),
            edac_alpha: self.edac_alpha.unwrap_or(default.edac_alpha),
        }
    }

    /// The body force's components, 0 past the file's.
    fn force(&self) -> [f64; 3] {
        let g = self.body_force.as_deref().unwrap_or(&[]);
        std::array::from_fn(|k| g.get(k).copied().unwrap_or(0.0))
    }
}

/// A flow and its walls in a scene not yet prepared: the scene, the fluid's system and
/// the walls' (first, where there are walls, as the viscous examples add them).
pub struct FlowPart<T: Real, const D: usize, K: Kernel> {
    pub scene: Scene<T, D, K>,
    pub fluid: usize,
    pub wall: Option<usize>,
}

/// The flow of `fl` and the file's `[[walls]]` (no-slip, each at its `velocity`).
pub fn flow_and_walls<T: Real, const D: usize, K: Kernel>(
    source: &SceneSource,
    lattice: Lattice<D>,
    fl: &FlowSection,
    h_over_dp: f64,
    parts: &mut Vec<String>,
) -> Result<FlowPart<T, D, K>> {
    let f = &source.file;
    let dp = f.spacing;
    let h = h_over_dp * dp;
    let sampled = sample::<T, D>(source, lattice, &fl.geometry, &fl.particles, "flow")?;
    let count = sampled.x.len();
    let (v, p) = (sampled.vector("v")?, sampled.scalar("p")?);
    let given = [("v", v.is_some()), ("p", p.is_some())];
    parts.push(format!("flow: {}", with_fields(&sampled.what, &given)));
    let v = match (v, &fl.initial_velocity) {
        (Some(_), Some(_)) => {
            return input(
                "`flow.initial_velocity`: the particle file gives the velocities (`v`); leave \
                 one of the two out",
            )
        }
        (Some(v), None) => v,
        (None, u) => vec![vector_or_zero(u); count],
    };
    let p = p.unwrap_or_else(|| vec![0.0; count]);
    let force = fl.force();
    let mut scene = Scene::<T, D, K>::new(h)?;
    let mut wall_x: Vec<Vector<T, D>> = Vec::new();
    let mut wall_v: Vec<Vector<T, D>> = Vec::new();
    for (i, w) in f.walls.iter().enumerate() {
        if w.model != WallModel::Dummy {
            return input("a [flow]'s walls are dummy particles (no-slip)");
        }
        let (x, what) = dummy_wall::<T, D>(source, lattice, i, w)?;
        let u = vector_or_zero::<T, D>(&w.velocity);
        let moving = match u.norm().f64() > 0.0 {
            true => format!(", moving at {:?} m/s", u.as_slice()),
            false => String::new(),
        };
        parts.push(format!("walls {i}: {} particles, {what}{moving}", x.len()));
        wall_v.extend(std::iter::repeat_n(u, x.len()));
        wall_x.extend(x);
    }
    // The walls extrapolate the fluid's pressure with its linear equation of state and
    // the body force, as with gravity.
    let wall = match wall_x.is_empty() {
        true => None,
        false => {
            let eos = TaitFluid {
                rho0: fl.rho0,
                c0: fl.c0,
                gamma: 1.0,
            };
            let g = Vector::<T, D>::from_fn(|k, _| T::of(force[k]));
            let mut wall = eos.walls(wall_x, dp.powi(D as i32), g);
            wall.v_wall = wall_v;
            Some(scene.add("wall", wall))
        }
    };
    let model = fl.model();
    let terms = model.terms(wall.is_some(), force.iter().any(|&g| g != 0.0));
    if fl.method == Scheme::Wcsph {
        // The linear equation of state: a density rho0 + p / c0^2 that must stay positive.
        check_pressures(&p, -fl.rho0 * fl.c0 * fl.c0, "flow")?;
    }
    let viscous = ViscousFluid {
        spacing: dp,
        rho0: fl.rho0,
        h,
        c0: fl.c0,
        u_max: fl.u_max,
        nu: fl.nu,
        edac_alpha: model.edac_alpha,
        body_force: force,
    };
    let fluid = match f.open_boundaries.is_empty() {
        true => add_viscous_fluid(&mut scene, &viscous, sampled.x, v, &p, wall, &terms),
        false => {
            let model = fl
                .open_boundary_model
                .unwrap_or(BoundaryModel::Characteristics);
            let layers = zone_layers::<K>(h, dp);
            let mut zones = Vec::new();
            for (i, b) in f.open_boundaries.iter().enumerate() {
                let (zone, layers) = b.zone::<T, D>(i, lattice, layers, model)?;
                if let Some(k) = sampled.x.iter().position(|x| {
                    let x = std::array::from_fn(|c| x[c].f64());
                    zone.zone.distance(&x) < 0.0 && zone.zone.beside_face(&x)
                }) {
                    return input(format!(
                        "`open_boundaries.{i}`: fluid particle {k} at {:?} lies behind the face \
                         {:?}, in the zone's place; the fluid ends at the face",
                        sampled.x[k].as_slice(),
                        b.face
                    ));
                }
                if fl.method == Scheme::Wcsph {
                    let at = format!("open_boundaries.{i}.pressure");
                    check_pressures(&[b.pressure], -fl.rho0 * fl.c0 * fl.c0, &at)?;
                }
                parts.push(format!("open boundary {i}: {}", b.describe(&zone, layers)));
                zones.push(zone);
            }
            parts.push(format!("open boundaries by {}", model.name()));
            let start = FluidStart { x: sampled.x, v, p };
            // No density diffusion: the flow's WCSPH sums its density.
            add_open_flow(&mut scene, &viscous, 0.0, start, zones, wall, model, &terms)?.fluid
        }
    };
    parts.push(format!(
        "flow `fluid`: {}, rho0 {} kg/m^3, c0 {} m/s, nu {} m^2/s, {} viscosity, transport \
         velocity {}, shifting {}{}, body force {:?} m/s^2",
        fl.method.name(),
        fl.rho0,
        fl.c0,
        fl.nu,
        fl.viscosity.name(),
        fl.transport_velocity.name(),
        fl.shifting.name(),
        match fl.method {
            Scheme::Edac => format!(
                ", average pressure {}, edac_alpha {}",
                model.average_pressure.name(),
                model.edac_alpha
            ),
            Scheme::Wcsph => String::new(),
        },
        &force[..D]
    ));
    Ok(FlowPart {
        scene,
        fluid,
        wall: wall.map(|w| w.index),
    })
}

/// A file's vector (its components, checked to be D), or zero where it gives none.
fn vector_or_zero<T: Real, const D: usize>(v: &Option<Vec<f64>>) -> Vector<T, D> {
    let v = v.as_deref().unwrap_or(&[]);
    Vector::from_fn(|k, _| T::of(v.get(k).copied().unwrap_or(0.0)))
}
