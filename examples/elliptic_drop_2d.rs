//! Monaghan's (1994) elliptic drop: a unit circle of water, no gravity, started with
//! u = -100 x, v = 100 y, stretches into an ellipse (WCSPH). Writes `semi_axes.csv`, the
//! VTK series (`fluid.pvd`), `energy.csv` and `summary.json` with the semi-major axis'
//! error against the incompressible solution and the smallest pair distance.
//!
//! The code is `sph::examples::elliptic_drop_2d`, which the stability battery runs too.

fn main() {
    sph::examples::elliptic_drop_2d::main();
}
