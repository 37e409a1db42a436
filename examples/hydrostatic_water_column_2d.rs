//! A water column at rest in a tank with dummy-particle walls. After settling, the
//! pressure should be rho0 g (H - y). Writes `pressure_profile.csv` (fluid particles:
//! y, p, p_exact), the VTK series and `summary.json` with the relative L2 pressure error
//! and, for comparison with PySPH's figure, the mean error in units of rho0 g H.
//!
//! The code is `sph::examples::hydrostatic_water_column_2d`, which the accuracy-cost study runs too.

fn main() {
    sph::examples::hydrostatic_water_column_2d::main();
}
