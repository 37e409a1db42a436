//! Scenes shared by the examples and the tests.

pub mod beam;
pub mod cases;
pub mod cavity;
pub mod channel;
pub mod droplet;
pub mod elastic_plate;
pub mod elliptic_drop;
pub mod falling_sphere;
pub mod fluid;
pub mod granular;
pub mod granular_cases;
pub mod open_channel;
pub mod open_flow;
pub mod plate;
pub mod structure;
pub mod tank;
pub mod taylor_green;
