//! Open boundaries: inflow and outflow zones whose particles carry the fluid's state across
//! the domain's faces. The zone particles are a system of the fluid's type (the fluid sees
//! them through its own terms); the runtime moves particles between the zone and the fluid
//! as they cross the faces (`sph::open_boundary`); here is what sets the zone particles'
//! state: the method of characteristics of Lastiwka, Basa & Quinlan (2009), or mirroring
//! after Tafuni et al. (2018).

#[macro_use]
mod characteristics;
#[macro_use]
mod mirroring;
mod scheme;

pub use characteristics::*;
pub use mirroring::*;
pub use scheme::*;
