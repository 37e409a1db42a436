//! A column of grains (discrete elements, 3D) released on a floor, collapsing into a heap.
//! Writes the VTK series (`grains.pvd`, `walls.pvd`), `energy.csv`, `heap_surface.csv`
//! (the final heap's height against the distance from its axis) and `summary.json` with
//! the heap's `angle_of_repose_degrees` and the grains' `mean_grain_speed` and
//! `largest_grain_speed` at the end (how fast the heap still creeps).
//!
//! The code is `sph::examples::dem_collapsing_column_3d`, which the stability battery runs too.

fn main() {
    sph::examples::dem_collapsing_column_3d::main();
}
