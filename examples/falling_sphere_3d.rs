//! The code is `sph::examples::falling_sphere_3d` (`sph run falling_sphere_3d` runs it too).

fn main() {
    sph::examples::falling_sphere_3d::main();
}
