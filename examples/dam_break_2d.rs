//! 2D dam break: a water column collapses in a tank with dummy-particle walls.
//!
//! By default TrixiParticles' example (H = 0.6 m, W = 2H, floor 5.366 H); with
//! `--geometry martin-moyce` the experiment of Martin & Moyce (1952), whose surge front is
//! compared with the measurements. Writes the VTK series (open `fluid.pvd` and `wall.pvd`
//! in ParaView), `surge_front.csv` and `summary.json`.
//!
//! The code is `sph::examples::dam_break_2d`, which the accuracy-cost study runs too.

fn main() {
    sph::examples::dam_break_2d::main();
}
