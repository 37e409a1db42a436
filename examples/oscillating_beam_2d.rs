//! Turek & Hron's CSM3 benchmark: an elastic beam (0.35 x 0.02 m, rho = 1000, E = 1.4e6,
//! nu = 0.4) clamped in a cylinder of radius 0.05 m oscillates under gravity 2 m/s^2
//! (TLSPH). Writes `tip_displacement.csv` (time,ux,uy), the VTK series (`beam.pvd`) and
//! `summary.json` with the amplitude and period of uy and their errors against the
//! finite-element reference over the simulated time. `--plot 3,5,9` runs those resolutions
//! (each in `out/across_N/`) and draws their tip curves against the reference in
//! `out/tip_uy.svg`.
//!
//! The code is `sph::examples::oscillating_beam_2d`, which the accuracy-cost study runs too.

fn main() {
    sph::examples::oscillating_beam_2d::main();
}
