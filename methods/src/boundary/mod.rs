//! Wall boundaries: dummy particles (Adami et al. 2012) and repulsive particles (Monaghan &
//! Kajtar 2009).

#[macro_use]
mod dummy_particles;
mod repulsive_particles;
mod scheme;

pub use dummy_particles::*;
pub use repulsive_particles::*;
pub use scheme::*;
