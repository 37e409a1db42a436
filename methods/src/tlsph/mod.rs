//! Total Lagrangian SPH for elastic structures (O'Connor & Rogers 2021; Belytschko et al.
//! 2000): every quantity is taken with respect to the initial configuration, so the
//! neighbours never change and the kernel gradients are those of the reference positions
//! (`k: &InitialPair`). A step evaluates the deformation gradient, the St. Venant-Kirchhoff
//! stress and the momentum balance; the kernel correction is computed once.
//!
//! Against a fluid the structure is a moving wall: the fluid sees its particles as dummy
//! particles with Adami's pressure extrapolation (`boundary::AdamiPressureSums`), and the
//! fluid's pressure acts back on it (`FluidPressureOnStructure`).

mod clamped;
mod deformation_gradient;
mod energy;
mod fluid_coupling;
mod hourglass;
mod kernel_correction;
mod momentum;
mod scheme;
mod step_limit;
mod stress;
mod system;

pub use clamped::*;
pub use deformation_gradient::*;
pub use energy::*;
pub use fluid_coupling::*;
pub use hourglass::*;
pub use kernel_correction::*;
pub use momentum::*;
pub use scheme::*;
pub use step_limit::*;
pub use stress::*;
pub use system::*;
