//! Wall boundaries.

mod dummy_particles;

pub use dummy_particles::*;
