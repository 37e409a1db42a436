//! What every contact term does first, written once: where two grains (or a grain and a
//! wall tile) overlap, the normal, the contact's m* and R*, and the normal force of the
//! scene's law `L`. Each effect (the normal force, friction, rolling resistance) is a
//! term declared through these, so that a scene names only the effects it wants and none
//! repeats the contact's geometry.

/// A pair term between grains, generic over the law `L`: `fn name(a, b, k, n, m_eff,
/// r_eff, f_n) { body }` runs `body` where the grains overlap, with the normal `n` (from b
/// to a), m* = m_a m_b / (m_a + m_b), R* = R_a R_b / (R_a + R_b) and the normal force
/// `f_n`.
macro_rules! grain_contact_term {
    (
        $(#[$doc:meta])*
        fn $name:ident(
            $a:ident, $b:ident, $k:ident, $n:ident, $m_eff:ident, $r_eff:ident, $f_n:ident
        ) { $($body:tt)* }
    ) => {
        $(#[$doc])*
        #[sph::pair]
        pub fn $name<L: NormalForce>($a: &mut DemParticles, $b: &DemParticles, $k: &Pair) {
            let overlap = $a.radius + $b.radius - $k.r;
            if overlap > 0.0 && $k.r > 0.0 {
                let $n = $k.r_ab / $k.r;
                let $m_eff = $a.m * $b.m / ($a.m + $b.m);
                let $r_eff = $a.radius * $b.radius / ($a.radius + $b.radius);
                let rate = 0.0 - dot($k.v_ab, $n);
                let $f_n = L(overlap, rate, $m_eff, $r_eff, $a.stiffness, $a.e_star, $a.zeta);
                $($body)*
            }
        }
    };
}

/// A pair term of a grain on a wall tile, generic over the law `L`: `fn name(a, b, k, n,
/// f_n) { body }` runs `body` where the grain overlaps the tile, with the tile's normal
/// `n` and the normal force `f_n` (m* = m, R* = R and twice the grains' E*).
macro_rules! wall_contact_term {
    (
        $(#[$doc:meta])*
        fn $name:ident($a:ident, $b:ident, $k:ident, $n:ident, $f_n:ident) { $($body:tt)* }
    ) => {
        $(#[$doc])*
        #[sph::pair]
        pub fn $name<L: NormalForce>($a: &mut DemParticles, $b: &DemWall, $k: &Pair) {
            let overlap =
                tile_overlap($k.r_ab, $b.normal, $b.t1, $b.t2, $b.half, $a.radius);
            if overlap > 0.0 {
                let $n = $b.normal;
                let rate = 0.0 - dot($a.v, $n);
                let e_star = 2.0 * $a.e_star;
                let $f_n = L(overlap, rate, $a.m, $a.radius, $a.stiffness, e_star, $a.zeta);
                $($body)*
            }
        }
    };
}
