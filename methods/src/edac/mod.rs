//! Entropically damped artificial compressibility (Clausen 2013; in SPH, Ramachandran &
//! Puri 2019): the pressure evolves by its own equation, with a damping term that keeps it
//! smooth, instead of following the density through an equation of state; the density is
//! the kernel sum. The momentum equation, viscosities and transport velocity are the
//! shared fluid terms (`crate::fluid`).

mod average_pressure;
mod energy;
mod pressure_evolution;
mod scheme;
mod system;

pub use average_pressure::*;
pub use energy::*;
pub use pressure_evolution::*;
pub use scheme::*;
pub use system::*;
