//! 2D Taylor-Green vortex, Re = 100 on the periodic unit square: EDAC with the transport
//! velocity and Adami's viscosity by default (Ramachandran & Puri 2019), WCSPH with
//! `--scheme wcsph`. Writes `decay.csv` (time, max_velocity, exact), the VTK series
//! (`fluid.pvd`) and `summary.json` with the L1 velocity error against the exact solution
//! at the end and the fitted decay rate of the peak velocity.
//!
//! The code is `sph::examples::taylor_green_vortex_2d`, which the accuracy-cost study runs too.

fn main() {
    sph::examples::taylor_green_vortex_2d::main();
}
