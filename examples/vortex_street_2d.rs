//! See `sph::examples::vortex_street_2d`: flow past a cylinder at Re = 100 between an
//! inflow and an outflow zone, the Strouhal number of its wake; `--help` lists the flags.

fn main() {
    sph::examples::vortex_street_2d::main();
}
