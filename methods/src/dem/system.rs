use sph::system;

/// Grains: rigid discs (2D) or spheres (3D) of their own radius and mass. The contact
/// parameters belong to the grains, and a grain-wall contact takes the grain's.
#[system]
pub struct DemParticles {
    #[position]
    pub x: Vector,
    #[velocity]
    pub v: Vector,
    /// The angular velocity as the skew-symmetric matrix W with W d = omega x d, so that
    /// one field and one formula serve discs and spheres. Only friction turns a grain, and
    /// only a scene that names it allocates it.
    #[state]
    pub spin: Matrix,
    #[constant]
    pub radius: Real,
    /// A number of its own per grain: the key of its contacts in the other grains' slots.
    /// Only friction with contact history reads it.
    #[constant]
    pub id: Real,
    /// Cundall & Strack's tangential spring of each contact with another grain: the
    /// contact point's accumulated slip, kept while the contact lasts. Only a scene whose
    /// friction has contact history allocates it.
    #[contact(slots = 12)]
    pub spring: Vector,
    /// The same for the contacts with walls, one per wall plane.
    #[contact(slots = 3)]
    pub wall_spring: Vector,
    /// The rolling spring of each contact with another grain: the relative rotation since
    /// the contact began, a skew matrix as the spin is. Only a scene whose rolling
    /// resistance has contact history allocates it.
    #[contact(slots = 12)]
    pub roll: Matrix,
    /// The same for the contacts with walls.
    #[contact(slots = 3)]
    pub wall_roll: Matrix,
    #[constant]
    pub m: Real,
    /// Moment of inertia: m R^2 / 2 for a disc, 2 m R^2 / 5 for a sphere.
    #[constant]
    pub inertia: Real,
    /// Normal stiffness of the linear model (N/m).
    #[param]
    pub stiffness: Real,
    /// Effective modulus of the Hertz model between two grains of one material,
    /// E* = E / (2 (1 - nu^2)); against a rigid wall it is twice this.
    #[param]
    pub e_star: Real,
    /// Damping ratio set from the coefficient of restitution e:
    /// zeta = -ln e / sqrt(pi^2 + ln^2 e) (0 for an elastic contact).
    #[param(default = 0.0)]
    pub zeta: Real,
    /// Coulomb friction coefficient.
    #[param(default = 0.0)]
    pub mu: Real,
    /// Rolling resistance coefficient mu_r (the torque's bound over R* F_n).
    #[param(default = 0.0)]
    pub mu_r: Real,
    /// Rate (1/s) of the tangential force below the Coulomb bound, m* eta_t |v_t| (the
    /// tangential spring's dashpot, with contact history).
    #[param(default = 0.0)]
    pub eta_t: Real,
    /// The tangential spring's stiffness over the normal contact's tangent stiffness:
    /// 2/7 for the linear law, Mindlin's 2 (1 - nu) / (2 - nu) for Hertz's.
    #[param(default = 0.0)]
    pub stiffness_ratio: Real,
    /// Body force per unit mass.
    #[param(default = 0.0)]
    pub g: Vector,
    /// Background damping rate (1/s) of `VelocityDamping` and `SpinDamping`.
    #[param(default = 0.0)]
    pub damping: Real,
}

/// A flat wall as square tiles (segments in 2D): the neighbour search finds the tile under
/// a grain, and the contact is with the tile's plane, so the wall is smooth, not bumpy.
#[system]
pub struct DemWall {
    /// The centre of a tile.
    #[position]
    pub x: Vector,
    /// Unit normal, towards the grains.
    #[constant]
    pub normal: Vector,
    /// Unit tangents along the tile's sides (the second is zero in 2D).
    #[constant]
    pub t1: Vector,
    #[constant]
    pub t2: Vector,
    /// Half a tile's side.
    #[param]
    pub half: Real,
    /// The wall's number, shared by the tiles of one plane: the key of a grain's contact
    /// with it, which so keeps its history as the grain moves from tile to tile.
    #[constant]
    pub id: Real,
}
