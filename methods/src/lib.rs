//! The built-in particle methods, written in the `sph` DSL only: no loops, no threads, no
//! GPU code. Each method is a folder; each concern (equation of state, continuity,
//! momentum, viscosity, ...) is a file of a few formulas a scene can name.

// The DSL's generated code names `::sph`; inside the workspace that is the runtime itself.
extern crate sph_runtime as sph;

pub mod boundary;
pub mod dem;
pub mod edac;
pub mod fluid;
pub mod kernels;
pub mod tlsph;
pub mod wcsph;
