//! Scenes shared by the examples and the tests.

pub mod cases;
pub mod tank;
