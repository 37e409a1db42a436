//! Weakly compressible SPH (Monaghan 2005): continuity or summation density, the Tait
//! (Cole) equation of state, the symmetric pressure gradient, Monaghan's artificial
//! viscosity and density diffusion (Molteni & Colagrossi 2009; Antuono et al. 2010).
//! A scene names the terms it wants; see `sph::scenes::tank` for the dam break.

mod continuity;
mod density_diffusion;
mod equation_of_state;
mod gravity;
mod momentum;
mod summation_density;
mod system;
mod viscosity;

pub use continuity::*;
pub use density_diffusion::*;
pub use equation_of_state::*;
pub use gravity::*;
pub use momentum::*;
pub use summation_density::*;
pub use system::*;
pub use viscosity::*;
