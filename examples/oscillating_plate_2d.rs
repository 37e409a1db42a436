//! The oscillating plate of Gray, Monaghan & Swift (2001): a clamped plate started with
//! its first bending mode as a velocity oscillates freely (TLSPH). Writes
//! `tip_displacement.csv`, the VTK series (`plate.pvd`), `energy.csv` and `summary.json`
//! with the period and amplitude against thin-plate theory and the hourglass measure.
//! `--velocity-factor 0.01,0.05,0.1` runs and plots each.
//!
//! The code is `sph::examples::oscillating_plate_2d`, which the stability battery runs too.

fn main() {
    sph::examples::oscillating_plate_2d::main();
}
