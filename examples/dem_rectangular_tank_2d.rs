//! Rocks of random sizes (discrete elements, 2D) falling into a rectangular tank and
//! settling. Writes the VTK series of rocks and walls (`grains.pvd`, `walls.pvd`; show the
//! rocks in ParaView with a Glyph filter scaled by `radius`), `energy.csv` and
//! `summary.json`.
//!
//! The code is `sph::examples::dem_rectangular_tank_2d`, which the stability battery runs too.

fn main() {
    sph::examples::dem_rectangular_tank_2d::main();
}
