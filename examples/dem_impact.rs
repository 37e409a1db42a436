//! One grain meeting a floor head-on at 0.5 m/s, without gravity (DEM): a disc for the
//! linear law, a sphere for Hertz's. Its rebound speed over the impact speed against the
//! coefficient of restitution, and the time it touches against the closed form (the
//! linear law's pi / (omega0 sqrt(1 - zeta^2)); Hertz's 2.868 (m^2 / (R E*^2 v))^(1/5),
//! exact when elastic: run Hertz with `--restitution 1` to compare it). Writes
//! `track.csv` (time, height) and `summary.json`.
//!
//! The code is `sph::examples::dem_impact`, which the accuracy-cost study runs too.

fn main() {
    sph::examples::dem_impact::main();
}
