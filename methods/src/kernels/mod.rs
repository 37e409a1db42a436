//! Smoothing kernels: each is a shape f(q), q = r / h, and its derivative f'(q), written
//! as DSL functions; `W(r, h) = sigma_D / h^D f(r / h)`.

mod cubic_spline;
mod quintic_spline;
mod wendland;

pub use cubic_spline::*;
pub use quintic_spline::*;
pub use wendland::*;
