//! Surface tension and its step: the continuum surface force of Morris (2000), calibrated
//! in a physical sigma (between two fluids, or on a free surface), and the cohesion and
//! curvature forces of Akinci, Akinci & Teschner (2013), whose coefficient is not a
//! physical surface tension. Each is a few terms a fluid scene names
//! (`scheme::add_surface_tension`); a scene that names none allocates none of their
//! fields. Both fluids include the fields (`Interface`).

#[macro_use]
mod interface;
mod akinci;
mod continuum_surface_force;
mod free_surface_force;
pub mod scheme;

pub use akinci::*;
pub use continuum_surface_force::*;
pub use free_surface_force::*;
pub use scheme::*;
