//! An elastic sphere (a disc in 2D) dropped into a tank of water: TLSPH coupled both
//! ways to WCSPH. The fluid sees the sphere's particles as a moving wall (Adami's pressure
//! extrapolation, the sphere's velocity in the continuity equation), and the fluid's
//! pressure pushes back on the sphere. The sphere meets the tank's faces through Monaghan &
//! Kajtar's repulsive force (contact): a layer of repulsive particles on the faces that
//! only the sphere sees, behind dummy walls and behind the single layer that is the
//! tank's wall for the water with `--walls repulsive`.

use super::cases::{run_scene, RunOptions};
use super::fluid::{add_wcsph, DensityDiffusion, FluidTerms, TaitFluid};
use super::structure::{add_solid, couple_to_wcsph, ElasticMaterial, SolidSpec};
use crate::callbacks::{Every, RunState};
use crate::integrators::{RunStats, StepSize};
use crate::methods::boundary::{add_repulsive_wall, RepulsiveWall, RepulsiveWallForce, WallModel};
use crate::neighbors::{CellGrid, NeighborSearch};
use crate::setups::{box_faces, lattice, sphere};
use crate::{input, Kernel, Named, Real, Result, Scene, Vector};

#[derive(Clone, Debug)]
pub struct FallingSphereSetup {
    /// Particle spacing of the water and of the sphere.
    pub spacing: f64,
    /// Inner width of the (square in 3D) tank, its wall height and the water depth.
    pub tank_width: f64,
    pub tank_height: f64,
    pub water_depth: f64,
    pub radius: f64,
    /// Height of the sphere's centre at the start (above the water).
    pub drop_height: f64,
    /// Shell thickness of a hollow sphere; `None`: filled.
    pub hollow: Option<f64>,
    pub material: ElasticMaterial,
    pub rho0: f64,
    pub gravity: f64,
    /// Artificial sound speed over sqrt(g depth).
    pub sound_speed_factor: f64,
    pub smoothing_factor: f64,
    pub alpha: f64,
    pub delta: f64,
    pub wall_layers: usize,
    /// The tank's walls: dummy particles (Adami), or one layer of repulsive particles.
    pub walls: WallModel,
    /// Repulsive walls: fluid spacing / wall spacing (Monaghan & Kajtar's beta).
    pub wall_spacing_ratio: f64,
    /// A layer of repulsive particles (one per spacing) on the tank's faces that keeps the
    /// sphere off them, behind either wall kind. Without it, behind dummy walls, a sphere
    /// denser than water falls through the floor; behind repulsive walls it meets the
    /// water's layer, which is softer (it dipped 0.71 dp below the floor).
    pub contact: bool,
}

impl FallingSphereSetup {
    /// The 2D default: a disc of radius 0.1 m, lighter than water (900 kg/m^3), dropped
    /// from 0.25 m above the surface of 0.5 m of water.
    pub fn new(spacing: f64) -> Self {
        FallingSphereSetup {
            spacing,
            tank_width: 1.0,
            tank_height: 1.0,
            water_depth: 0.5,
            radius: 0.1,
            drop_height: 0.75,
            hollow: None,
            material: ElasticMaterial {
                density: 900.0,
                young: 1e6,
                poisson: 0.3,
            },
            rho0: 1000.0,
            gravity: 9.81,
            sound_speed_factor: 20.0,
            smoothing_factor: std::f64::consts::SQRT_2,
            alpha: 0.02,
            delta: 0.1,
            wall_layers: 3,
            walls: WallModel::Dummy,
            wall_spacing_ratio: 3.0,
            contact: true,
        }
    }

    pub fn sound_speed(&self) -> f64 {
        self.sound_speed_factor * (self.gravity * self.water_depth).sqrt()
    }

    pub fn build<T: Real, const D: usize, K: Kernel>(&self) -> Result<FallingSphere<T, D, K>> {
        if D < 2 {
            return input("the falling sphere is a 2D or 3D case");
        }
        for (name, v) in [
            ("spacing", self.spacing),
            ("tank width", self.tank_width),
            ("tank height", self.tank_height),
            ("water depth", self.water_depth),
            ("radius", self.radius),
        ] {
            if !(v > 0.0 && v.is_finite()) {
                return input(format!("the {name} must be positive, got {v}"));
            }
        }
        let dp = self.spacing;
        let up = D - 1;
        if self.drop_height - self.radius < self.water_depth + dp
            || self.drop_height + self.radius > self.tank_height
            || 2.0 * self.radius > self.tank_width - 2.0 * dp
        {
            return input(format!(
                "the sphere (radius {} at height {}) must start above the water ({} m) and inside the tank ({} x {} m)",
                self.radius, self.drop_height, self.water_depth, self.tank_width, self.tank_height
            ));
        }
        let cells = |len: f64| (len / dp).round() as usize;
        let (nw, nd, nh) = (
            cells(self.tank_width),
            cells(self.water_depth),
            cells(self.tank_height),
        );
        let l = self.wall_layers;
        // The water: cell centres of the block; the walls: cell centres of `l` layers
        // around the tank's sides and floor.
        let mut counts = [nw; D];
        counts[up] = nd;
        let fluid_x: Vec<Vector<T, D>> = lattice::<T, D>(dp, [0.5 * dp; D], counts)?;
        let mut wall_counts = [nw + 2 * l; D];
        wall_counts[up] = nh + l;
        let origin = [(0.5 - l as f64) * dp; D];
        let inner =
            |x: &Vector<f64, D>| (0..D).all(|k| x[k] > 0.0 && (k == up || x[k] < self.tank_width));
        let wall_x: Vec<Vector<T, D>> = lattice::<f64, D>(dp, origin, wall_counts)?
            .into_iter()
            .filter(|x| !inner(x))
            .map(|x| x.map(T::of))
            .collect();
        let mut centre = [0.5 * self.tank_width; D];
        centre[up] = self.drop_height;
        let solid_x = sphere::<T, D>(dp, centre, self.radius, self.hollow)?;

        let c0 = self.sound_speed();
        let mut g = Vector::<T, D>::zeros();
        g[up] = T::of(-self.gravity);
        let volume = dp.powi(D as i32);
        let gamma = 7.0;
        let tait = TaitFluid {
            rho0: self.rho0,
            c0,
            gamma,
        };
        let mut fluid = tait.fluid(fluid_x, volume, |x| {
            self.rho0 * self.gravity * (self.water_depth - x[up].f64())
        });
        fluid.alpha = T::of(self.alpha);
        fluid.delta = T::of(self.delta);
        fluid.g = g;

        // Monaghan & Kajtar's strength K, a squared speed: g D for the water (the tank's,
        // c0^2 / 400 here); for the sphere's own layer the square of the largest speed it
        // can reach, 2 g times its drop height (with g D the held force let a 3D ball's
        // particle sink 0.27 dp below the floor at its first impact). Each of the layer's
        // particles has a fluid particle's mass (the mass the coupling gives a sphere
        // particle too), so 2 m_k / (m_a + m_k) = 1.
        let repulsive = self.walls == WallModel::Repulsive;
        let layer = |ratio: f64, strength: f64| -> Result<RepulsiveWall<T, D>> {
            let mut rw = RepulsiveWall::<T, D>::new(box_faces::<T, D>(
                self.tank_width,
                self.tank_height,
                dp / ratio,
            )?);
            rw.m = vec![T::of(self.rho0 * volume); rw.x.len()];
            rw.strength = T::of(strength);
            rw.spacing_ratio = T::of(ratio);
            rw.spacing = T::of(dp / ratio);
            Ok(rw)
        };
        let water_strength = c0 * c0 / 400.0;
        let sphere_strength = water_strength.max(2.0 * self.gravity * self.drop_height);
        if repulsive {
            crate::setups::check_wall_spacing_ratio(self.wall_spacing_ratio)?;
        }

        let mut scene = Scene::<T, D, K>::new(self.smoothing_factor * dp)?;
        let f = scene.add("fluid", fluid);
        let terms = FluidTerms::wcsph_continuity(
            DensityDiffusion::MolteniColagrossi,
            self.alpha,
            self.delta,
            true,
        );
        let faces = if repulsive {
            add_wcsph(&mut scene, f, None, &terms);
            let w = scene.add("wall", layer(self.wall_spacing_ratio, water_strength)?);
            add_repulsive_wall(&mut scene, f, w);
            Some(w)
        } else {
            let w = scene.add("wall", tait.walls(wall_x, volume, g));
            add_wcsph(&mut scene, f, Some(w), &terms);
            None
        };
        let s = add_solid(
            &mut scene,
            "sphere",
            SolidSpec {
                positions: solid_x,
                clamped: vec![],
                spacing: dp,
                material: self.material,
                gravity: std::array::from_fn(|k| if k == up { -self.gravity } else { 0.0 }),
                hourglass: 0.0,
            },
        )?;
        // Contact, before the coupling, whose last pass keeps the sphere's acceleration
        // (the contact's push included) for the moving-wall pressure.
        // The sphere's own layer behind either wall kind: the water's (K = g D) let a disc's
        // particle dip 0.71 dp below the floor at its first impact at dp = 0.02 m.
        match faces {
            // One layer particle per spacing: with two (d = dp / 2), a 2D disc's particles
            // went through the floor at dp = 0.02 m and stayed below it.
            _ if self.contact => {
                let w = scene.add("contact", layer(1.0, sphere_strength)?);
                add_repulsive_wall(&mut scene, s, w);
            }
            Some(w) => scene.pairs(s, w, (RepulsiveWallForce,)),
            None => {}
        }
        // The coupling: the sphere's wall pressure from the water, then the water against
        // the sphere and the sphere against the water.
        couple_to_wcsph(&mut scene, s, f, true, false);
        Ok(FallingSphere {
            scene,
            fluid: f.index,
            solid: s.index,
            setup: self.clone(),
        })
    }
}

pub struct FallingSphere<T: Real, const D: usize, K: Kernel> {
    pub scene: Scene<T, D, K>,
    pub fluid: usize,
    pub solid: usize,
    pub setup: FallingSphereSetup,
}

/// The height (the last coordinate) of the lowest of a set of points.
fn lowest_height<T: Real, const D: usize>(x: &[Vector<T, D>]) -> f64 {
    x.iter()
        .map(|p| p[D - 1].f64())
        .fold(f64::INFINITY, f64::min)
}

/// The centre of a set of points (the droplet's cap uses it too).
pub(crate) fn centroid<T: Real, const D: usize>(x: &[Vector<T, D>]) -> Vector<f64, D> {
    let sum = x
        .iter()
        .fold(Vector::<f64, D>::zeros(), |s, p| s + p.map(|v| v.f64()));
    sum / x.len().max(1) as f64
}

impl<T: Real, const D: usize, K: Kernel> FallingSphere<T, D, K> {
    pub fn sphere_positions(&self) -> &[Vector<T, D>] {
        self.scene.positions(self.solid)
    }
    pub fn centre(&self) -> Vector<f64, D> {
        centroid(self.sphere_positions())
    }
    /// The largest distance from a sphere particle to its nearest sphere neighbour, in
    /// spacings: above 2 a piece has come off.
    pub fn largest_gap(&self) -> f64 {
        let x = self.sphere_positions();
        let mut grid = CellGrid::new(T::of(3.0 * self.setup.spacing));
        grid.update(x);
        let mut worst: f64 = 0.0;
        for (i, xi) in x.iter().enumerate() {
            let mut nearest = f64::INFINITY;
            grid.for_each_neighbor(xi, |j, _, r2| {
                if j != i {
                    nearest = nearest.min(r2.f64().sqrt());
                }
            });
            worst = worst.max(nearest);
        }
        worst / self.setup.spacing
    }
    /// The height of the sphere's lowest particle (below 0: it went through the floor).
    pub fn lowest_sphere_point(&self) -> f64 {
        lowest_height(self.sphere_positions())
    }
    /// Particles (water and sphere) beyond the tank's floor or sides.
    pub fn particles_outside(&self) -> usize {
        let (up, w) = (D - 1, self.setup.tank_width);
        let outside =
            |x: &Vector<T, D>| (0..D).any(|k| x[k].f64() < 0.0 || (k != up && x[k].f64() > w));
        [self.fluid, self.solid]
            .iter()
            .map(|&i| {
                self.scene
                    .positions(i)
                    .iter()
                    .filter(|x| outside(x))
                    .count()
            })
            .sum()
    }
    /// Fluid particles within `radius - spacing` of the sphere's centre (inside it).
    pub fn fluid_inside(&self) -> usize {
        let c = self.centre();
        let r = self.setup.radius - self.setup.spacing;
        self.scene
            .positions(self.fluid)
            .iter()
            .filter(|x| (x.map(|v| v.f64()) - c).norm() < r)
            .count()
    }
}

pub struct FallingSphereResult<T: Real, const D: usize, K: Kernel> {
    pub case: FallingSphere<T, D, K>,
    pub stats: RunStats,
    /// (t, centre) of the sphere, 100 samples per second.
    pub centre: Vec<(f64, Vec<f64>)>,
    /// The height of the sphere's lowest particle at the same times.
    pub lowest_point: Vec<f64>,
}

pub fn run_falling_sphere<T: Real, const D: usize, K: Kernel>(
    setup: &FallingSphereSetup,
    opts: &RunOptions,
) -> Result<FallingSphereResult<T, D, K>> {
    let mut case = setup.build::<T, D, K>()?;
    let step = StepSize::cfl(opts.cfl);
    let solid = case.solid;
    let (mut centre, mut lowest_point) = (Vec::new(), Vec::new());
    let mut probe = Every::new(0.01, |scene: &Scene<T, D, K>, state: &RunState| {
        let x = scene.positions(solid);
        let c = centroid(x);
        centre.push((state.t, c.iter().copied().collect()));
        lowest_point.push(lowest_height(x));
        Ok(())
    });
    let stats = run_scene(&mut case.scene, opts, step, &mut probe)?;
    Ok(FallingSphereResult {
        case,
        stats,
        centre,
        lowest_point,
    })
}

/// The flags of the falling-sphere examples.
#[derive(Clone, Debug, clap::Args)]
pub struct FallingSphereArgs {
    /// Particle spacing of water and sphere, in metres [default: 0.02 in 2D, 0.03 in 3D].
    #[arg(long)]
    pub spacing: Option<f64>,
    /// A hollow sphere with a shell this thick (metres) instead of a filled one.
    #[arg(long)]
    pub hollow: Option<f64>,
    /// Density of the sphere (kg/m^3; water is 1000).
    #[arg(long, default_value_t = 900.0)]
    pub density: f64,
    /// Young's modulus of the sphere (Pa).
    #[arg(long, default_value_t = 1e6)]
    pub young: f64,
    /// Poisson's ratio of the sphere.
    #[arg(long, default_value_t = 0.3)]
    pub poisson: f64,
    /// The tank's walls: dummy (Adami's extrapolated pressure, 3 layers) or repulsive
    /// (Monaghan & Kajtar's single layer, for the water and the sphere).
    #[arg(long, value_parser = crate::cli::named::<WallModel>(), default_value = "dummy")]
    pub walls: WallModel,
    /// Repulsive walls: fluid spacing / wall spacing (Monaghan & Kajtar's beta).
    #[arg(long, default_value_t = 3.0)]
    pub wall_spacing_ratio: f64,
    /// Contact between the sphere and the walls (a repulsive layer on the tank's faces that
    /// only the sphere sees, K = 2 g times the drop height): on or off (off: behind dummy
    /// walls a sphere denser than water falls through the floor; behind repulsive walls it
    /// meets the water's layer).
    #[arg(long, value_parser = crate::cli::named::<bool>(), default_value = "on", action = clap::ArgAction::Set)]
    pub contact: bool,
    #[command(flatten)]
    pub run: crate::cli::RunArgs,
}

/// What `falling_sphere_2d` and `falling_sphere_3d` do: run, then write `centre.csv` (the
/// sphere's centre in time), the VTK series of the three systems and `summary.json`.
pub fn run_example<T: Real, const D: usize, K: Kernel>(
    args: &FallingSphereArgs,
    setup: FallingSphereSetup,
    name: &str,
) -> Result<crate::examples::Summary> {
    use serde_json::json;
    let a = &args.run;
    let mut setup = setup;
    setup.spacing = args.spacing.unwrap_or(setup.spacing);
    setup.hollow = args.hollow;
    setup.material = ElasticMaterial {
        density: args.density,
        young: args.young,
        poisson: args.poisson,
    };
    setup.smoothing_factor = a.smoothing_length.unwrap_or(setup.smoothing_factor);
    setup.walls = args.walls;
    setup.wall_spacing_ratio = args.wall_spacing_ratio;
    setup.contact = args.contact;
    let out = a.out_or(name);
    let t_end = a.t_end.unwrap_or(1.0);
    let integrator = a.integrator()?;
    let cfl = a.cfl_for(integrator)?;
    let mut settings = a.settings(
        Some((K::NAME, setup.smoothing_factor)),
        integrator,
        Some(cfl),
        t_end,
    );
    settings.insert("walls".into(), setup.walls.name().into());
    if setup.walls == WallModel::Repulsive {
        settings.insert(
            "wall_spacing_ratio".into(),
            crate::cli::number(setup.wall_spacing_ratio),
        );
    }
    settings.insert("contact".into(), setup.contact.name().into());
    let opts = a.options(t_end, integrator, cfl, Some((&out, 0.02)));
    let threads = a.threads()?;
    let r = a
        .pool()?
        .install(|| run_falling_sphere::<T, D, K>(&setup, &opts))?;
    let header = if D == 2 { "time,x,y" } else { "time,x,y,z" };
    let rows: Vec<Vec<f64>> = r
        .centre
        .iter()
        .map(|(t, c)| std::iter::once(*t).chain(c.iter().copied()).collect())
        .collect();
    crate::summary::write_csv(&out.join("centre.csv"), header, &rows)?;
    let lowest = r
        .centre
        .iter()
        .map(|(_, c)| c[D - 1])
        .fold(f64::INFINITY, f64::min);
    let mut s = crate::summary::summary(&r.case.scene, &r.stats, threads, &settings, opts.backend);
    s.insert("spacing".into(), json!(setup.spacing));
    s.insert(
        "sphere_particles".into(),
        json!(r.case.sphere_positions().len()),
    );
    s.insert("lowest_centre_height".into(), json!(lowest));
    s.insert("water_depth".into(), json!(setup.water_depth));
    let (gap, inside) = (r.case.largest_gap(), r.case.fluid_inside());
    s.insert("largest_gap_over_spacing".into(), json!(gap));
    s.insert("fluid_particles_inside_sphere".into(), json!(inside));
    // Below 0 the sphere went through the floor.
    let lowest_point = r.lowest_point.iter().copied().fold(f64::INFINITY, f64::min);
    let outside = r.case.particles_outside();
    s.insert("lowest_sphere_point".into(), json!(lowest_point));
    s.insert("particles_outside_tank".into(), json!(outside));
    crate::summary::write(&out.join("summary.json"), &s)?;
    eprintln!(
        "sphere centre lowest at {lowest:.3} m (water surface {:.3} m); largest gap {gap:.2} dp, {inside} fluid particles inside",
        setup.water_depth,
    );
    eprintln!(
        "sphere's lowest particle at {lowest_point:.4} m at the lowest, {:.4} m at the end; {outside} particles outside the tank",
        r.case.lowest_sphere_point()
    );
    eprintln!(
        "{} particles, {} steps, {:.1} s wall; output in {}",
        r.case.scene.particles(),
        r.stats.time_steps,
        r.stats.wall_seconds,
        out.display()
    );
    Ok(s)
}
