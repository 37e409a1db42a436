//! Scene files: a case in TOML that `sph run` runs and `sph check` describes, with no Rust
//! to write. A file names the dimension, the particle spacing, the fluid (a method by name,
//! its material and scheme parameters, a shape to fill or a particle file), the walls (layers
//! round a shape, or a shape filled), and the run (kernel, smoothing length, integrator, end
//! time, output interval). Any key can be set from the command line (`--set fluid.c0=30`),
//! as TrixiParticles' `trixi_include(...; key = value)`. `scenes/` holds the shipped ones.
//!
//! A wrong key or value is an error naming the file, the line and the key, with the values
//! or keys allowed there (serde's `deny_unknown_fields`, through the `toml` crate's spans).

mod build;
mod flow;
mod measurements;
mod open_boundaries;
mod overrides;
mod particles;
mod periodic;
mod shapes;
mod solids;

pub use build::{build, check, merged_flags, run, BuiltScene};
pub use flow::FlowSection;
pub use measurements::{ForceSection, LineSection, ProbeSection, SurfaceSection};
pub use open_boundaries::OpenBoundarySection;
pub use periodic::{Axis, PeriodicSection};
pub use shapes::ShapeSpec;
pub use solids::{GrainSection, GrainWalls, StructureSection};

use crate::cli::KernelChoice;
use crate::cli::RunArgs;
use crate::integrators::Integrator;
use crate::scenes::tank::{DensityDiffusion, DensityModel, Scheme, WallModel};
use crate::{input, Error, Kernel, Named, Real, Result};
use serde::Deserialize;
use std::path::{Path, PathBuf};

/// A scene file's contents.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SceneFile {
    /// What the scene is, for `sph check` and the summary.
    #[serde(default)]
    pub description: String,
    /// 2 or 3.
    pub dimension: usize,
    /// The particle spacing dp, in metres.
    pub spacing: f64,
    /// Where the lattice sits: its points are at `origin + (i + 1/2) spacing` on every
    /// axis [default: the origin of coordinates].
    pub origin: Option<Vec<f64>>,
    /// The smoothing length over the spacing [default: 1].
    pub h_over_dp: Option<f64>,
    /// The smoothing kernel [default: wendland-c2].
    #[serde(default)]
    pub kernel: Option<KernelChoice>,
    /// The time integrator [default: ck2n54].
    #[serde(default, deserialize_with = "named_option")]
    pub integrator: Option<Integrator>,
    /// The CFL number [default: the integrator's].
    pub cfl: Option<f64>,
    /// Simulated time in seconds.
    pub t_end: f64,
    /// Seconds between VTK outputs (0: none) [default: t_end / 50].
    pub output_interval: Option<f64>,
    /// Gravity along -x_(D-1), in m/s^2 [default: 9.81; a `[flow]` takes `body_force`].
    pub gravity: Option<f64>,
    /// The fluid, if the scene has one.
    pub fluid: Option<FluidSection>,
    /// Or a viscous flow without a free surface (`[flow]`).
    pub flow: Option<FlowSection>,
    /// Periodic axes: what leaves the box through one face enters through the other.
    pub periodic: Option<PeriodicSection>,
    /// Any number of `[[walls]]` round the fluid: together one wall system.
    #[serde(default)]
    pub walls: Vec<WallSection>,
    /// Inflow, outflow and bidirectional zones of a `[flow]`.
    #[serde(default)]
    pub open_boundaries: Vec<OpenBoundarySection>,
    /// Elastic structures (TLSPH), alone or coupled to a `wcsph` fluid.
    #[serde(default)]
    pub structures: Vec<StructureSection>,
    /// Grains (DEM) among flat walls, alone in their scene.
    pub grains: Option<GrainSection>,
    /// Fields at points and along lines, to CSV (`[[probes]]`).
    #[serde(default)]
    pub probes: Vec<ProbeSection>,
    /// The free surface's height at stations, to CSV (`[[surface]]`).
    #[serde(default)]
    pub surface: Vec<SurfaceSection>,
    /// The fluid's force on the walls, to CSV (`[[forces]]`).
    #[serde(default)]
    pub forces: Vec<ForceSection>,
}

/// `[fluid]`: the method, the particles and the parameters (the dam break's by default).
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FluidSection {
    /// wcsph or edac.
    #[serde(deserialize_with = "named")]
    pub method: Scheme,
    /// A shape whose lattice points are the particles.
    pub geometry: Option<ShapeSpec>,
    /// Or a particle file (`.csv`, `.vtu`, `.vtp`, `.vtk`): its positions, and its fields
    /// `v` (velocities) and `p` (pressures, instead of the hydrostatic ones) where it has
    /// them.
    pub particles: Option<PathBuf>,
    #[serde(default = "water")]
    pub rho0: f64,
    /// The sound speed [default: 20 sqrt(g H), H the fluid's depth below its surface].
    pub c0: Option<f64>,
    /// The Tait exponent (WCSPH).
    #[serde(default = "one")]
    pub gamma: f64,
    /// Monaghan's artificial viscosity (0: none).
    #[serde(default = "default_alpha")]
    pub alpha: f64,
    /// The density diffusion coefficient (WCSPH; 0: none).
    #[serde(default = "default_delta")]
    pub delta: f64,
    #[serde(default = "continuity", deserialize_with = "named")]
    pub density: DensityModel,
    #[serde(default = "molteni_colagrossi", deserialize_with = "named")]
    pub diffusion: DensityDiffusion,
    /// EDAC's pressure damping, nu_edac = edac_alpha h c0 / 8.
    #[serde(default = "half")]
    pub edac_alpha: f64,
    /// Particle shifting with free-surface detection.
    #[serde(default)]
    pub shifting: bool,
    /// The height of the free surface the initial pressure is hydrostatic below
    /// [default: the top of the fluid's shape, or of its particles plus dp / 2].
    pub surface: Option<f64>,
}

/// `[[walls]]`: dummy-particle walls, `layers` of them round a shape (`around`: the space
/// the fluid may take, a tank's inside), or a shape filled (`solid`: an obstacle, or a
/// tank's walls as the difference of two boxes, with square corners). Or, with `model =
/// "repulsive"`, Monaghan & Kajtar's single layer on the floor and sides of a box
/// (`around = { box = ... }`), `spacing_ratio` wall particles per fluid spacing.
#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct WallSection {
    pub around: Option<ShapeSpec>,
    /// Dummy walls round a shape: how many layers [default: 4].
    pub layers: Option<usize>,
    pub solid: Option<ShapeSpec>,
    /// dummy or repulsive; every `[[walls]]` of a scene has the same.
    #[serde(default = "dummy", deserialize_with = "named")]
    pub model: WallModel,
    /// Repulsive walls: fluid spacing / wall spacing (Monaghan & Kajtar's beta) [default:
    /// 3].
    pub spacing_ratio: Option<f64>,
    /// The walls' velocity, in a `[flow]` (whose walls are no-slip): the velocity the
    /// fluid sticks to, the particles staying in place (a lid that slides along itself)
    /// [default: at rest].
    pub velocity: Option<Vec<f64>>,
}

impl SceneFile {
    /// Gravity, in m/s^2 (9.81 where the file gives none).
    pub fn gravity(&self) -> f64 {
        self.gravity.unwrap_or(9.81)
    }
}

fn one() -> f64 {
    1.0
}
fn half() -> f64 {
    0.5
}
fn dummy() -> WallModel {
    WallModel::Dummy
}
fn water() -> f64 {
    1000.0
}
fn default_alpha() -> f64 {
    0.02
}
fn default_delta() -> f64 {
    0.1
}
fn continuity() -> DensityModel {
    DensityModel::Continuity
}
fn molteni_colagrossi() -> DensityDiffusion {
    DensityDiffusion::MolteniColagrossi
}

/// The names of a choice, each value once (its first name).
pub fn names<N: Named>() -> String {
    let mut seen: Vec<N> = Vec::new();
    let mut out = Vec::new();
    for (name, v) in N::NAMES {
        if !seen.contains(v) {
            seen.push(*v);
            out.push(format!("`{name}`"));
        }
    }
    out.join(", ")
}

/// A `Named` choice from its name in a file; a wrong name is an error that lists the right
/// ones (the file's line comes with it).
fn named<'de, D: serde::Deserializer<'de>, N: Named>(d: D) -> std::result::Result<N, D::Error> {
    let s = String::deserialize(d)?;
    N::NAMES
        .iter()
        .find(|(n, _)| *n == s)
        .map(|(_, v)| *v)
        .ok_or_else(|| {
            serde::de::Error::custom(format!(
                "unknown value `{s}`, expected one of {}",
                names::<N>()
            ))
        })
}

fn named_option<'de, D: serde::Deserializer<'de>, N: Named>(
    d: D,
) -> std::result::Result<Option<N>, D::Error> {
    named(d).map(Some)
}

/// A scene file as read: its contents with the command line's `--set`s applied, where it
/// is (shapes' and particles' files are relative to its folder) and its name (the file's
/// stem: the default output folder is `out/<name>`).
#[derive(Clone, Debug)]
pub struct SceneSource {
    pub file: SceneFile,
    pub path: PathBuf,
    pub dir: PathBuf,
    pub name: String,
}

impl SceneSource {
    /// Reads and checks `path`, then applies `sets` (each `KEY=VALUE`, the key dotted:
    /// `fluid.c0=30`, `walls.0.layers=3`; the value as TOML writes it, or a bare word).
    pub fn load(path: &Path, sets: &[String]) -> Result<Self> {
        let shown = path.display().to_string();
        let text = std::fs::read_to_string(path).map_err(|e| Error::Io(shown.clone(), e))?;
        Self::parse(&text, path, sets)
    }

    /// As `load`, from the file's text.
    pub fn parse(text: &str, path: &Path, sets: &[String]) -> Result<Self> {
        let shown = path.display().to_string();
        let located = |e: toml::de::Error| Error::Input(format!("{shown}: {e}"));
        let file: SceneFile = if sets.is_empty() {
            toml::from_str(text).map_err(located)?
        } else {
            // The sets may add a key the file lacks or mend a value, so they go in first;
            // where the result is wrong and the file alone is wrong too, the file's error
            // (with its line) is the one to show.
            let mut root = toml::Value::Table(toml::from_str(text).map_err(located)?);
            for set in sets {
                overrides::apply(&mut root, set)?;
            }
            match SceneFile::deserialize(root) {
                Ok(file) => file,
                Err(e) => {
                    if let Err(own) = toml::from_str::<SceneFile>(text) {
                        return Err(located(own));
                    }
                    return input(format!(
                        "{shown} with --set {}: {}",
                        sets.join(" --set "),
                        e.message()
                    ));
                }
            }
        };
        check_numbers(&file).map_err(|e| Error::Input(format!("{shown}: {e}")))?;
        Ok(SceneSource {
            file,
            path: path.to_path_buf(),
            dir: path.parent().map(Path::to_path_buf).unwrap_or_default(),
            name: path
                .file_stem()
                .map_or("scene".into(), |s| s.to_string_lossy().into_owned()),
        })
    }
}

/// The checks serde cannot make: the dimension, positive sizes and times, and which parts
/// a scene may hold together.
fn check_numbers(f: &SceneFile) -> Result<()> {
    if !(f.dimension == 2 || f.dimension == 3) {
        return input(format!("`dimension` must be 2 or 3, got {}", f.dimension));
    }
    if let Some(o) = &f.origin {
        if o.len() != f.dimension || o.iter().any(|v| !v.is_finite()) {
            return input(format!(
                "`origin` must be {} finite coordinates, got {o:?}",
                f.dimension
            ));
        }
    }
    positive(&[
        ("spacing", Some(f.spacing)),
        ("h_over_dp", f.h_over_dp),
        ("cfl", f.cfl),
    ])?;
    at_least_zero(&[
        ("t_end", Some(f.t_end)),
        ("gravity", f.gravity),
        ("output_interval", f.output_interval),
    ])?;
    if f.fluid.is_none() && f.flow.is_none() && f.structures.is_empty() && f.grains.is_none() {
        return input(
            "the scene holds nothing: give it a [fluid], [flow], [[structures]] or [grains] section",
        );
    }
    if let Some(p) = &f.periodic {
        p.check(f.dimension)?;
        // A solid's deformation gradient and its fixed neighbour lists see no periodic
        // images: a structure astride a face would tear.
        if !f.structures.is_empty() {
            return input(
                "`periodic` and [[structures]] share no scene yet: a structure's deformation \
                 gradient sees no periodic images; leave `periodic` out",
            );
        }
    }
    if let Some(fl) = &f.flow {
        if f.fluid.is_some() {
            return input(
                "a scene holds a [fluid] (with a free surface, under gravity) or a [flow] (viscous, \
                 without a free surface), not both",
            );
        }
        if f.gravity.is_some() {
            return input(
                "`gravity` does not apply to a [flow]: give its body force per unit mass as \
                 `flow.body_force = [...]`",
            );
        }
        if !f.surface.is_empty() {
            return input(
                "[[surface]] measures a free surface's height, and a [flow] has none: leave it \
                 out (a field along a line is a [[probes]] entry's `lines`)",
            );
        }
        fl.check(f.dimension)?;
        if f.open_boundaries.is_empty() && fl.open_boundary_model.is_some() {
            return input(
                "`flow.open_boundary_model` is the [[open_boundaries]]' model: the scene has none; \
                 leave it out",
            );
        }
        if !f.open_boundaries.is_empty() && fl.shifting {
            return input(
                "`flow.shifting` and [[open_boundaries]] share no scene yet: the shifting does not \
                 see the zone particles; leave `shifting` out",
            );
        }
    }
    if !f.open_boundaries.is_empty() && f.flow.is_none() {
        return input(
            "[[open_boundaries]] belong to a [flow] (viscous, without a free surface): give the \
             scene a [flow] section",
        );
    }
    let mut zone_names: Vec<String> = Vec::new();
    for (i, b) in f.open_boundaries.iter().enumerate() {
        b.check(f.dimension, i)?;
        let name = b.system_name();
        if ["fluid", "wall"].contains(&name.as_str()) || zone_names.contains(&name) {
            return input(format!(
                "[[open_boundaries]] number {}: the name `{name}` is taken (by the fluid, its \
                 walls or another zone): give each zone a `name` of its own",
                i + 1
            ));
        }
        zone_names.push(name);
    }
    if let Some(fl) = &f.fluid {
        positive(&[
            ("fluid.rho0", Some(fl.rho0)),
            ("fluid.gamma", Some(fl.gamma)),
            ("fluid.c0", fl.c0),
        ])?;
        at_least_zero(&[
            ("fluid.alpha", Some(fl.alpha)),
            ("fluid.delta", Some(fl.delta)),
            ("fluid.edac_alpha", Some(fl.edac_alpha)),
        ])?;
        one_source("[fluid]", &fl.geometry, &fl.particles)?;
    } else if !f.walls.is_empty() && f.flow.is_none() {
        return input(
            "[[walls]] hold a fluid in: without a [fluid] or a [flow] they have nothing to act \
             on (grains take their walls in [grains.walls])",
        );
    }
    for (i, w) in f.walls.iter().enumerate() {
        let n = i + 1;
        if w.around.is_some() == w.solid.is_some() {
            return input(format!(
                "[[walls]] number {n} needs one of `around` (layers round a shape) or `solid` (a shape filled)"
            ));
        }
        if w.model != f.walls[0].model {
            return input(format!(
                "[[walls]] number {n} is `{}` and number 1 `{}`: the walls of a scene are one \
                 system, of one model",
                w.model.name(),
                f.walls[0].model.name()
            ));
        }
        if let Some(v) = &w.velocity {
            if f.flow.is_none() {
                return input(format!(
                    "[[walls]] number {n}: walls move in a [flow] only, whose walls are no-slip \
                     (a [fluid]'s slip); leave `velocity` out"
                ));
            }
            if v.len() != f.dimension || v.iter().any(|c| !c.is_finite()) {
                return input(format!(
                    "[[walls]] number {n}: `velocity` must be {} finite components, got {v:?}",
                    f.dimension
                ));
            }
        }
        // A key of another kind of wall would be silently unused.
        if w.layers.is_some() && !(w.model == WallModel::Dummy && w.around.is_some()) {
            return input(format!(
                "[[walls]] number {n}: `layers` counts the dummy layers round an `around` shape; \
                 a `solid` is filled and a repulsive wall is one layer: leave it out"
            ));
        }
        if w.spacing_ratio.is_some() && w.model != WallModel::Repulsive {
            return input(format!(
                "[[walls]] number {n}: `spacing_ratio` is a repulsive wall's; dummy walls sit on \
                 the fluid's lattice: leave it out (or set `model = \"repulsive\"`)"
            ));
        }
        if w.model == WallModel::Repulsive && f.flow.is_some() {
            return input(format!(
                "[[walls]] number {n}: a [flow]'s walls are dummy particles (no-slip); leave \
                 `model` out or set it to \"dummy\""
            ));
        }
        if w.model == WallModel::Repulsive && !matches!(w.around, Some(ShapeSpec::Cuboid { .. })) {
            return input(format!(
                "[[walls]] number {n}: repulsive walls stand on the floor and sides of a box, \
                 `around = {{ box = {{ lower = [...], upper = [...] }} }}`; for other shapes use \
                 `model = \"dummy\"`"
            ));
        }
    }
    if f.walls
        .iter()
        .filter(|w| w.model == WallModel::Repulsive)
        .count()
        > 1
    {
        return input("repulsive walls: one [[walls]] section, the box's floor and sides");
    }
    let mut names: Vec<String> = Vec::new();
    for (i, s) in f.structures.iter().enumerate() {
        let name = s.system_name(i, f.structures.len());
        if ["fluid", "wall", "grains", "walls"].contains(&name.as_str()) || names.contains(&name) {
            return input(format!(
                "[[structures]] number {}: the name `{name}` is taken (by the fluid, its walls \
                 or another structure): give each structure a name of its own",
                i + 1
            ));
        }
        names.push(name);
        if f.flow.is_some() {
            return input(
                "structures couple to a `wcsph` [fluid], not yet to a [flow]: give the scene a \
                 [fluid] with `method = \"wcsph\"`",
            );
        }
        if let Some(fl) = &f.fluid {
            if fl.density == DensityModel::Summation || fl.shifting {
                return input(
                    "structures couple to a fluid of continuity density without shifting: the \
                     summation density and the free-surface detection see the walls only; set \
                     `fluid.density = \"continuity\"` and `fluid.shifting = false`",
                );
            }
        }
        let key = |k: &str| format!("structures.{i}.{k}");
        let (density, young, hourglass) = (key("density"), key("young"), key("hourglass"));
        let (spacing, h_over_dp, damping) = (key("spacing"), key("h_over_dp"), key("damping"));
        positive(&[
            (&density, Some(s.density)),
            (&young, Some(s.young)),
            (&spacing, s.spacing),
            (&h_over_dp, s.h_over_dp),
        ])?;
        at_least_zero(&[(&hourglass, Some(s.hourglass)), (&damping, Some(s.damping))])?;
        one_source(
            &format!("[[structures]] number {}", i + 1),
            &s.geometry,
            &s.particles,
        )?;
    }
    if let Some(g) = &f.grains {
        if f.fluid.is_some() || f.flow.is_some() || !f.structures.is_empty() {
            return input(
                "[grains] share no scene with a fluid or structures yet: the grains' neighbour \
                 search reaches a grain's diameter, the SPH systems' a kernel's support",
            );
        }
        if f.periodic.is_some() {
            return input(
                "[grains] have flat walls, not periodic faces: leave `periodic` out of a granular scene",
            );
        }
        if f.kernel.is_some() || f.h_over_dp.is_some() || f.cfl.is_some() {
            return input(
                "`kernel`, `h_over_dp` and `cfl` do not apply to [grains]: DEM has no smoothing \
                 kernel, and its step is the contact time over `grains.steps_per_contact`",
            );
        }
        positive(&[
            ("grains.density", Some(g.density)),
            ("grains.radius", g.radius),
        ])?;
        one_source("[grains]", &g.geometry, &g.particles)?;
    }
    Ok(())
}

/// Each `(key, value)` given must be a positive number.
fn positive<S: AsRef<str>>(values: &[(S, Option<f64>)]) -> Result<()> {
    for (key, v) in values {
        if let Some(v) = v {
            if !(*v > 0.0 && v.is_finite()) {
                let key = key.as_ref();
                return input(format!("`{key}` must be a positive number, got {v}"));
            }
        }
    }
    Ok(())
}

/// Each `(key, value)` given must be zero or positive.
fn at_least_zero<S: AsRef<str>>(values: &[(S, Option<f64>)]) -> Result<()> {
    for (key, v) in values {
        if let Some(v) = v {
            if !(*v >= 0.0 && v.is_finite()) {
                let key = key.as_ref();
                return input(format!("`{key}` must be zero or positive, got {v}"));
            }
        }
    }
    Ok(())
}

/// A part's particles come from a shape or a file, one of the two.
fn one_source<A, B>(part: &str, geometry: &Option<A>, particles: &Option<B>) -> Result<()> {
    match (geometry, particles) {
        (Some(_), Some(_)) => input(format!(
            "{part} takes `geometry` (a shape to fill) or `particles` (a file), not both"
        )),
        (None, None) => input(format!(
            "{part} needs `geometry` (a shape to fill) or `particles` (a particle file)"
        )),
        _ => Ok(()),
    }
}

/// `sph run FILE` (or, with `check_only`, `sph check FILE`, whose lines it returns): the
/// scene in the file's dimension, the precision and kernel the flags or the file name.
pub fn execute(source: &SceneSource, args: &RunArgs, check_only: bool) -> Result<Vec<String>> {
    // The merged flags pick the precision and kernel; the run resolves the rest itself,
    // from the command line's own flags (a granular scene refuses a kernel given there).
    let merged = merged_flags(&source.file, args);
    crate::dispatch!(merged, WendlandC2, run_or_check(source, args, check_only))
}

fn run_or_check<T: Real, K: Kernel>(
    source: &SceneSource,
    args: &RunArgs,
    check_only: bool,
) -> Result<Vec<String>> {
    match (source.file.dimension, check_only) {
        (2, true) => check::<T, 2, K>(source, args),
        (3, true) => check::<T, 3, K>(source, args),
        (2, false) => run::<T, 2, K>(source, args).map(|_| Vec::new()),
        _ => run::<T, 3, K>(source, args).map(|_| Vec::new()),
    }
}
