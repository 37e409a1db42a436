//! A viscous flow between open boundaries: the fluid (EDAC or WCSPH), one system of zone
//! particles per zone, their passes and the zones' references. The open channels and the
//! vortex street build theirs through it, and so does a scene file's `[flow]` with
//! `[[open_boundaries]]`, so the two cannot drift apart.

use crate::methods::boundary::WallBoundary;
use crate::methods::edac::EdacFluid;
use crate::methods::fluid::{alpha_viscosity, transport_velocity_parameters, FluidTerms, Scheme};
use crate::methods::open_boundary::{
    add_edac_with_open_boundaries, add_wcsph_with_open_boundaries, BoundaryModel,
};
use crate::methods::wcsph::WcsphFluid;
use crate::open_boundary::{BoundaryZone, Reference};
use crate::scenes::fluid::ViscousFluid;
use crate::{Handle, Kernel, Real, Result, Scene, Vector};
use std::sync::Arc;

/// A zone's layers of particles by default: as many as a kernel support of `h` takes at
/// spacing `dp`, plus one, so that the fluid at the face sees a full support.
pub fn zone_layers<K: Kernel>(h: f64, dp: f64) -> usize {
    (K::SUPPORT * h / dp).ceil() as usize + 1
}

/// The velocity a zone prescribes, at a position.
pub type VelocityProfile<const D: usize> = Arc<dyn Fn(&[f64; D]) -> [f64; D] + Send + Sync>;

/// One zone of an open flow: its system's name, its geometry, its particles at the start
/// (they start at its velocity and pressure) and what it prescribes.
pub struct OpenZone<T: Real, const D: usize> {
    pub name: String,
    pub zone: BoundaryZone<D>,
    pub x: Vec<Vector<T, D>>,
    pub velocity: VelocityProfile<D>,
    pub pressure: f64,
    /// The zone takes its velocity from the fluid (an outflow's) instead of `velocity`.
    pub free_velocity: bool,
    /// The zone takes its pressure and density from the fluid (a mirroring inflow's)
    /// instead of `pressure`.
    pub free_pressure: bool,
}

/// The fluid's particles at the start: positions, velocities, pressures.
pub struct FluidStart<T: Real, const D: usize> {
    pub x: Vec<Vector<T, D>>,
    pub v: Vec<Vector<T, D>>,
    pub p: Vec<f64>,
}

/// The systems an open flow added: the fluid's index and the zones', in order.
pub struct OpenFlowSystems {
    pub fluid: usize,
    pub zones: Vec<usize>,
}

/// One system's start: its name, particles, velocities, pressures and what it takes from
/// the fluid.
struct Start<T: Real, const D: usize> {
    name: String,
    x: Vec<Vector<T, D>>,
    v: Vec<Vector<T, D>>,
    p: Vec<f64>,
    free_velocity: bool,
    free_pressure: bool,
}

/// Adds the fluid `fluid` (named "fluid", with `delta` WCSPH's density diffusion
/// coefficient) and its zones to `scene` (against `wall` if any), with the terms `terms`
/// and the zones' `model`. Every particle, the zones' included, has the mass rho0 dp^D:
/// particles cross between the systems and keep theirs. The zones' references are their
/// velocity, their pressure and the density the linear equation of state gives it.
#[allow(clippy::too_many_arguments)]
pub fn add_open_flow<T: Real, const D: usize, K: Kernel>(
    scene: &mut Scene<T, D, K>,
    fluid: &ViscousFluid,
    delta: f64,
    start: FluidStart<T, D>,
    mut zones: Vec<OpenZone<T, D>>,
    wall: Option<Handle<WallBoundary<T, D>>>,
    model: BoundaryModel,
    terms: &FluidTerms,
) -> Result<OpenFlowSystems> {
    let (dp, h, c0, rho0) = (fluid.spacing, fluid.h, fluid.c0, fluid.rho0);
    let (p_tv, tv_time) = transport_velocity_parameters(rho0, c0, h, fluid.u_max);
    let mass = T::of(rho0 * dp.powi(D as i32));
    let flag = |yes: bool| T::of(if yes { 1.0 } else { 0.0 });
    let g = Vector::<T, D>::from_fn(|k, _| T::of(fluid.body_force[k]));
    let mut starts = vec![Start {
        name: "fluid".into(),
        x: start.x,
        v: start.v,
        p: start.p,
        free_velocity: false,
        free_pressure: false,
    }];
    // The zones' positions move into their systems; the zones keep their geometry and
    // references.
    for z in &mut zones {
        let at = |x: &Vector<T, D>| std::array::from_fn(|k| x[k].f64());
        starts.push(Start {
            name: z.name.clone(),
            v: z.x
                .iter()
                .map(|x| {
                    let u = (z.velocity)(&at(x));
                    Vector::from_fn(|k, _| T::of(u[k]))
                })
                .collect(),
            p: vec![z.pressure; z.x.len()],
            x: std::mem::take(&mut z.x),
            free_velocity: z.free_velocity,
            free_pressure: z.free_pressure,
        });
    }
    // Every system's fields both schemes share, then the scheme's own (`$own`), and the
    // scheme's passes with the zones.
    macro_rules! add_systems {
        ($system:ty, $add:ident, |$f:ident, $s:ident| $own:block) => {{
            let handles: Vec<_> = starts
                .into_iter()
                .map(|$s| {
                    let mut $f = <$system>::new($s.x);
                    $f.v = $s.v;
                    $f.m = vec![mass; $f.x.len()];
                    $f.rho0 = T::of(rho0);
                    $f.c0 = T::of(c0);
                    $f.nu = T::of(fluid.nu);
                    $f.p_tv = T::of(p_tv);
                    $f.tv_time = T::of(tv_time);
                    $f.g = g;
                    $f.free_v = flag($s.free_velocity);
                    $f.free_p = flag($s.free_pressure);
                    $f.free_rho = flag($s.free_pressure);
                    $own
                    scene.add(&$s.name, $f)
                })
                .collect();
            let pairs: Vec<_> = handles[1..]
                .iter()
                .zip(&zones)
                .map(|(h, z)| (*h, &z.zone))
                .collect();
            $add(scene, handles[0], wall, &pairs, model, terms);
            handles.iter().map(|h| h.index).collect()
        }};
    }
    let indices: Vec<usize> = match terms.scheme {
        // The linear equation of state's density (Tait's with exponent 1).
        Scheme::Wcsph => add_systems!(WcsphFluid<T, D>, add_wcsph_with_open_boundaries, |f, s| {
            f.rho = s.p.iter().map(|p| T::of(rho0 + p / (c0 * c0))).collect();
            f.gamma = T::one();
            f.delta = T::of(delta);
        }),
        Scheme::Edac => add_systems!(EdacFluid<T, D>, add_edac_with_open_boundaries, |f, s| {
            f.p = s.p.iter().map(|p| T::of(*p)).collect();
            f.rho = vec![T::of(rho0); f.x.len()];
            f.nu_edac = T::of(alpha_viscosity(fluid.edac_alpha, h, c0));
        }),
    };
    let fluid_index = indices[0];
    for (z, &index) in zones.into_iter().zip(&indices[1..]) {
        let (p, v) = (z.pressure, z.velocity);
        let references = vec![
            Reference::Vector("v_ref", Box::new(move |x: &[f64; D], _| v(x)) as _),
            Reference::Scalar("p_ref", Box::new(move |_: &[f64; D], _| p) as _),
            Reference::Scalar(
                "rho_ref",
                Box::new(move |_: &[f64; D], _| rho0 + p / (c0 * c0)) as _,
            ),
        ];
        scene.add_open_boundary(z.zone, index, fluid_index, references, "m")?;
    }
    Ok(OpenFlowSystems {
        fluid: fluid_index,
        zones: indices[1..].to_vec(),
    })
}
