//! 2D channel flow driven by a body force (Poiseuille): periodic along x, no-slip
//! dummy-particle walls, started from rest, Re = 10 by default. Writes
//! `velocity_profile.csv` (y, u, u_exact of every fluid particle at the end),
//! `mean_velocity.csv` (time, mean u, exact), the VTK series and `summary.json` with the
//! relative L2 velocity error and the flow rate's error against the exact solution.
//!
//! The code is `sph::examples::channel_flow_2d`, which the accuracy-cost study runs too.

fn main() {
    sph::examples::channel_flow_2d::main();
}
