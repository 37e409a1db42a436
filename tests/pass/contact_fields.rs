extern crate sph_runtime as sph;
use sph::{pair, system, Vector};
use sph_methods::kernels::WendlandC2;

/// A user's own per-contact field: beads that time each contact they keep.
#[system]
pub struct Beads {
    #[position]
    pub x: Vector,
    #[velocity]
    pub v: Vector,
    /// The key of a bead's contacts in the others' slots.
    #[constant]
    pub id: Real,
    /// How long the bead has touched each neighbour (two contacts at most).
    #[contact(slots = 2)]
    pub together: Real,
    #[param(default = 1.0)]
    pub reach: Real,
}

/// Each contact's time grows at the rate 1 while the beads are within reach.
#[pair]
pub fn contact_clock(a: &mut Beads, b: &Beads, k: &Pair) {
    if k.r > 0.0 && k.r < a.reach {
        a.d_together[b] += 1.0 + 0.0 * a.together[b];
    }
}

fn main() {
    let at = |x: f64| Vector::<f64, 2>::new(x, 0.0);
    let mut scene = sph::Scene::<f64, 2, WendlandC2>::new(0.6).unwrap();
    let mut beads = Beads::<f64, 2>::new(vec![at(0.0), at(0.5), at(3.0)]);
    beads.id = vec![0.0, 1.0, 2.0];
    let h = scene.add("beads", beads);
    scene.pairs(h, h, (ContactClock,));
    // Beads 0 and 1 touch: each keeps the other (key: its id + 1) in its first slot.
    scene.rhs().unwrap();
    let b = scene.get(h);
    assert_eq!((b.together_key_0[0], b.d_together_0[0]), (2.0, 1.0));
    assert_eq!((b.together_key_0[1], b.d_together_0[1]), (1.0, 1.0));
    assert_eq!((b.together_key_0[2], b.together_key_1[2]), (0.0, 0.0));
    // Bead 1 leaves and bead 2 comes: bead 0's old contact is released, and the new one
    // takes the free slot from zero, not from what the old one had reached.
    let b = scene.get_mut(h);
    b.together_0[0] = 5.0;
    b.x[1] = at(5.0);
    b.x[2] = at(0.25);
    scene.rhs().unwrap();
    let b = scene.get(h);
    assert_eq!((b.together_key_0[0], b.together_0[0], b.d_together_0[0]), (3.0, 0.0, 1.0));
    assert_eq!(b.together_key_0[1], 0.0);
    // Bead 1 comes back: bead 0 keeps bead 2 where it was and gives bead 1 the next slot.
    let b = scene.get_mut(h);
    b.together_0[0] = 7.0;
    b.x[1] = at(-0.5);
    scene.rhs().unwrap();
    let b = scene.get(h);
    assert_eq!((b.together_key_0[0], b.together_0[0]), (3.0, 7.0));
    assert_eq!((b.together_key_1[0], b.d_together_1[0]), (2.0, 1.0));
}
