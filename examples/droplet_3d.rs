//! A 3D droplet without gravity, for surface tension: a cube relaxing to a sphere (the
//! pressure jump against Young-Laplace, 2 sigma / R, with Morris's continuum surface
//! force; the surface tension Akinci's cohesion gives). See `sph::examples::droplet_3d`.

fn main() {
    sph::examples::droplet_3d::main();
}
