//! The code is `sph::examples::falling_sphere_2d` (`sph run falling_sphere_2d` runs it too).

fn main() {
    sph::examples::falling_sphere_2d::main();
}
