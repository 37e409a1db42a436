//! Terms every fluid shares, whatever gives its pressure (an equation of state in WCSPH,
//! an evolution equation in EDAC): the pressure gradient, viscosities, summation density,
//! the transport-velocity formulation and gravity. Each is written once for both fluid
//! types (`a: &mut (WcsphFluid, EdacFluid)`).

mod gravity;
mod pressure_gradient;
pub mod scheme;
mod step_limit;
mod summation_density;
mod transport_velocity;
mod viscosity;

pub use gravity::*;
pub use pressure_gradient::*;
pub use scheme::*;
pub use step_limit::*;
pub use summation_density::*;
pub use transport_velocity::*;
pub use viscosity::*;
