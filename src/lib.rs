//! `sph`: particle methods for multiphysics, written in a DSL that runs on the CPU (rayon)
//! and, from the same source, as WGSL kernels on the GPU.
//!
//! This facade re-exports the runtime (`Scene`, integrators, callbacks, output), the DSL
//! macros (`#[sph::system]`, `#[sph::pair]`, `#[sph::update]`, `#[sph::function]`), the
//! built-in methods (`sph::methods`), and ready scenes (`sph::scenes`) that the examples and
//! the validation tests share.

pub use sph_methods as methods;
pub use sph_runtime::*;

pub mod battery;
pub mod cli;
pub mod examples;
pub mod plot;
#[doc(hidden)]
pub use rayon as rayon_pool;
pub mod scene_file;
pub mod scenes;
pub mod study;
pub mod summary;
