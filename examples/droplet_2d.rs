//! 2D droplets without gravity, for surface tension: a square relaxing to a circle (the
//! pressure jump against Young-Laplace with Morris's continuum surface force; the surface
//! tension Akinci's cohesion gives), or an ellipse oscillating in mode 2 (`--case
//! ellipse`). See `sph::examples::droplet_2d` for the files it writes.

fn main() {
    sph::examples::droplet_2d::main();
}
