//! A scene file into a scene: its shapes sampled on one lattice, its fluid and walls built
//! as the tank cases build theirs (`TankSetup::build_among`), then run or described.

use super::measurements::measurements;
use super::{SceneFile, SceneSource};
use crate::cli::RunArgs;
use crate::examples::Summary;
use crate::geometry::{fill, wall_layers, Lattice, ParticleSet};
use crate::integrators::StepSize;
use crate::neighbors::{CellGrid, NeighborSearch};
use crate::scenes::cases::run_scene;
use crate::scenes::tank::{TankSetup, WallModel};
use crate::{input, FieldDataMut, Kernel, Real, Result, Scene, Vector};
use serde_json::json;

/// A scene built from a file: the scene (prepared), its fluid's and walls' system indices,
/// and what the file's parts became, for `sph check`.
pub struct BuiltScene<T: Real, const D: usize, K: Kernel> {
    pub scene: Scene<T, D, K>,
    pub fluid: usize,
    pub wall: usize,
    /// The setup the parameters went into (its sizes are the fluid's box along x and up).
    pub setup: TankSetup,
    /// The free surface the initial pressure is hydrostatic below.
    pub surface: f64,
    /// One line per part: what it is and how many particles it gave.
    pub parts: Vec<String>,
}

/// The file's run settings as flags where the command line gave none: the command line
/// wins, then the file, then the defaults.
pub fn merged_flags(file: &SceneFile, args: &RunArgs) -> RunArgs {
    let mut a = args.clone();
    a.kernel = a.kernel.or(file.kernel);
    a.smoothing_length = a.smoothing_length.or(Some(file.h_over_dp));
    a.integrator = a.integrator.or(file.integrator);
    a.cfl = a.cfl.or(file.cfl);
    a.t_end = a.t_end.or(Some(file.t_end));
    a.output_interval = a.output_interval.or(file.output_interval);
    a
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
    let lattice = Lattice::<D>::new(dp)?;
    let mut parts = Vec::new();
    let (fluid_x, velocity, lower, upper) = match (&f.fluid.geometry, &f.fluid.particles) {
        (Some(g), _) => {
            let shape = g.shape::<D>(&source.dir, "fluid.geometry")?;
            let x: Vec<Vector<T, D>> =
                fill(shape.as_ref(), lattice).map_err(|e| keyed("fluid.geometry", e))?;
            let (lo, hi) = shape.bounds();
            parts.push(format!(
                "fluid: {} particles filling the {}",
                x.len(),
                g.describe()
            ));
            (x, None, lo, hi)
        }
        (None, Some(file)) => {
            let set = ParticleSet::<D>::read(source.dir.join(file))?;
            let x: Vec<Vector<T, D>> = set.positions();
            // Velocities where the file has them; a `v` that is not a velocity is an error.
            let v = match set.fields.iter().any(|f| f.name == "v") {
                true => Some(set.vector::<T>("v")?),
                false => None,
            };
            let mut lo = [f64::INFINITY; D];
            let mut hi = [f64::NEG_INFINITY; D];
            for p in &set.positions {
                for k in 0..D {
                    lo[k] = lo[k].min(p[k] - 0.5 * dp);
                    hi[k] = hi[k].max(p[k] + 0.5 * dp);
                }
            }
            parts.push(format!(
                "fluid: {} particles from {}{}",
                x.len(),
                set.source,
                if v.is_some() {
                    ", with their velocities `v`"
                } else {
                    ""
                }
            ));
            (x, v, lo, hi)
        }
        (None, None) => unreachable!("checked when read"),
    };
    let mut wall_x: Vec<Vector<T, D>> = Vec::new();
    for (i, w) in f.walls.iter().enumerate() {
        let (x, what) = match (&w.around, &w.solid) {
            (Some(s), _) => {
                let at = format!("walls.{i}.around");
                let shape = s.shape::<D>(&source.dir, &at)?;
                let x: Vec<Vector<T, D>> =
                    wall_layers(shape.as_ref(), lattice, w.layers).map_err(|e| keyed(&at, e))?;
                (x, format!("{} layers round the {}", w.layers, s.describe()))
            }
            (None, Some(s)) => {
                let at = format!("walls.{i}.solid");
                let shape = s.shape::<D>(&source.dir, &at)?;
                let x: Vec<Vector<T, D>> =
                    fill(shape.as_ref(), lattice).map_err(|e| keyed(&at, e))?;
                (x, format!("filling the {}", s.describe()))
            }
            (None, None) => unreachable!("checked when read"),
        };
        parts.push(format!("walls {i}: {} particles, {what}", x.len()));
        wall_x.extend(x);
    }
    check_apart(&fluid_x, &wall_x, dp)?;
    let surface = f.fluid.surface.unwrap_or(upper[D - 1]);
    let depth = surface - lower[D - 1];
    let sound_speed = match f.fluid.c0 {
        Some(c0) => c0,
        None if f.gravity > 0.0 && depth > 0.0 => 20.0 * (f.gravity * depth).sqrt(),
        None => {
            return input(format!(
                "{}: `fluid.c0` is needed where there is no gravity or no depth to scale it by \
                 (its default is 20 sqrt(g H))",
                source.path.display()
            ))
        }
    };
    let fl = &f.fluid;
    // The box of the fluid along x and up; `build_among` reads neither these sizes nor the
    // wall layers (the walls are the files' particles).
    let size = [upper[0] - lower[0], upper[D - 1] - lower[D - 1]];
    let setup = TankSetup {
        fluid_size: size,
        tank_size: size,
        spacing: dp,
        smoothing_factor: h_over_dp,
        wall_layers: 0,
        walls: WallModel::Dummy,
        wall_spacing_ratio: 1.0,
        rho0: fl.rho0,
        gravity: f.gravity,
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
    let (mut scene, fluid, wall) =
        setup.build_among::<T, D, K>(fluid_x, wall_x, None, surface, depth.max(0.0))?;
    if let Some(v) = velocity {
        if let Some(FieldDataMut::Vector(field)) = scene.field_mut(fluid, "v") {
            *field = v;
        }
    }
    Ok(BuiltScene {
        scene,
        fluid,
        wall,
        setup,
        surface,
        parts,
    })
}

/// An input error prefixed with the key it is about.
fn keyed(at: &str, e: crate::Error) -> crate::Error {
    match e {
        crate::Error::Input(m) => crate::Error::Input(format!("`{at}`: {m}")),
        e => e,
    }
}

/// No fluid particle may sit on a wall particle (a particle file placed over a wall): the
/// pair would be at a distance of zero.
fn check_apart<T: Real, const D: usize>(
    fluid: &[Vector<T, D>],
    walls: &[Vector<T, D>],
    dp: f64,
) -> Result<()> {
    if walls.is_empty() {
        return Ok(());
    }
    let mut grid = CellGrid::<T, D>::new(T::of(0.5 * dp));
    grid.update(walls);
    for (i, x) in fluid.iter().enumerate() {
        let mut hit = None;
        grid.for_each_neighbor(x, |j, _, r2| {
            hit = hit.or(Some((j, r2.f64().sqrt())));
        });
        if let Some((j, r)) = hit {
            return input(format!(
                "fluid particle {i} at {:?} is {:.2e} m from wall particle {j} at {:?}, \
                 less than half a spacing: the fluid overlaps the walls",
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
    let a = merged_flags(&source.file, args);
    let h_over_dp = a.smoothing_length.unwrap_or(1.0);
    let mut built = build::<T, D, K>(source, h_over_dp)?;
    let f = &source.file;
    let integrator = a.integrator()?;
    let cfl = a.cfl_for(integrator)?;
    let t_end = a.t_end.unwrap_or(f.t_end);
    crate::driver::initial_evaluation(&mut built.scene)?;
    let dt = StepSize::cfl(cfl).dt(&mut built.scene);
    let interval = a.output_interval.unwrap_or(t_end / 50.0);
    let mut lines = vec![format!(
        "{} ({}): {D}D, spacing {} m, h = {h_over_dp} dp, kernel {}, {} in {}",
        source.name,
        source.path.display(),
        f.spacing,
        K::NAME,
        crate::Named::name(&integrator),
        T::NAME
    )];
    if !f.description.is_empty() {
        lines.push(format!("  {}", f.description));
    }
    for p in &built.parts {
        lines.push(format!("  {p}"));
    }
    let s = &built.setup;
    lines.push(format!(
        "  fluid `{}`: {}, rho0 {} kg/m^3, c0 {:.4} m/s, gamma {}, alpha {}, delta {}, surface at {} m, gravity {} m/s^2",
        built.scene.name(built.fluid),
        crate::Named::name(&s.scheme),
        s.rho0,
        s.sound_speed,
        s.gamma,
        s.alpha,
        s.delta,
        built.surface,
        s.gravity
    ));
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
    lines.push(format!(
        "  first step {dt:.3e} s (CFL {cfl}; limits: {}): about {:.0} steps to t_end = {t_end} s",
        built.scene.step_limit_names().join(", "),
        (t_end / dt).ceil()
    ));
    lines.push(if interval > 0.0 {
        format!(
            "  VTK every {interval} s: {} files per system",
            (t_end / interval).floor() as u64 + 1
        )
    } else {
        "  no VTK output".into()
    });
    let out = a.out_or(&source.name);
    let every = measurement_interval(interval, t_end);
    measurements::<T, D, K>(f, &built.scene, &out, every)?;
    lines.extend(super::measurements::describe(f, &out, every));
    Ok(lines)
}

/// `sph run SCENE.toml`: builds and runs the scene, writing the VTK series, `energy.csv`
/// and `summary.json` into `--out` (default `out/<file stem>`).
pub fn run<T: Real, const D: usize, K: Kernel>(
    source: &SceneSource,
    args: &RunArgs,
) -> Result<Summary> {
    let a = merged_flags(&source.file, args);
    let h_over_dp = a.smoothing_length.unwrap_or(1.0);
    let f = &source.file;
    let integrator = a.integrator()?;
    let cfl = a.cfl_for(integrator)?;
    let t_end = a.t_end.unwrap_or(f.t_end);
    let out = a.out_or(&source.name);
    let opts = a.options(t_end, integrator, cfl, Some((&out, t_end / 50.0)));
    let threads = a.threads()?;
    let mut settings = a.settings(Some((K::NAME, h_over_dp)), integrator, Some(cfl), t_end);
    settings.insert("scene_file".into(), source.path.display().to_string());
    let (built, stats) = a.pool()?.install(|| -> Result<_> {
        let mut built = build::<T, D, K>(source, h_over_dp)?;
        let every = measurement_interval(a.output_interval.unwrap_or(t_end / 50.0), t_end);
        let mut measured = measurements::<T, D, K>(f, &built.scene, &out, every)?;
        let stats = run_scene(&mut built.scene, &opts, StepSize::cfl(cfl), &mut measured)?;
        Ok((built, stats))
    })?;
    let mut s = crate::summary::summary(&built.scene, &stats, threads, &settings, opts.backend);
    s.insert("scene".into(), json!(source.name));
    s.insert(
        "fluid_particles".into(),
        json!(built.scene.system(built.fluid).len()),
    );
    s.insert(
        "wall_particles".into(),
        json!(built.scene.system(built.wall).len()),
    );
    crate::summary::write(&out.join("summary.json"), &s)?;
    crate::examples::report_speed(&s, &out);
    Ok(s)
}

/// The measurements' default interval: the output interval, or t_end / 50 without output.
fn measurement_interval(output_interval: f64, t_end: f64) -> f64 {
    if output_interval > 0.0 {
        output_interval
    } else {
        t_end / 50.0
    }
}
