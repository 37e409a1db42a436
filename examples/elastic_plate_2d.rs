//! A water column on an elastic plate clamped at both ends (O'Connor & Rogers 2021), TLSPH
//! coupled both ways to WCSPH: the plate's steady mid-span deflection against the clamped
//! plate's q L^4 / (384 D). Writes `deflection.csv`, the VTK series, `energy.csv` and
//! `summary.json`; `--particles-thick 3,5,9` runs and plots each.
//!
//! The code is `sph::examples::elastic_plate_2d`, which the stability battery runs too.

fn main() {
    sph::examples::elastic_plate_2d::main();
}
