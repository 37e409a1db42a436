//! Wall boundaries.

#[macro_use]
mod dummy_particles;
mod scheme;

pub use dummy_particles::*;
pub use scheme::*;
