//! Flags shared by the tank examples, and the dispatch from flags to a monomorphised run
//! (precision x kernel).

use crate::integrators::Integrator;
use crate::scenes::tank::{DensityDiffusion, DensityModel, TankSetup};
use crate::{input, Result};
use clap::{Args, ValueEnum};
use std::path::PathBuf;

#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum Precision {
    F64,
    F32,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum KernelChoice {
    WendlandC2,
    WendlandC4,
    CubicSpline,
    QuinticSpline,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum Backend {
    /// rayon over the CPU's cores.
    Cpu,
    /// WGSL compute kernels through wgpu (f32); lavapipe where there is no GPU.
    Gpu,
}

impl From<Backend> for crate::integrators::Backend {
    fn from(b: Backend) -> Self {
        match b {
            Backend::Cpu => Self::Cpu,
            Backend::Gpu => Self::Gpu,
        }
    }
}

#[derive(Clone, Debug, Args)]
pub struct TankArgs {
    /// Fluid particles across the column height.
    #[arg(long, default_value_t = 40)]
    pub particles_per_height: usize,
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
    #[arg(long, value_enum, default_value_t = Backend::Cpu)]
    pub backend: Backend,
    #[arg(long, value_enum, default_value_t = KernelChoice::WendlandC2)]
    pub kernel: KernelChoice,
    /// Smoothing length over particle spacing.
    #[arg(long, default_value_t = 1.0)]
    pub smoothing_length: f64,
    /// Time integrator: ck2n54 (Carpenter-Kennedy low-storage RK4), verlet, symplectic-euler.
    #[arg(long, default_value = "ck2n54")]
    pub integrator: String,
    /// CFL number [default: 0.9 for ck2n54, 0.25 otherwise].
    #[arg(long)]
    pub cfl: Option<f64>,
    /// Density: continuity or summation.
    #[arg(long, default_value = "continuity")]
    pub density: String,
    /// Density diffusion: molteni-colagrossi, antuono or none [default: the case's own].
    #[arg(long)]
    pub diffusion: Option<String>,
    /// Density diffusion coefficient delta.
    #[arg(long, default_value_t = 0.1)]
    pub delta: f64,
    /// Monaghan artificial viscosity alpha (0 removes the term).
    #[arg(long, default_value_t = 0.02)]
    pub alpha: f64,
    /// Seconds of simulated time between VTK outputs (0: none).
    #[arg(long)]
    pub output_interval: Option<f64>,
    /// No progress bar.
    #[arg(long)]
    pub quiet: bool,
}

impl TankArgs {
    /// Applies the flags to a case's setup.
    pub fn apply(&self, mut s: TankSetup) -> Result<TankSetup> {
        if self.particles_per_height < 2 {
            return input(format!(
                "--particles-per-height must be at least 2, got {}",
                self.particles_per_height
            ));
        }
        s.smoothing_factor = self.smoothing_length;
        s.alpha = self.alpha;
        s.delta = self.delta;
        s.density = match self.density.as_str() {
            "continuity" => DensityModel::Continuity,
            "summation" => DensityModel::Summation,
            other => {
                return input(format!(
                    "unknown --density `{other}`: use continuity or summation"
                ))
            }
        };
        if let Some(d) = &self.diffusion {
            s.diffusion = DensityDiffusion::parse(d)?;
        }
        Ok(s)
    }

    pub fn precision(&self) -> Precision {
        self.precision.unwrap_or(match self.backend {
            Backend::Cpu => Precision::F64,
            Backend::Gpu => Precision::F32,
        })
    }

    pub fn backend(&self) -> crate::integrators::Backend {
        self.backend.into()
    }

    pub fn integrator(&self) -> Result<Integrator> {
        Integrator::parse(&self.integrator)
    }

    pub fn cfl(&self) -> Result<f64> {
        let cfl = self.cfl.unwrap_or(self.integrator()?.default_cfl());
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

pub use crate::rayon_pool;

/// Calls `$run::<T, K>($($arg),*)` with the precision and kernel the flags chose.
#[macro_export]
macro_rules! dispatch {
    ($args:expr, $run:ident ( $($arg:expr),* )) => {{
        use $crate::cli::{KernelChoice as Kc, Precision as P};
        use $crate::methods::kernels::*;
        match ($args.precision(), $args.kernel) {
            (P::F64, Kc::WendlandC2) => $run::<f64, WendlandC2>($($arg),*),
            (P::F64, Kc::WendlandC4) => $run::<f64, WendlandC4>($($arg),*),
            (P::F64, Kc::CubicSpline) => $run::<f64, CubicSpline>($($arg),*),
            (P::F64, Kc::QuinticSpline) => $run::<f64, QuinticSpline>($($arg),*),
            (P::F32, Kc::WendlandC2) => $run::<f32, WendlandC2>($($arg),*),
            (P::F32, Kc::WendlandC4) => $run::<f32, WendlandC4>($($arg),*),
            (P::F32, Kc::CubicSpline) => $run::<f32, CubicSpline>($($arg),*),
            (P::F32, Kc::QuinticSpline) => $run::<f32, QuinticSpline>($($arg),*),
        }
    }};
}

/// How every example ends: an error is printed as the user should read it, with exit status 1.
pub fn exit_on_error(result: Result<()>) {
    if let Err(e) = result {
        eprintln!("error: {e}");
        std::process::exit(1);
    }
}
