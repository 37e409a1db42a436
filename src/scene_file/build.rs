//! A scene file into a scene: its shapes sampled on one lattice, its fluid and walls built
//! as the tank cases build theirs (`TankSetup::assemble_among`), or its viscous flow as
//! the viscous examples build theirs (`flow`), then run or described.

use super::flow::flow_and_walls;
use super::measurements::measurements;
use super::particles::{check_pressures, keyed, sample, with_fields};
use super::solids::{add_structures, grains};
use super::{FluidSection, SceneFile, SceneSource, ShapeSpec, WallSection};
use crate::cli::RunArgs;
use crate::examples::Summary;
use crate::geometry::{fill, wall_layers, Lattice};
use crate::integrators::{Integrator, StepSize};
use crate::methods::dem::step_size;
use crate::neighbors::{CellGrid, NeighborSearch};
use crate::scenes::cases::run_scene;
use crate::scenes::granular_cases::refuse_kernel_flags;
use crate::scenes::tank::{Scheme, TankSetup, WallModel};
use crate::setups::{box_faces, check_wall_spacing_ratio};
use crate::{input, FieldDataMut, Kernel, Named, Real, Result, Scene, Vector};
use serde_json::json;
use std::path::PathBuf;

/// A scene built from a file: the scene (prepared), its parts' system indices, and what
/// the file's parts became, for `sph check`.
pub struct BuiltScene<T: Real, const D: usize, K: Kernel> {
    pub scene: Scene<T, D, K>,
    /// The fluid's and its walls' systems, where the scene has a fluid.
    pub fluid: Option<usize>,
    pub wall: Option<usize>,
    /// The structures' systems, in the file's order.
    pub structures: Vec<usize>,
    /// The grains' system, in a granular scene.
    pub grains: Option<usize>,
    /// The setup the fluid's parameters went into (its sizes are the fluid's box along x
    /// and up).
    pub setup: Option<TankSetup>,
    /// The free surface the fluid's initial pressure is hydrostatic below.
    pub surface: Option<f64>,
    /// A granular scene's contact time and steps per contact, which fix its step.
    pub contact: Option<(f64, f64)>,
    /// One line per part: what it is and how many particles it gave.
    pub parts: Vec<String>,
}

impl<T: Real, const D: usize, K: Kernel> BuiltScene<T, D, K> {
    /// The step rule: the grains' fixed step in a granular scene, else the CFL bound of
    /// the systems' step limits.
    pub fn step_size(&self, cfl: f64) -> StepSize {
        match self.contact {
            Some((time, steps)) => step_size(time, steps),
            None => StepSize::cfl(cfl),
        }
    }
}

/// The file's run settings as flags where the command line gave none: the command line
/// wins, then the file, then the defaults.
pub fn merged_flags(file: &SceneFile, args: &RunArgs) -> RunArgs {
    let mut a = args.clone();
    a.kernel = a.kernel.or(file.kernel);
    a.smoothing_length = a.smoothing_length.or(file.h_over_dp);
    a.integrator = a.integrator.or(file.integrator);
    a.cfl = a.cfl.or(file.cfl);
    a.t_end = a.t_end.or(Some(file.t_end));
    a.output_interval = a.output_interval.or(file.output_interval);
    a
}

/// What `sph run` and `sph check` resolve from the file and the flags, once.
struct Resolved {
    flags: RunArgs,
    h_over_dp: f64,
    integrator: Integrator,
    cfl: f64,
    t_end: f64,
    /// The VTK interval (0: none).
    interval: f64,
    /// The tables' default interval: the VTK interval, or t_end / 50 without VTK.
    every: f64,
    out: PathBuf,
}

impl Resolved {
    fn new(source: &SceneSource, args: &RunArgs) -> Result<Self> {
        let f = &source.file;
        let granular = f.grains.is_some();
        if granular {
            refuse_kernel_flags(args)?;
            if args.cfl.is_some() {
                return input(
                    "--cfl does not apply to grains: their step is the contact time over \
                     `grains.steps_per_contact`",
                );
            }
        }
        let flags = merged_flags(f, args);
        // Grains default to velocity Verlet, as the DEM examples do.
        let integrator = match granular {
            true => flags.integrator_or(Integrator::VerletKdk)?,
            false => flags.integrator()?,
        };
        let cfl = flags.cfl_for(integrator)?;
        let t_end = flags.t_end.unwrap_or(f.t_end);
        let interval = flags.output_interval.unwrap_or(t_end / 50.0);
        Ok(Resolved {
            h_over_dp: flags.smoothing_length.unwrap_or(1.0),
            integrator,
            cfl,
            t_end,
            interval,
            every: if interval > 0.0 {
                interval
            } else {
                t_end / 50.0
            },
            out: flags.out_or(&source.name),
            flags,
        })
    }
}

/// Builds the scene a file describes, in precision T and dimension D with kernel K.
pub fn build<T: Real, const D: usize, K: Kernel>(
    source: &SceneSource,
    h_over_dp: f64,
) -> Result<BuiltScene<T, D, K>> {
    let f = &source.file;
    if f.dimension != D {
        return input(format!(
            "{}: a {}D scene built as {D}D",
            source.path.display(),
            f.dimension
        ));
    }
    let dp = f.spacing;
    let mut lattice = Lattice::<D>::new(dp)?;
    if let Some(o) = &f.origin {
        lattice = lattice.with_origin(std::array::from_fn(|k| o[k]));
    }
    if let Some(g) = &f.grains {
        let (case, line) = grains::<T, D, K>(source, lattice, g)?;
        let mut scene = case.scene;
        scene.prepare()?;
        return Ok(BuiltScene {
            scene,
            fluid: None,
            wall: None,
            structures: Vec::new(),
            grains: Some(case.grains.index),
            setup: None,
            surface: None,
            contact: Some((case.contact_time, g.steps_per_contact)),
            parts: vec![line],
        });
    }
    let mut parts = Vec::new();
    let (mut scene, fluid, wall, setup, surface, least) = match (&f.fluid, &f.flow) {
        (Some(fl), _) => {
            let p = fluid_and_walls::<T, D, K>(source, lattice, fl, h_over_dp, &mut parts)?;
            let (fluid, wall) = (Some(p.fluid), p.wall);
            (
                p.scene,
                fluid,
                wall,
                Some(p.setup),
                Some(p.surface),
                p.least,
            )
        }
        (None, Some(fl)) => {
            let p = flow_and_walls::<T, D, K>(source, lattice, fl, h_over_dp, &mut parts)?;
            (p.scene, Some(p.fluid), p.wall, None, None, 0.5 * dp)
        }
        (None, None) => (Scene::new(h_over_dp * dp)?, None, None, None, None, 0.0),
    };
    let (structures, lines) = add_structures(source, lattice, h_over_dp, &mut scene, fluid)?;
    parts.extend(lines);
    if let Some(p) = &f.periodic {
        p.apply(&mut scene)?;
        parts.push(p.describe());
    }
    if let Some(fl) = fluid {
        // No fluid particle may sit on a wall's or a structure's.
        let mut others: Vec<Vector<T, D>> = Vec::new();
        for &i in wall.iter().chain(&structures) {
            others.extend_from_slice(scene.positions(i));
        }
        check_apart(scene.positions(fl), &others, least)?;
    }
    scene.prepare()?;
    Ok(BuiltScene {
        scene,
        fluid,
        wall,
        structures,
        grains: None,
        setup,
        surface,
        contact: None,
        parts,
    })
}

/// A fluid and its walls in a scene not yet prepared (the structures join it first).
struct FluidPart<T: Real, const D: usize, K: Kernel> {
    scene: Scene<T, D, K>,
    fluid: usize,
    /// None where the file has no walls (a drop in the open).
    wall: Option<usize>,
    setup: TankSetup,
    surface: f64,
    /// The least distance a fluid particle may have from another system's.
    least: f64,
}

/// The fluid and its walls, as the tank cases build theirs.
fn fluid_and_walls<T: Real, const D: usize, K: Kernel>(
    source: &SceneSource,
    lattice: Lattice<D>,
    fl: &FluidSection,
    h_over_dp: f64,
    parts: &mut Vec<String>,
) -> Result<FluidPart<T, D, K>> {
    let f = &source.file;
    let dp = f.spacing;
    let sampled = sample::<T, D>(source, lattice, &fl.geometry, &fl.particles, "fluid")?;
    // Velocities and pressures (instead of the hydrostatic ones) where the file has them.
    let (velocity, pressure) = (sampled.vector("v")?, sampled.scalar("p")?);
    let given = [("v", velocity.is_some()), ("p", pressure.is_some())];
    parts.push(format!("fluid: {}", with_fields(&sampled.what, &given)));
    let (lower, upper) = (sampled.lower, sampled.upper);
    let model = f.walls.first().map_or(WallModel::Dummy, |w| w.model);
    let mut wall_x: Vec<Vector<T, D>> = Vec::new();
    let mut outline = None;
    let mut ratio = 1.0;
    for (i, w) in f.walls.iter().enumerate() {
        let (x, what) = match (&w.around, &w.solid, w.model) {
            (Some(s), _, WallModel::Repulsive) => {
                let at = format!("walls.{i}.around");
                ratio = w.spacing_ratio.unwrap_or(3.0);
                let x = repulsive_layer::<T, D>(s, dp, ratio).map_err(|e| keyed(&at, e))?;
                outline = Some(x.clone());
                (
                    x,
                    format!(
                        "a repulsive layer on the floor and sides of the {}, {} per spacing",
                        s.describe(),
                        ratio
                    ),
                )
            }
            _ => dummy_wall(source, lattice, i, w)?,
        };
        parts.push(format!("walls {i}: {} particles, {what}", x.len()));
        if outline.is_none() {
            wall_x.extend(x);
        }
    }
    let surface = fl.surface.unwrap_or(upper[D - 1]);
    let depth = surface - lower[D - 1];
    let sound_speed = match fl.c0 {
        Some(c0) => c0,
        None if f.gravity() > 0.0 && depth > 0.0 => 20.0 * (f.gravity() * depth).sqrt(),
        None => {
            return input(format!(
                "{}: `fluid.c0` is needed where there is no gravity or no depth to scale it by \
                 (its default is 20 sqrt(g H))",
                source.path.display()
            ))
        }
    };
    if let Some(p) = &pressure {
        // Tait's equation: rho0 (p / B + 1)^(1 / gamma), B = rho0 c0^2 / gamma.
        let floor = match fl.method {
            Scheme::Wcsph => -fl.rho0 * sound_speed * sound_speed / fl.gamma,
            Scheme::Edac => f64::NEG_INFINITY,
        };
        check_pressures(p, floor, "fluid")?;
    }
    // The box of the fluid along x and up; `assemble_among` reads neither these sizes nor
    // the wall layers (the walls are the file's particles).
    let size = [upper[0] - lower[0], upper[D - 1] - lower[D - 1]];
    let setup = TankSetup {
        fluid_size: size,
        tank_size: size,
        spacing: dp,
        smoothing_factor: h_over_dp,
        wall_layers: 0,
        walls: model,
        wall_spacing_ratio: ratio,
        rho0: fl.rho0,
        gravity: f.gravity(),
        sound_speed,
        gamma: fl.gamma,
        alpha: fl.alpha,
        delta: fl.delta,
        density: fl.density,
        diffusion: fl.diffusion,
        scheme: fl.method,
        edac_alpha: fl.edac_alpha,
        shifting: fl.shifting,
        terms: None,
    };
    let (mut scene, fluid, wall) = setup.assemble_among::<T, D, K>(
        sampled.x,
        wall_x,
        outline,
        surface,
        depth.max(0.0),
        pressure.as_deref(),
    )?;
    if let Some(v) = velocity {
        if let Some(FieldDataMut::Vector(field)) = scene.field_mut(fluid, "v") {
            *field = v;
        }
    }
    // A repulsive layer stands on the faces, half a spacing from the fluid's first row.
    let least = match model {
        WallModel::Repulsive => 0.25 * dp,
        WallModel::Dummy => 0.5 * dp,
    };
    Ok(FluidPart {
        scene,
        fluid,
        wall,
        setup,
        surface,
        least,
    })
}

/// The particles of the dummy walls `w` (number `i`, from 0): layers round its `around`
/// shape, or its `solid` filled; and what they are, in words.
pub(super) fn dummy_wall<T: Real, const D: usize>(
    source: &SceneSource,
    lattice: Lattice<D>,
    i: usize,
    w: &WallSection,
) -> Result<(Vec<Vector<T, D>>, String)> {
    match (&w.around, &w.solid) {
        (Some(s), _) => {
            let at = format!("walls.{i}.around");
            let shape = s.shape::<D>(&source.dir, &at)?;
            let layers = w.layers.unwrap_or(4);
            let x = wall_layers(shape.as_ref(), lattice, layers).map_err(|e| keyed(&at, e))?;
            Ok((x, format!("{layers} layers round the {}", s.describe())))
        }
        (None, Some(s)) => {
            let at = format!("walls.{i}.solid");
            let shape = s.shape::<D>(&source.dir, &at)?;
            let x = fill(shape.as_ref(), lattice).map_err(|e| keyed(&at, e))?;
            Ok((x, format!("filling the {}", s.describe())))
        }
        (None, None) => input(format!(
            "[[walls]] number {} needs one of `around` or `solid`",
            i + 1
        )),
    }
}

/// Monaghan & Kajtar's single layer on the floor and sides of the box `shape`, `ratio`
/// particles per spacing `dp` (in 3D the box's two horizontal sides are equal).
fn repulsive_layer<T: Real, const D: usize>(
    shape: &ShapeSpec,
    dp: f64,
    ratio: f64,
) -> Result<Vec<Vector<T, D>>> {
    let ShapeSpec::Cuboid { lower, upper } = shape else {
        return input(
            "repulsive walls stand on the floor and sides of a box: `around = { box = ... }`",
        );
    };
    if let Some(corner) = [lower, upper].into_iter().find(|c| c.len() != D) {
        return input(format!(
            "the box has a corner of {} coordinates, where a {D}D scene needs {D}",
            corner.len()
        ));
    }
    check_wall_spacing_ratio(ratio)?;
    let width = upper[0] - lower[0];
    if D == 3 && (upper[1] - lower[1] - width).abs() > 1e-9 * width.abs() {
        return input(format!(
            "a 3D repulsive wall's box must be as deep as it is wide, got {width} by {}",
            upper[1] - lower[1]
        ));
    }
    let faces = box_faces::<T, D>(width, upper[D - 1] - lower[D - 1], dp / ratio)?;
    let shift = Vector::<T, D>::from_fn(|k, _| T::of(lower[k]));
    Ok(faces.into_iter().map(|x| x + shift).collect())
}

/// No fluid particle may sit on a wall's or a structure's (a particle file placed over a
/// wall, a structure not cut out of the fluid): closer than `least`, the pair's forces
/// blow up.
fn check_apart<T: Real, const D: usize>(
    fluid: &[Vector<T, D>],
    walls: &[Vector<T, D>],
    least: f64,
) -> Result<()> {
    if walls.is_empty() {
        return Ok(());
    }
    let mut grid = CellGrid::<T, D>::new(T::of(least));
    grid.update(walls);
    for (i, x) in fluid.iter().enumerate() {
        let mut hit = None;
        grid.for_each_neighbor(x, |j, _, r2| {
            hit = hit.or(Some((j, r2.f64().sqrt())));
        });
        if let Some((j, r)) = hit {
            return input(format!(
                "fluid particle {i} at {:?} is {:.2e} m from a wall's or a structure's particle \
                 at {:?}, less than {least:.2e} m: the fluid overlaps it (cut the structure \
                 out of the fluid's shape with a `difference`)",
                x.as_slice(),
                r,
                walls[j].as_slice()
            ));
        }
    }
    Ok(())
}

/// `sph check`: the scene built, and what it would run, as lines to print.
pub fn check<T: Real, const D: usize, K: Kernel>(
    source: &SceneSource,
    args: &RunArgs,
) -> Result<Vec<String>> {
    let r = Resolved::new(source, args)?;
    let mut built = build::<T, D, K>(source, r.h_over_dp)?;
    let f = &source.file;
    crate::driver::initial_evaluation(&mut built.scene)?;
    let dt = built.step_size(r.cfl).dt(&mut built.scene);
    let method = match built.contact {
        Some(_) => "discrete elements".to_string(),
        None => format!("h = {} dp, kernel {}", r.h_over_dp, K::NAME),
    };
    let mut lines = vec![format!(
        "{} ({}): {D}D, spacing {} m, {method}, {} in {}",
        source.name,
        source.path.display(),
        f.spacing,
        r.integrator.name(),
        T::NAME
    )];
    if !f.description.is_empty() {
        lines.push(format!("  {}", f.description));
    }
    for p in &built.parts {
        lines.push(format!("  {p}"));
    }
    if let (Some(s), Some(fluid)) = (&built.setup, built.fluid) {
        lines.push(format!(
            "  fluid `{}`: {}, rho0 {} kg/m^3, c0 {:.4} m/s, gamma {}, alpha {}, delta {}, surface at {} m, gravity {} m/s^2",
            built.scene.name(fluid),
            s.scheme.name(),
            s.rho0,
            s.sound_speed,
            s.gamma,
            s.alpha,
            s.delta,
            built.surface.unwrap_or(f64::NAN),
            s.gravity
        ));
    }
    for i in 0..built.scene.system_count() {
        lines.push(format!(
            "  system `{}`: {} particles",
            built.scene.name(i),
            built.scene.system(i).len()
        ));
    }
    lines.push(format!("  terms: {}", built.scene.terms().join(", ")));
    lines.push("  passes:".into());
    for p in built.scene.describe() {
        lines.push(format!("    {p}"));
    }
    lines.push(format!(
        "  memory: {:.2} MB of particle data",
        built.scene.bytes() as f64 / 1e6
    ));
    let steps = (r.t_end / dt).ceil();
    lines.push(match built.contact {
        Some((time, per)) => format!(
            "  fixed step {dt:.3e} s ({per} per contact time {time:.3e} s): about {steps:.0} steps to t_end = {} s",
            r.t_end
        ),
        None => format!(
            "  first step {dt:.3e} s (CFL {}; limits: {}): about {steps:.0} steps to t_end = {} s",
            r.cfl,
            built.scene.step_limit_names().join(", "),
            r.t_end
        ),
    });
    lines.push(if r.interval > 0.0 {
        format!(
            "  VTK every {} s: {} files per system",
            r.interval,
            (r.t_end / r.interval).floor() as u64 + 1
        )
    } else {
        "  no VTK output".into()
    });
    measurements::<T, D, K>(f, &built.scene, &r.out, r.every)?;
    lines.extend(super::measurements::describe(f, &r.out, r.every));
    Ok(lines)
}

/// `sph run SCENE.toml`: builds and runs the scene, writing the VTK series, `energy.csv`
/// and `summary.json` into `--out` (default `out/<file stem>`).
pub fn run<T: Real, const D: usize, K: Kernel>(
    source: &SceneSource,
    args: &RunArgs,
) -> Result<Summary> {
    let r = Resolved::new(source, args)?;
    let f = &source.file;
    let a = &r.flags;
    let granular = f.grains.is_some();
    let opts = a.options(r.t_end, r.integrator, r.cfl, Some((&r.out, r.t_end / 50.0)));
    let threads = a.threads()?;
    let mut settings = match granular {
        true => a.settings(None, r.integrator, None, r.t_end),
        false => a.settings(
            Some((K::NAME, r.h_over_dp)),
            r.integrator,
            Some(r.cfl),
            r.t_end,
        ),
    };
    settings.insert("scene_file".into(), source.path.display().to_string());
    let (built, stats) = a.pool()?.install(|| -> Result<_> {
        let mut built = build::<T, D, K>(source, r.h_over_dp)?;
        let mut measured = measurements::<T, D, K>(f, &built.scene, &r.out, r.every)?;
        let step = built.step_size(r.cfl);
        let stats = run_scene(&mut built.scene, &opts, step, &mut measured)?;
        Ok((built, stats))
    })?;
    let mut s = crate::summary::summary(&built.scene, &stats, threads, &settings, opts.backend);
    s.insert("scene".into(), json!(source.name));
    let count = |i: usize| json!(built.scene.system(i).len());
    for (key, index) in [
        ("fluid_particles", built.fluid),
        ("wall_particles", built.wall),
        ("grains", built.grains),
    ] {
        if let Some(i) = index {
            s.insert(key.into(), count(i));
        }
    }
    for &i in &built.structures {
        s.insert(format!("{}_particles", built.scene.name(i)), count(i));
    }
    if let Some((time, _)) = built.contact {
        s.insert("contact_time".into(), json!(time));
    }
    crate::summary::write(&r.out.join("summary.json"), &s)?;
    crate::examples::report_speed(&s, &r.out);
    Ok(s)
}
