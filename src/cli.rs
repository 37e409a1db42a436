//! Flags shared by the examples, and the dispatch from flags to a monomorphised run
//! (precision x kernel).

use crate::examples::Settings;
use crate::integrators::{Backend, Integrator};
use crate::scenes::cases::RunOptions;
use crate::scenes::fluid::{FlowModel, PhysicalViscosity};
use crate::scenes::tank::{DensityDiffusion, DensityModel, Scheme, TankSetup, WallModel};
use crate::vtk::VtkFormat;
use crate::{input, Named, Result};
use clap::builder::TypedValueParser;
use clap::{Args, ValueEnum};
use std::path::PathBuf;

/// The name `--help` gives a value of a flag (`wendland-c2`, `f64`).
pub fn value_name<E: ValueEnum>(e: &E) -> String {
    e.to_possible_value()
        .map(|v| v.get_name().to_string())
        .unwrap_or_default()
}

/// A number as the settings record it: the shortest text that reads back as the same f64.
pub fn number(v: f64) -> String {
    format!("{v}")
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum Precision {
    F64,
    F32,
}

/// A smoothing kernel by name, for flags and scene files (`wendland-c2`, ...).
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum, serde::Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum KernelChoice {
    WendlandC2,
    WendlandC4,
    CubicSpline,
    QuinticSpline,
}

/// A flag's value by name (`Named`: a backend, an integrator, a method's option): clap
/// checks it, lists the names in `--help` (the first name of each value; the others are
/// accepted as aliases) and names them in its error for a wrong one.
pub fn named<T: Named>() -> impl clap::builder::TypedValueParser<Value = T> {
    let values = T::NAMES.iter().enumerate().map(|(i, (name, v))| {
        let alias = T::NAMES[..i].iter().any(|(_, w)| w == v);
        clap::builder::PossibleValue::new(*name).hide(alias)
    });
    clap::builder::PossibleValuesParser::new(values).map(|s| {
        T::NAMES
            .iter()
            .find(|(n, _)| *n == s)
            .expect("clap checked the name")
            .1
    })
}

/// The flags every example shares: where and how to run, and what to write.
#[derive(Clone, Debug, Args)]
pub struct RunArgs {
    /// Simulated time in seconds [default: the case's own].
    #[arg(long)]
    pub t_end: Option<f64>,
    /// Output folder (VTK series, CSV, summary.json).
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Worker threads [default: all cores].
    #[arg(long)]
    pub threads: Option<usize>,
    /// Floating-point precision [default: f64 on the CPU, f32 on the GPU].
    #[arg(long, value_enum)]
    pub precision: Option<Precision>,
    #[arg(long, value_parser = named::<Backend>(), default_value = "cpu")]
    pub backend: Backend,
    /// Smoothing kernel [default: the case's own].
    #[arg(long, value_enum)]
    pub kernel: Option<KernelChoice>,
    /// Smoothing length over particle spacing [default: the case's own].
    #[arg(long)]
    pub smoothing_length: Option<f64>,
    /// Time integrator: ck2n54 (Carpenter-Kennedy low-storage RK4), verlet,
    /// symplectic-euler, dp54 (adaptive Dormand-Prince 5(4), CPU only) [default: the case's own].
    #[arg(long, value_parser = named::<Integrator>())]
    pub integrator: Option<Integrator>,
    /// Absolute tolerance of the adaptive integrator's local error.
    #[arg(long, default_value_t = 1e-6)]
    pub abstol: f64,
    /// Relative tolerance of the adaptive integrator's local error.
    #[arg(long, default_value_t = 1e-4)]
    pub reltol: f64,
    /// CFL number [default: 0.9 for ck2n54, 0.25 otherwise].
    #[arg(long)]
    pub cfl: Option<f64>,
    /// Seconds of simulated time between VTK outputs (0: none) [default: the case's own].
    #[arg(long)]
    pub output_interval: Option<f64>,
    /// How the `.vtu` files hold their arrays: compressed (zlib, in base64: the smallest),
    /// binary (base64), raw (the fastest to write; VTK, ParaView and meshio read it, vtkio
    /// does not), ascii (text).
    #[arg(long, value_parser = named::<VtkFormat>(), default_value = "compressed")]
    pub vtk_format: VtkFormat,
    /// No progress bar (and no expectation from the shipped accuracy-cost study).
    #[arg(long)]
    pub quiet: bool,
    /// Stop with an error once the run has taken this many seconds of wall time.
    #[arg(long)]
    pub wall_limit: Option<f64>,
    /// The crawl guard: stop with an error once the step size falls below this fraction
    /// of the first step (0: never).
    #[arg(long, default_value_t = sph_runtime::scene::DEFAULT_STEP_FLOOR, value_parser = step_floor)]
    pub step_floor: f64,
    /// Run verlet or symplectic-euler even for a fluid whose density (WCSPH with the
    /// continuity equation) or pressure (EDAC) they would kick with its velocity, which
    /// makes sound waves grow: for throughput measurements over a few hundred steps, or
    /// strongly viscous flows.
    #[arg(long)]
    pub force_integrator: bool,
    /// Write a checkpoint (`checkpoint.sph`, all the state a run needs to continue) into
    /// the output folder every this many seconds of simulated time, and at the end; each
    /// replaces the last once it is complete.
    #[arg(long, value_name = "SECONDS")]
    pub checkpoint_interval: Option<f64>,
    /// Continue from a checkpoint (the file, or the output folder holding it) to the end
    /// time, with the flags of the run that wrote it; the VTK series goes on from there.
    #[arg(long, value_name = "PATH")]
    pub restart: Option<PathBuf>,
}

/// `--step-floor`: a fraction of the first step, from 0 (no guard) up to, not including, 1.
fn step_floor(s: &str) -> std::result::Result<f64, String> {
    let v: f64 = s.parse().map_err(|e| format!("{e}"))?;
    if (0.0..1.0).contains(&v) {
        Ok(v)
    } else {
        Err(format!(
            "the floor is a fraction of the first step, from 0 (no guard) to below 1; got {v}"
        ))
    }
}

/// The density diffusion that runs (none for a zero delta) and, where one does, its delta.
pub fn insert_diffusion_settings(s: &mut Settings, diffusion: DensityDiffusion, delta: f64) {
    let diffusion = diffusion.unless_zero(delta);
    s.insert("diffusion".into(), diffusion.name().into());
    if diffusion != DensityDiffusion::None {
        s.insert("delta".into(), number(delta));
    }
}

/// The flags of the tank examples (hydrostatic column, dam break).
#[derive(Clone, Debug, Args)]
pub struct TankArgs {
    /// Fluid particles across the column height.
    #[arg(long, default_value_t = 40)]
    pub particles_per_height: usize,
    /// Scheme: wcsph (Tait equation of state) or edac (pressure evolution, summation density).
    #[arg(long, value_parser = named::<Scheme>(), default_value = "wcsph")]
    pub scheme: Scheme,
    /// Density (WCSPH): continuity or summation.
    #[arg(long, value_parser = named::<DensityModel>(), default_value = "continuity")]
    pub density: DensityModel,
    /// Density diffusion (WCSPH): molteni-colagrossi, antuono or none [default: the case's own].
    #[arg(long, value_parser = named::<DensityDiffusion>())]
    pub diffusion: Option<DensityDiffusion>,
    /// Density diffusion coefficient delta.
    #[arg(long, default_value_t = 0.1)]
    pub delta: f64,
    /// Monaghan artificial viscosity alpha (0 removes the term).
    #[arg(long, default_value_t = 0.02)]
    pub alpha: f64,
    /// Walls: dummy (Adami's extrapolated pressure, 4 layers) or repulsive (Monaghan &
    /// Kajtar's single layer, free-slip).
    #[arg(long, value_parser = named::<WallModel>(), default_value = "dummy")]
    pub walls: WallModel,
    /// Repulsive walls: fluid spacing / wall spacing (Monaghan & Kajtar's beta).
    #[arg(long, default_value_t = 3.0)]
    pub wall_spacing_ratio: f64,
    /// Particle shifting (Sun et al. 2017) with free-surface detection: on or off.
    #[arg(long, value_parser = named::<bool>(), default_value = "off", action = clap::ArgAction::Set)]
    pub shifting: bool,
    #[command(flatten)]
    pub run: RunArgs,
}

impl TankArgs {
    /// The tank's settings after `apply`: resolution and fluid model (the density model
    /// and diffusion only for WCSPH, which alone uses them).
    pub fn add_settings(&self, setup: &TankSetup, s: &mut Settings) {
        s.insert(
            "particles_per_height".into(),
            self.particles_per_height.to_string(),
        );
        s.insert("scheme".into(), setup.scheme.name().into());
        if setup.scheme == Scheme::Wcsph {
            s.insert("density".into(), setup.density.name().into());
            insert_diffusion_settings(s, setup.diffusion, setup.delta);
        }
        s.insert("alpha".into(), number(setup.alpha));
        // Dummy walls are the default and go unrecorded, so the study's shipped settings
        // still match.
        if setup.walls == WallModel::Repulsive {
            s.insert("walls".into(), setup.walls.name().into());
            s.insert(
                "wall_spacing_ratio".into(),
                number(setup.wall_spacing_ratio),
            );
        }
        if setup.shifting {
            s.insert("shifting".into(), setup.shifting.name().into());
        }
    }

    /// Applies the flags to a case's setup.
    pub fn apply(&self, mut s: TankSetup) -> Result<TankSetup> {
        if self.particles_per_height < 2 {
            return input(format!(
                "--particles-per-height must be at least 2, got {}",
                self.particles_per_height
            ));
        }
        s.smoothing_factor = self.run.smoothing_length.unwrap_or(s.smoothing_factor);
        s.alpha = self.alpha;
        s.delta = self.delta;
        s.scheme = self.scheme;
        s.density = self.density;
        s.walls = self.walls;
        s.wall_spacing_ratio = self.wall_spacing_ratio;
        s.shifting = self.shifting;
        if let Some(d) = self.diffusion {
            s.diffusion = d;
        }
        Ok(s)
    }
}

impl RunArgs {
    /// The settings every example shares, resolved: the kernel and h / dp (`None` for a
    /// scene without a kernel), the integrator (with its tolerances when adaptive), the CFL
    /// number (`None` where the step does not follow one), precision, backend, end time.
    pub fn settings(
        &self,
        kernel: Option<(&str, f64)>,
        integrator: Integrator,
        cfl: Option<f64>,
        t_end: f64,
    ) -> Settings {
        let mut s = Settings::new();
        if let Some((k, h)) = kernel {
            s.insert("kernel".into(), k.into());
            s.insert("h_over_dp".into(), number(h));
        }
        s.insert("integrator".into(), integrator.name().into());
        if let Integrator::DormandPrince54(tol) = integrator {
            s.insert("abstol".into(), number(tol.abs));
            s.insert("reltol".into(), number(tol.rel));
        } else if let Some(cfl) = cfl {
            s.insert("cfl".into(), number(cfl));
        }
        s.insert("precision".into(), value_name(&self.precision()));
        s.insert("backend".into(), self.backend.name().into());
        s.insert("t_end".into(), number(t_end));
        s
    }

    /// The run options the flags give: VTK into `out` (when given) every
    /// `--output-interval` seconds, `default_interval` where the flag is absent.
    pub fn options(
        &self,
        t_end: f64,
        integrator: Integrator,
        cfl: f64,
        out: Option<(&std::path::Path, f64)>,
    ) -> RunOptions {
        RunOptions {
            t_end,
            integrator,
            cfl,
            vtk: out.map(|(dir, default_interval)| {
                (
                    dir.to_path_buf(),
                    self.output_interval.unwrap_or(default_interval),
                )
            }),
            vtk_format: self.vtk_format,
            quiet: self.quiet,
            backend: self.backend(),
            wall_limit: self.wall_limit,
            step_floor: self.step_floor,
            force_integrator: self.force_integrator,
            checkpoint: self.checkpoint_interval.map(|every| {
                let dir = out.map(|(dir, _)| dir.to_path_buf());
                (
                    dir.or(self.out.clone()).unwrap_or_else(|| "out".into()),
                    every,
                )
            }),
            restart: self.restart.clone(),
        }
    }

    pub fn precision(&self) -> Precision {
        self.precision.unwrap_or(match self.backend {
            Backend::Cpu => Precision::F64,
            Backend::Gpu => Precision::F32,
        })
    }

    /// The output folder: `--out`, or `out/<example>`.
    pub fn out_or(&self, example: &str) -> PathBuf {
        self.out
            .clone()
            .unwrap_or_else(|| format!("out/{example}").into())
    }

    pub fn backend(&self) -> Backend {
        self.backend
    }

    /// The integrator the flags name, `default` where they name none (dp54 with the
    /// tolerances of `--abstol` and `--reltol`).
    pub fn integrator_or(&self, default: Integrator) -> Result<Integrator> {
        match self.integrator.unwrap_or(default) {
            Integrator::DormandPrince54(_) => {
                for (name, v) in [("abstol", self.abstol), ("reltol", self.reltol)] {
                    if !(v > 0.0 && v.is_finite()) {
                        return input(format!("--{name} must be positive, got {v}"));
                    }
                }
                Ok(Integrator::DormandPrince54(crate::adaptive::Tolerances {
                    abs: self.abstol,
                    rel: self.reltol,
                }))
            }
            other => Ok(other),
        }
    }

    /// The integrator the flags name (Carpenter-Kennedy 2N54 by default).
    pub fn integrator(&self) -> Result<Integrator> {
        self.integrator_or(Integrator::CarpenterKennedy2N54)
    }

    pub fn cfl(&self) -> Result<f64> {
        self.cfl_for(self.integrator()?)
    }

    /// The CFL number, or the integrator's default.
    pub fn cfl_for(&self, integrator: Integrator) -> Result<f64> {
        let cfl = self.cfl.unwrap_or(integrator.default_cfl());
        if !(cfl > 0.0 && cfl.is_finite()) {
            return input(format!("--cfl must be positive, got {cfl}"));
        }
        Ok(cfl)
    }

    pub fn threads(&self) -> Result<usize> {
        match self.threads {
            Some(0) => input("--threads must be at least 1"),
            Some(n) => Ok(n),
            None => Ok(std::thread::available_parallelism()
                .map(|n| n.get())
                .unwrap_or(1)),
        }
    }

    /// A thread pool of the requested size (local, so tests can run several sizes).
    pub fn pool(&self) -> Result<rayon_pool::ThreadPool> {
        rayon_pool::ThreadPoolBuilder::new()
            .num_threads(self.threads()?)
            .build()
            .map_err(|e| {
                crate::Error::Input(format!(
                    "cannot start {} threads: {e}",
                    self.threads().unwrap_or(0)
                ))
            })
    }
}

/// The flags of the viscous examples (Taylor-Green vortex, cavity): resolution, Reynolds
/// number and the flow model.
#[derive(Clone, Debug, Args)]
pub struct FlowArgs {
    /// Particles along each side of the unit square.
    #[arg(long, default_value_t = 50)]
    pub particles_per_side: usize,
    /// Reynolds number U L / nu.
    #[arg(long, default_value_t = 100.0)]
    pub reynolds: f64,
    #[command(flatten)]
    pub model: FlowModelArgs,
}

/// The flow-model flags of every viscous example.
#[derive(Clone, Debug, Args)]
pub struct FlowModelArgs {
    /// Scheme: edac or wcsph.
    #[arg(long, value_parser = named::<Scheme>(), default_value = "edac")]
    pub scheme: Scheme,
    /// Physical viscosity: adami or morris.
    #[arg(long, value_parser = named::<PhysicalViscosity>(), default_value = "adami")]
    pub viscosity: PhysicalViscosity,
    /// The transport-velocity formulation (Adami et al. 2013): on or off.
    #[arg(long, value_parser = named::<bool>(), default_value = "on", action = clap::ArgAction::Set)]
    pub transport_velocity: bool,
    /// Particle shifting (Sun et al. 2017), a drift down the particles' concentration
    /// gradient that keeps their distribution uniform: on or off.
    #[arg(long, value_parser = named::<bool>(), default_value = "off", action = clap::ArgAction::Set)]
    pub shifting: bool,
    /// EDAC: subtract the neighbours' average pressure in the pressure gradient: on or off.
    #[arg(long, value_parser = named::<bool>(), default_value = "on", action = clap::ArgAction::Set)]
    pub average_pressure: bool,
    /// EDAC pressure damping alpha (nu_edac = alpha h c0 / 8).
    #[arg(long, default_value_t = 0.5)]
    pub edac_alpha: f64,
}

impl FlowModelArgs {
    pub fn parse(&self) -> Result<FlowModel> {
        let viscosity = self.viscosity;
        if viscosity == PhysicalViscosity::None {
            return input("a viscous flow needs a viscosity: adami or morris");
        }
        Ok(FlowModel {
            scheme: self.scheme,
            viscosity,
            transport_velocity: self.transport_velocity,
            shifting: self.shifting,
            average_pressure: self.average_pressure,
            edac_alpha: self.edac_alpha,
        })
    }
}

/// Adds the flow model's settings (the average pressure and the EDAC damping only where
/// the scheme is EDAC, which alone uses them).
pub fn add_flow_settings(flow: &FlowModel, s: &mut Settings) {
    s.insert("scheme".into(), flow.scheme.name().into());
    s.insert("viscosity".into(), flow.viscosity.name().into());
    s.insert(
        "transport_velocity".into(),
        flow.transport_velocity.name().into(),
    );
    // Recorded only where named, so the study's shipped settings still match.
    if flow.shifting {
        s.insert("shifting".into(), flow.shifting.name().into());
    }
    if flow.scheme == Scheme::Edac {
        s.insert(
            "average_pressure".into(),
            flow.average_pressure.name().into(),
        );
        s.insert("edac_alpha".into(), number(flow.edac_alpha));
    }
}

pub use crate::rayon_pool;

/// Calls `$run::<T, K>($($arg),*)` with the precision and kernel the flags (`RunArgs`)
/// chose, the kernel `$default` (a type of `methods::kernels`, named as its `KernelChoice`)
/// where they name none. A build with debug assertions (the dev profile `cargo test`
/// compiles the library in) instantiates the default kernel only, in both precisions,
/// plus one kernel named after it with `+` (`QuinticSpline + WendlandC2`): eight copies
/// of every scene made the test build the slowest part of CI. `cargo run --release`
/// builds them all.
#[macro_export]
macro_rules! dispatch {
    ($args:expr, $default:ident, $run:ident ( $($arg:expr),* )) => {
        $crate::dispatch!($args, $default + $default, $run($($arg),*))
    };
    ($args:expr, $default:ident + $extra:ident, $run:ident ( $($arg:expr),* )) => {{
        #[allow(unused_imports)]
        use $crate::cli::{KernelChoice as Kc, Precision as P};
        #[allow(unused_imports)]
        use $crate::methods::kernels::*;
        #[cfg(debug_assertions)]
        #[allow(unreachable_patterns)]
        let result = {
            let kernel = $args.kernel.unwrap_or(Kc::$default);
            match $args.precision() {
                P::F64 if kernel == Kc::$default => $run::<f64, $default>($($arg),*),
                P::F32 if kernel == Kc::$default => $run::<f32, $default>($($arg),*),
                P::F64 if kernel == Kc::$extra => $run::<f64, $extra>($($arg),*),
                P::F32 if kernel == Kc::$extra => $run::<f32, $extra>($($arg),*),
                _ => Err($crate::Error::Input(format!(
                    "this is a debug build, which holds the default kernel ({:?}) only; \
                     build with --release to run --kernel {:?}",
                    Kc::$default, kernel
                ))),
            }
        };
        #[cfg(not(debug_assertions))]
        let result = match ($args.precision(), $args.kernel.unwrap_or(Kc::$default)) {
            (P::F64, Kc::WendlandC2) => $run::<f64, WendlandC2>($($arg),*),
            (P::F64, Kc::WendlandC4) => $run::<f64, WendlandC4>($($arg),*),
            (P::F64, Kc::CubicSpline) => $run::<f64, CubicSpline>($($arg),*),
            (P::F64, Kc::QuinticSpline) => $run::<f64, QuinticSpline>($($arg),*),
            (P::F32, Kc::WendlandC2) => $run::<f32, WendlandC2>($($arg),*),
            (P::F32, Kc::WendlandC4) => $run::<f32, WendlandC4>($($arg),*),
            (P::F32, Kc::CubicSpline) => $run::<f32, CubicSpline>($($arg),*),
            (P::F32, Kc::QuinticSpline) => $run::<f32, QuinticSpline>($($arg),*),
        };
        result
    }};
}

/// How every example ends: an error is printed as the user should read it, with exit status 1.
pub fn exit_on_error(result: Result<()>) {
    if let Err(e) = result {
        eprintln!("error: {e}");
        std::process::exit(1);
    }
}
