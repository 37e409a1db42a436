//! 2D lid-driven cavity: the unit square in no-slip walls, the lid sliding at U = 1,
//! Re = 100 by default (`--reynolds 1000` too), run to a steady state. EDAC with the
//! transport velocity and Adami's viscosity by default, WCSPH with `--scheme wcsph`.
//! Writes `centerline_u.csv` (y, u along the vertical centre line), `centerline_v.csv`
//! (x, v along the horizontal one), `kinetic_energy.csv`, the VTK series (`fluid.pvd`,
//! `wall.pvd`) and `summary.json` with the difference from Ghia, Ghia & Shin (1982).
//!
//! The code is `sph::examples::lid_driven_cavity_2d`, which the accuracy-cost study runs too.

fn main() {
    sph::examples::lid_driven_cavity_2d::main();
}
