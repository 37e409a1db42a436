//! Discrete elements (Cundall & Strack 1979): rigid grains that touch. Each effect of a
//! contact is a pair term generic over the normal force's law (linear spring-dashpot or
//! Hertz, the `NormalForce` family), once for grain against grain and once for grain
//! against wall (their geometries read different fields): the normal force, Coulomb
//! friction (which also turns the grains; regularised, or with contact history: Cundall
//! & Strack's tangential spring), rolling resistance (regularised, or with a rolling
//! spring); and the background damping of a settling pile.

#[macro_use]
mod contact_terms;
mod contact;
mod contact_laws;
mod damping;
mod friction;
mod rolling;
mod rolling_spring;
mod scheme;
mod spring_friction;
mod step_limit;
mod system;

pub use contact::*;
pub use contact_laws::*;
pub use damping::*;
pub use friction::*;
pub use rolling::*;
pub use rolling_spring::*;
pub use scheme::*;
pub use spring_friction::*;
pub use step_limit::*;
pub use system::*;
