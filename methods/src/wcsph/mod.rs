//! Weakly compressible SPH (Monaghan 2005): continuity or summation density, the Tait
//! (Cole) equation of state and density diffusion (Molteni & Colagrossi 2009; Antuono et
//! al. 2010). The pressure gradient, viscosities and gravity are shared with the other
//! fluids (`crate::fluid`). A scene names the terms it wants; see `sph::scenes::tank`.

mod continuity;
mod density_diffusion;
mod energy;
mod equation_of_state;
mod scheme;
mod system;

pub use continuity::*;
pub use density_diffusion::*;
pub use energy::*;
pub use equation_of_state::*;
pub use scheme::*;
pub use system::*;
