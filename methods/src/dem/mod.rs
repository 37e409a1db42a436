//! Discrete elements (Cundall & Strack 1979): rigid grains that touch. Each contact law
//! is a pair term a scene names, once for grain against grain and once for grain against
//! wall: the normal force (linear spring-dashpot or Hertz), Coulomb friction (which also
//! turns the grains), rolling resistance, and the background damping of a settling pile.

mod contact_laws;
mod damping;
mod friction;
mod hertz;
mod linear;
mod rolling;
mod scheme;
mod step_limit;
mod system;

pub use contact_laws::*;
pub use damping::*;
pub use friction::*;
pub use hertz::*;
pub use linear::*;
pub use rolling::*;
pub use scheme::*;
pub use step_limit::*;
pub use system::*;
