//! The runtime of the `sph` DSL: storage, neighbour search, integrators, callbacks, output,
//! and the composition of the generated WGSL. Methods (in `sph-methods`) are written in the
//! DSL only; everything that loops, allocates or talks to the machine lives here.

pub mod adaptive;
pub mod callbacks;
pub mod dsl;
pub mod energy;
pub mod error;
#[cfg(feature = "gpu")]
pub mod gpu;
pub mod integrators;
pub mod kernel;
pub mod neighbors;
pub mod periodic;
pub mod probes;
pub mod scene;
pub mod setups;
pub mod storage;
pub mod system;
pub mod vtk;
pub mod wgsl;

pub use error::{input, Error, Result};
pub use kernel::Kernel;
pub use scene::{Handle, Scene};
pub use sph_macros::{function, pair, system, update};
pub use system::{
    FieldData, FieldDataMut, FieldInfo, FieldKind, HasReference, InitialPair, Pair, PairTerm,
    ParticleSystem, Role, UpdateTerm, WgslFunction,
};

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
}
impl Real for f64 {
    const NAME: &'static str = "f64";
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
    #[inline(always)]
    fn of(x: f64) -> Self {
        x as f32
    }
    #[inline(always)]
    fn f64(self) -> f64 {
        self as f64
    }
}
