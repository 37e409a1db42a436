//! See `sph::examples::open_channel_2d`: a 2D channel with an inflow and an outflow zone
//! (the method of characteristics), no-slip walls; `--help` lists the flags.

fn main() {
    sph::examples::poiseuille_flow_2d::main();
}
