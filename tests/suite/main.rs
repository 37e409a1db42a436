//! The integration tests, in one binary: each file is a module (`cargo test --test suite
//! fluids::` runs one file's tests). One binary compiles the scenes every file
//! instantiates (the schemes over f64 and f32, both backends) once instead of once per
//! file, which more than halved the suite's build.

#[macro_use]
mod common;

mod accuracy_cost;
mod cell_order;
mod checkpoint;
mod cpu_vs_gpu;
mod dsl;
mod fluids;
mod granular;
mod kernels;
mod neighbors;
mod open_boundaries;
mod scene_files;
mod stability_battery;
mod structures;
mod surface_tension;
mod validation;
mod wgsl_snapshots;
