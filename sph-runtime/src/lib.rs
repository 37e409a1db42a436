//! The runtime of the `sph` DSL: storage, neighbour search, integrators, callbacks, output,
//! and the composition of the generated WGSL. Methods (in `sph-methods`) are written in the
//! DSL only; everything that loops, allocates or talks to the machine lives here.

pub mod callbacks;
pub mod checkpoint;
pub mod cpu;
pub use cpu::adaptive;
pub mod driver;
pub mod dsl;
pub mod energy;
pub mod error;
pub mod field_names;
pub mod geometry;
#[cfg(feature = "gpu")]
pub mod gpu;
pub mod integrators;
pub mod kernel;
pub mod maths;
pub mod neighbors;
pub mod open_boundary;
pub mod periodic;
pub mod probes;
pub mod scene;
pub mod setups;
pub mod storage;
pub mod system;
pub mod vtk;
pub mod wgsl;

pub use error::{input, Error, Result};
pub use field_names::{Accumulates, Ch, ContactAccumulates, ContactState, Field, FieldPlace};
pub use kernel::{Kernel, KernelVisitor, Mixed};
pub use scene::{Handle, Scene};
pub use sph_macros::{field_group, function, law, pair, step_limit, system, update};
pub use system::{
    FieldData, FieldDataMut, FieldInfo, FieldKind, FieldMask, HasReference, InitialPair, Law, Pair,
    PairAt, PairPoint, PairTerm, ParticleSystem, Role, Step, StepLimitTerm, TermInfo, UpdateTerm,
    WgslFunction, PAIR_BATCH,
};

/// A choice with names (a backend, an integrator, a method's option), for flags and
/// files: the facade's command lines parse them from `NAMES` (clap lists them in `--help`
/// and in its errors), and summaries write `name()`.
pub trait Named: Copy + PartialEq + Send + Sync + 'static {
    /// Every name and what it stands for; the first name of a value is its own.
    const NAMES: &'static [(&'static str, Self)];
    fn name(&self) -> &'static str {
        Self::NAMES
            .iter()
            .find(|(_, v)| v == self)
            .map_or("unnamed", |(n, _)| n)
    }
}

/// A switch, as flags and files name it.
impl Named for bool {
    const NAMES: &'static [(&'static str, Self)] = &[("on", true), ("off", false)];
}

/// A vector of the scene's dimension.
pub type Vector<T, const D: usize> = nalgebra::SVector<T, D>;
/// A D x D matrix.
pub type Matrix<T, const D: usize> = nalgebra::SMatrix<T, D, D>;

/// The floating-point precision of a scene: `f64` (the default on the CPU) or `f32`.
pub trait Real:
    nalgebra::RealField
    + Copy
    + Send
    + Sync
    + Default
    + std::fmt::Display
    + std::fmt::Debug
    + std::fmt::LowerExp
    + 'static
{
    /// `"f64"` or `"f32"`, for summaries.
    const NAME: &'static str;
    fn of(x: f64) -> Self;
    fn f64(self) -> f64;
    /// The mark of a `#[param]` nobody set: a NaN with a payload of its own, so that a
    /// NaN set on purpose (to test the watchdog) is not taken for it.
    fn unset() -> Self;
    fn is_unset(self) -> bool;
}
const UNSET_F64: u64 = 0x7ff8_0000_0000_5e75;
const UNSET_F32: u32 = 0x7fc0_5e75;

impl Real for f64 {
    const NAME: &'static str = "f64";
    fn unset() -> Self {
        f64::from_bits(UNSET_F64)
    }
    fn is_unset(self) -> bool {
        self.to_bits() == UNSET_F64
    }
    #[inline(always)]
    fn of(x: f64) -> Self {
        x
    }
    #[inline(always)]
    fn f64(self) -> f64 {
        self
    }
}
impl Real for f32 {
    const NAME: &'static str = "f32";
    fn unset() -> Self {
        f32::from_bits(UNSET_F32)
    }
    fn is_unset(self) -> bool {
        self.to_bits() == UNSET_F32
    }
    #[inline(always)]
    fn of(x: f64) -> Self {
        x as f32
    }
    #[inline(always)]
    fn f64(self) -> f64 {
        self as f64
    }
}
