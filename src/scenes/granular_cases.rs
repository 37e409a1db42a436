//! The granular cases: rocks falling into a rectangular tank (2D) and a collapsing column
//! of grains (3D), and what their examples write.

use super::cases::{run_scene, NoProbe, RunOptions};
use super::granular::*;
use crate::callbacks::{Every, RunState};
use crate::integrators::{Integrator, RunStats};
use crate::methods::dem::{DemParticles, DemWall};
use crate::setups::Random;
use crate::{input, Handle, Kernel, Named, Real, Result, Scene, Vector};

/// Faces of the box `lo`..`hi` that are walls: (axis, upper).
pub struct WallBox<const D: usize> {
    pub lo: [f64; D],
    pub hi: [f64; D],
    pub faces: Vec<(usize, bool)>,
}

/// A granular scene ready to run.
pub struct Granular<T: Real, const D: usize, K: Kernel> {
    pub scene: Scene<T, D, K>,
    pub grains: Handle<DemParticles<T, D>>,
    pub walls: Handle<DemWall<T, D>>,
    pub material: GrainMaterial,
    /// The shortest contact's duration, which sets the step.
    pub contact_time: f64,
}

/// A granular scene's systems' names: the grains' and the walls'.
#[derive(Clone, Copy, Debug)]
pub struct GranularNames<'a> {
    pub grains: &'a str,
    pub walls: &'a str,
}

impl Default for GranularNames<'_> {
    fn default() -> Self {
        GranularNames {
            grains: "grains",
            walls: "walls",
        }
    }
}

impl<T: Real, const D: usize, K: Kernel> Granular<T, D, K> {
    /// Builds grains and walls, its systems named `names`, and names the terms the
    /// material calls for. The step's contact is two of the smallest grains' at
    /// `impact_speed`, or a lone grain's against a wall.
    pub fn new(
        positions: Vec<[f64; D]>,
        radii: Vec<f64>,
        material: GrainMaterial,
        gravity: f64,
        walls: &WallBox<D>,
        impact_speed: f64,
        names: GranularNames,
    ) -> Result<Self> {
        let largest = radii.iter().copied().fold(0.0, f64::max);
        let smallest = radii.iter().copied().fold(f64::INFINITY, f64::min);
        if positions.is_empty() {
            return input("a granular scene needs at least one grain");
        }
        let mut scene = Scene::<T, D, K>::new(smoothing_length_for::<K>(largest))?;
        let mut g = [0.0; D];
        g[D - 1] = -gravity;
        let x = positions
            .iter()
            .map(|p| Vector::<T, D>::from_fn(|k, _| T::of(p[k])))
            .collect();
        let grains = add_grains(&mut scene, names.grains, x, &radii, &material, g)?;
        let walls = add_walls(
            &mut scene,
            names.walls,
            walls.lo,
            walls.hi,
            &walls.faces,
            2.0 * smallest,
            largest,
        )?;
        add_dem_terms(
            &mut scene,
            grains,
            Some(walls),
            &DemTerms::of(&material, gravity != 0.0),
        );
        let (m, _) = grain_mass(material.density, smallest, D);
        let contact_time = match positions.len() {
            1 => material.wall_contact_time(m, smallest, impact_speed),
            _ => material.contact_time(m, smallest, impact_speed),
        };
        set_friction_rate(&mut scene, grains, contact_time);
        Ok(Granular {
            scene,
            grains,
            walls,
            material,
            contact_time,
        })
    }

    pub fn grains(&self) -> &DemParticles<T, D> {
        self.scene.get(self.grains)
    }
    pub fn walls(&self) -> &DemWall<T, D> {
        self.scene.get(self.walls)
    }
    pub fn kinetic_energy(&self) -> f64 {
        kinetic_energy(self.grains())
    }
    pub fn largest_overlap_fraction(&self) -> f64 {
        largest_overlap_fraction(self.grains(), Some(self.walls()))
    }
}

/// Rocks of random sizes dropped from a loose lattice into a box, open at the top.
#[derive(Clone, Debug)]
pub struct RockTankSetup {
    pub tank: [f64; 2],
    pub radius_range: [f64; 2],
    pub columns: usize,
    pub rows: usize,
    /// Height of the lowest row of rocks at the start.
    pub drop_height: f64,
    pub material: GrainMaterial,
    pub gravity: f64,
    pub seed: u64,
}

impl Default for RockTankSetup {
    fn default() -> Self {
        RockTankSetup {
            tank: [0.5, 0.6],
            radius_range: [0.006, 0.01],
            columns: 20,
            rows: 15,
            drop_height: 0.15,
            material: GrainMaterial {
                density: 2600.0,
                // A pile ten rocks high presses its contacts by up to about 0.5 % of a radius.
                law: ContactLaw::Linear { stiffness: 5e6 },
                restitution: 0.5,
                friction: 0.5,
                contact_history: false,
                rolling: 0.2,
                damping: 0.0,
            },
            gravity: 9.81,
            seed: 1,
        }
    }
}

impl RockTankSetup {
    pub fn build<T: Real, K: Kernel>(&self) -> Result<Granular<T, 2, K>> {
        let [r0, r1] = self.radius_range;
        if !(r0 > 0.0 && r1 >= r0) {
            return input(format!(
                "the rock radii must satisfy 0 < min <= max, got {r0} and {r1}"
            ));
        }
        let pitch = 2.2 * r1;
        let top = self.drop_height + pitch * self.rows as f64;
        if pitch * self.columns as f64 > self.tank[0] || top > self.tank[1] {
            return input(format!(
                "{} x {} rocks of radius up to {r1} m do not fit in the {} x {} m tank above {} m",
                self.columns, self.rows, self.tank[0], self.tank[1], self.drop_height
            ));
        }
        let mut rng = Random::new(self.seed);
        let margin = 0.5 * (self.tank[0] - pitch * self.columns as f64);
        let mut x = Vec::new();
        let mut radii = Vec::new();
        for row in 0..self.rows {
            for col in 0..self.columns {
                // Odd rows shifted by a quarter pitch, so the rocks do not stack in columns.
                let shift = if row % 2 == 1 { 0.25 * pitch } else { 0.0 };
                x.push([
                    margin + (col as f64 + 0.5) * pitch + shift - 0.125 * pitch,
                    self.drop_height + (row as f64 + 0.5) * pitch,
                ]);
                radii.push(r0 + (r1 - r0) * rng.uniform());
            }
        }
        let speed = (2.0 * self.gravity * top).sqrt();
        Granular::new(
            x,
            radii,
            self.material,
            self.gravity,
            &WallBox {
                lo: [0.0, 0.0],
                hi: self.tank,
                faces: vec![(0, false), (0, true), (1, false)],
            },
            speed,
            GranularNames::default(),
        )
    }
}

/// A cylinder of grains on a wide floor, released at rest: it collapses into a heap.
#[derive(Clone, Debug)]
pub struct ColumnSetup {
    /// Grain radii, uniform between the two (a spread breaks the lattice's symmetry).
    pub radius_range: [f64; 2],
    pub column_radius: f64,
    pub column_height: f64,
    /// Half the side of the square floor.
    pub floor_half_width: f64,
    pub material: GrainMaterial,
    pub gravity: f64,
    pub seed: u64,
}

impl Default for ColumnSetup {
    fn default() -> Self {
        ColumnSetup {
            radius_range: [0.0045, 0.005],
            // Aspect ratio 1: the core stays, and the rim slumps to the repose slope.
            column_radius: 0.06,
            column_height: 0.06,
            floor_half_width: 0.25,
            material: GrainMaterial {
                density: 2500.0,
                law: ContactLaw::Linear { stiffness: 2e4 },
                restitution: 0.5,
                friction: 0.5,
                contact_history: false,
                rolling: 0.2,
                damping: 0.0,
            },
            gravity: 9.81,
            seed: 1,
        }
    }
}

impl ColumnSetup {
    pub fn build<T: Real, K: Kernel>(&self) -> Result<Granular<T, 3, K>> {
        let [r0, r1] = self.radius_range;
        if !(r0 > 0.0 && r1 >= r0 && self.column_radius > r1 && self.column_height > 2.0 * r1) {
            return input(format!(
                "the column ({} m radius, {} m high) must be wider and taller than a grain (radii {r0} to {r1} m)",
                self.column_radius, self.column_height
            ));
        }
        if self.floor_half_width < 2.0 * self.column_radius {
            return input("the floor must be at least twice as wide as the column");
        }
        // A body-centred packing: each layer sits in the hollows of the one below, shifted
        // by half a pitch, so the column starts dense. Its rim grains rest on two grains
        // only and roll off, and the column collapses from its edge inwards. Small random
        // offsets break the lattice's symmetry.
        let pitch = 2.05 * r1;
        let rise = 1.01 * (4.0 * r1 * r1 - 0.5 * pitch * pitch).sqrt();
        let mut rng = Random::new(self.seed);
        let n = (self.column_radius / pitch).ceil() as i64 + 1;
        let layers = ((self.column_height - 2.0 * r1) / rise).floor() as usize + 1;
        let (mut x, mut radii) = (Vec::new(), Vec::new());
        for layer in 0..layers {
            let shift = if layer % 2 == 1 { 0.5 * pitch } else { 0.0 };
            for i in -n..=n {
                for j in -n..=n {
                    let (a, b) = (i as f64 * pitch + shift, j as f64 * pitch + shift);
                    if (a * a + b * b).sqrt() + r1 > self.column_radius {
                        continue;
                    }
                    let mut jitter = || (rng.uniform() - 0.5) * 0.02 * pitch;
                    let (da, db) = (jitter(), jitter());
                    x.push([a + da, b + db, r1 * 1.01 + layer as f64 * rise]);
                    radii.push(r0 + (r1 - r0) * rng.uniform());
                }
            }
        }
        let w = self.floor_half_width;
        let speed = (2.0 * self.gravity * self.column_height).sqrt();
        Granular::new(
            x,
            radii,
            self.material,
            self.gravity,
            &WallBox {
                lo: [-w, -w, 0.0],
                hi: [w, w, self.column_height],
                faces: vec![(2, false)],
            },
            speed,
            GranularNames::default(),
        )
    }
}

/// The heap's surface: (distance from the axis, height of the highest grain's top) in
/// rings two grain radii wide around the axis (the grains' mean position in the floor's
/// plane), from the axis outwards; a ring without grains has height 0.
pub fn heap_surface<T: Real>(g: &DemParticles<T, 3>) -> Vec<(f64, f64)> {
    let largest = g.radius.iter().map(|r| r.f64()).fold(0.0, f64::max);
    let ring = 2.0 * largest;
    let n = g.x.len().max(1) as f64;
    let (cx, cy) = g.x.iter().fold((0.0, 0.0), |(a, b), p| {
        (a + p[0].f64() / n, b + p[1].f64() / n)
    });
    let mut top: Vec<f64> = Vec::new();
    for (p, r) in g.x.iter().zip(&g.radius) {
        let d = ((p[0].f64() - cx).powi(2) + (p[1].f64() - cy).powi(2)).sqrt();
        let bin = (d / ring) as usize;
        if top.len() <= bin {
            top.resize(bin + 1, 0.0);
        }
        top[bin] = top[bin].max(p[2].f64() + r.f64());
    }
    top.iter()
        .enumerate()
        .map(|(i, z)| ((i as f64 + 0.5) * ring, *z))
        .collect()
}

/// The heap's angle of repose, in degrees: the slope of `heap_surface` fitted by least
/// squares from where it lies below 80 % of the heap's height out to the heap's foot, the
/// first ring less than two grains high (or below 20 % of the heap). The grains that ran
/// out beyond the foot lie in a layer one or two grains thick, which is not the slope.
pub fn angle_of_repose<T: Real>(g: &DemParticles<T, 3>) -> f64 {
    let largest = g.radius.iter().map(|r| r.f64()).fold(0.0, f64::max);
    let surface = heap_surface(g);
    let height = surface.iter().map(|p| p.1).fold(0.0, f64::max);
    let foot = (0.2 * height).max(4.0 * largest);
    let points: Vec<(f64, f64)> = surface
        .into_iter()
        .take_while(|p| p.1 >= foot)
        .filter(|p| p.1 <= 0.8 * height)
        .collect();
    if points.len() < 2 {
        return f64::NAN;
    }
    let m = points.len() as f64;
    let (sx, sy) = points
        .iter()
        .fold((0.0, 0.0), |s, p| (s.0 + p.0, s.1 + p.1));
    let (mx, my) = (sx / m, sy / m);
    let sxy: f64 = points.iter().map(|p| (p.0 - mx) * (p.1 - my)).sum();
    let sxx: f64 = points.iter().map(|p| (p.0 - mx).powi(2)).sum();
    (-sxy / sxx).atan().to_degrees()
}

/// A granular run: the energies in time, sampled every `every` seconds.
pub struct GranularResult<T: Real, const D: usize, K: Kernel> {
    pub case: Granular<T, D, K>,
    pub stats: RunStats,
    /// The grains' gravitational energy at the start (`stats.energy` has the series).
    pub initial_potential: f64,
}

pub fn run_granular<T: Real, const D: usize, K: Kernel>(
    case: Granular<T, D, K>,
    opts: &RunOptions,
    steps_per_contact: f64,
) -> Result<GranularResult<T, D, K>> {
    if !(steps_per_contact >= 5.0 && steps_per_contact.is_finite()) {
        return input(format!(
            "--steps-per-contact must be at least 5 (20 to 50 is usual), got {steps_per_contact}"
        ));
    }
    let mut case = case;
    let step = step_size(case.contact_time, steps_per_contact);
    let initial_potential = potential_energy(case.grains());
    let stats = run_scene(&mut case.scene, opts, step, &mut NoProbe)?;
    Ok(GranularResult {
        case,
        stats,
        initial_potential,
    })
}

/// The flags of the granular examples.
#[derive(Clone, Debug, clap::Args)]
pub struct DemArgs {
    /// Normal contact law: linear (spring-dashpot) or hertz.
    #[arg(long, value_parser = crate::cli::named::<ContactKind>(), default_value = "linear")]
    pub contact: ContactKind,
    /// Normal stiffness of the linear law (N/m, per metre of thickness in 2D) [default: the case's own].
    #[arg(long)]
    pub stiffness: Option<f64>,
    /// Young's modulus of the grains for the Hertz law (Pa).
    #[arg(long, default_value_t = 1e7)]
    pub young: f64,
    /// Poisson's ratio of the grains for the Hertz law.
    #[arg(long, default_value_t = 0.3)]
    pub poisson: f64,
    /// Coefficient of restitution, in (0, 1].
    #[arg(long, default_value_t = 0.5)]
    pub restitution: f64,
    /// Coulomb friction coefficient (0: no friction, no rotation).
    #[arg(long, default_value_t = 0.5)]
    pub friction: f64,
    /// Friction below the Coulomb bound: spring (Cundall & Strack's tangential spring,
    /// kept per contact: a grain at rest stays) or regularised (a viscous slip force, no
    /// contact history: a loaded grain creeps).
    #[arg(long, value_parser = crate::cli::named::<FrictionModel>(), default_value = "spring")]
    pub friction_model: FrictionModel,
    /// Rolling resistance coefficient (0: none; needs friction).
    #[arg(long, default_value_t = 0.2)]
    pub rolling: f64,
    /// Background damping rate (1/s; 0: none).
    #[arg(long, default_value_t = 0.0)]
    pub damping: f64,
    /// Time steps per contact time.
    #[arg(long, default_value_t = 30.0)]
    pub steps_per_contact: f64,
    /// Write the starting grains (their centres and `radius`) to this CSV and stop,
    /// without running: a scene file's `[grains] particles` starts from such a file.
    #[arg(long, value_name = "FILE")]
    pub write_grains: Option<std::path::PathBuf>,
    #[command(flatten)]
    pub run: crate::cli::RunArgs,
}

impl DemArgs {
    /// The contact model's settings (what the flags chose; the material's own stiffness
    /// where `--stiffness` is not given is the case's, and not repeated here).
    pub fn add_settings(&self, s: &mut crate::examples::Settings) {
        use crate::cli::number;
        s.insert("contact".into(), self.contact.name().into());
        if let Some(k) = self.stiffness {
            s.insert("stiffness".into(), number(k));
        }
        if self.contact == ContactKind::Hertz {
            s.insert("young".into(), number(self.young));
            s.insert("poisson".into(), number(self.poisson));
        }
        s.insert("restitution".into(), number(self.restitution));
        s.insert("friction".into(), number(self.friction));
        s.insert("friction_model".into(), self.friction_model.name().into());
        s.insert("rolling".into(), number(self.rolling));
        s.insert("damping".into(), number(self.damping));
        s.insert("steps_per_contact".into(), number(self.steps_per_contact));
    }

    /// The case's material with the flags applied.
    pub fn material(&self, case: GrainMaterial) -> Result<GrainMaterial> {
        let stiffness = match (self.stiffness, case.law) {
            (Some(k), _) => k,
            (None, ContactLaw::Linear { stiffness }) => stiffness,
            (None, _) => 0.0,
        };
        let m = GrainMaterial {
            law: ContactLaw::new(self.contact, stiffness, self.young, self.poisson),
            restitution: self.restitution,
            friction: self.friction,
            contact_history: self.friction_model == FrictionModel::Spring,
            rolling: self.rolling,
            damping: self.damping,
            ..case
        };
        m.check()?;
        Ok(m)
    }

    /// The flags of `RunArgs` that mean nothing without a smoothing kernel are refused.
    pub fn check(&self) -> Result<()> {
        refuse_kernel_flags(&self.run)
    }
}

/// `--kernel` and `--smoothing-length` mean nothing to grains (an example's or a scene
/// file's): they are refused.
pub fn refuse_kernel_flags(run: &crate::cli::RunArgs) -> Result<()> {
    if run.kernel.is_some() || run.smoothing_length.is_some() {
        return input("DEM has no smoothing kernel: --kernel and --smoothing-length do not apply");
    }
    Ok(())
}

/// What `dem_rectangular_tank_2d` and `dem_collapsing_column_3d` do after building their
/// case: run it, write `energy.csv`, the VTK series and `summary.json` with `extra` keys
/// the case adds from the final state.
pub fn run_example<T: Real, const D: usize, K: Kernel>(
    args: &DemArgs,
    case: Granular<T, D, K>,
    name: &str,
    t_end: f64,
    extra: impl FnOnce(&Granular<T, D, K>) -> Vec<(&'static str, f64)>,
) -> Result<crate::examples::Summary> {
    use serde_json::json;
    if let Some(path) = &args.write_grains {
        write_grains(case.grains(), path)?;
        eprintln!(
            "{} grains written to {}; nothing run",
            case.grains().x.len(),
            path.display()
        );
        return Ok(crate::examples::Summary::new());
    }
    let a = &args.run;
    let out = args.run.out_or(name);
    let t_end = a.t_end.unwrap_or(t_end);
    let integrator = a.integrator_or(Integrator::VerletKdk)?;
    let mut settings = a.settings(None, integrator, None, t_end);
    args.add_settings(&mut settings);
    let opts = a.options(
        t_end,
        integrator,
        a.cfl_for(integrator)?,
        Some((&out, t_end / 50.0)),
    );
    let threads = a.threads()?;
    let r = a
        .pool()?
        .install(|| run_granular(case, &opts, args.steps_per_contact))?;
    let case = &r.case;
    let mut s = crate::summary::summary(&case.scene, &r.stats, threads, &settings, opts.backend);
    let m = &case.material;
    s.insert("grains".into(), json!(case.grains().x.len()));
    s.insert("contact_law".into(), json!(m.law.name()));
    s.insert("restitution".into(), json!(m.restitution));
    s.insert("friction".into(), json!(m.friction));
    s.insert("rolling_resistance".into(), json!(m.rolling));
    s.insert("contact_time".into(), json!(case.contact_time));
    s.insert("steps_per_contact".into(), json!(args.steps_per_contact));
    let ke = case.kinetic_energy();
    let pe0 = r.initial_potential;
    let pe1 = potential_energy(case.grains());
    s.insert("final_kinetic_energy".into(), json!(ke));
    s.insert("potential_energy_released".into(), json!(pe0 - pe1));
    let overlap = case.largest_overlap_fraction();
    s.insert("largest_overlap_over_radius".into(), json!(overlap));
    let extras = extra(case);
    for (k, v) in &extras {
        s.insert((*k).into(), json!(v));
    }
    // The kinetic energy's decay once the grains have landed: its largest value over the
    // run's last fifth, relative to the energy released (a settled pile tends to zero).
    let rows = r.stats.energy.as_ref().map_or(&[][..], |e| &e.rows[..]);
    let last_fifth = rows
        .iter()
        .filter(|row| row[0] >= 0.8 * r.stats.t)
        .map(|row| row[1])
        .fold(0.0, f64::max);
    s.insert(
        "late_kinetic_energy_over_released".into(),
        json!(last_fifth / (pe0 - pe1).max(1e-300)),
    );
    crate::summary::write(&out.join("summary.json"), &s)?;
    eprintln!(
        "{} grains, {} steps ({:.1} s wall): kinetic energy {ke:.3e} J of {:.3e} J released, largest overlap {:.2} % of a radius{}",
        case.grains().x.len(),
        r.stats.time_steps,
        r.stats.wall_seconds,
        pe0 - pe1,
        100.0 * overlap,
        extras
            .iter()
            .map(|(k, v)| format!(", {k} {v:.2}"))
            .collect::<String>()
    );
    eprintln!("output in {}", out.display());
    Ok(s)
}

/// The grains' centres and radii as a CSV table (`x,y[,z],radius`, each number in the
/// fewest digits that read back to it), as `ParticleSet::read_csv` reads it.
pub fn write_grains<T: Real, const D: usize>(
    g: &DemParticles<T, D>,
    path: &std::path::Path,
) -> Result<()> {
    let header: Vec<String> = ["x", "y", "z"][..D]
        .iter()
        .chain(&["radius"])
        .map(|s| s.to_string())
        .collect();
    let rows: Vec<Vec<f64>> =
        g.x.iter()
            .zip(&g.radius)
            .map(|(x, r)| x.iter().map(|v| v.f64()).chain([r.f64()]).collect())
            .collect();
    crate::probes::write_table(path, &header, &rows)
}

/// One grain meeting a flat floor head-on, without gravity: a disc (2D) for the linear law,
/// a sphere (3D) for Hertz's (which is refused in 2D). The coefficient of restitution and
/// the contact's duration have closed forms to compare with.
#[derive(Clone, Debug)]
pub struct ImpactSetup {
    pub radius: f64,
    pub speed: f64,
    pub material: GrainMaterial,
}

impl Default for ImpactSetup {
    fn default() -> Self {
        ImpactSetup {
            radius: 0.005,
            speed: 0.5,
            material: GrainMaterial {
                density: 2500.0,
                law: ContactLaw::Linear { stiffness: 4e7 },
                restitution: 0.5,
                friction: 0.0,
                contact_history: false,
                rolling: 0.0,
                damping: 0.0,
            },
        }
    }
}

/// What the impact measured.
pub struct ImpactResult<T: Real, const D: usize, K: Kernel> {
    pub scene: Scene<T, D, K>,
    pub stats: RunStats,
    /// The rebound speed over the impact speed.
    pub restitution: f64,
    /// The time the grain overlapped the floor (crossings interpolated between steps).
    pub contact_time: f64,
    /// The closed-form contact time (linear law: exact; Hertz: exact when elastic).
    pub analytic_contact_time: f64,
    /// (t, height of the centre) at every step.
    pub track: Vec<(f64, f64)>,
}

impl ImpactSetup {
    /// The grain 5 % of a radius above the floor (a tile's centre, not an edge), moving
    /// down at the impact speed, without gravity: the systems `grain` and `floor`.
    pub fn build<T: Real, const D: usize, K: Kernel>(&self) -> Result<Granular<T, D, K>> {
        let (r, v) = (self.radius, self.speed);
        let mut x = [0.0; D];
        x[D - 1] = r + self.gap();
        let (mut lo, hi) = ([-21.0 * r; D], [21.0 * r; D]);
        lo[D - 1] = 0.0;
        let floor = WallBox {
            lo,
            hi,
            faces: vec![(D - 1, false)],
        };
        let names = GranularNames {
            grains: "grain",
            walls: "floor",
        };
        let mut case = Granular::new(vec![x], vec![r], self.material, 0.0, &floor, v, names)?;
        case.scene.get_mut(case.grains).v = vec![Vector::from_fn(|k, _| {
            T::of(if k == D - 1 { -v } else { 0.0 })
        })];
        Ok(case)
    }

    /// The gap between the grain and the floor at the start.
    pub fn gap(&self) -> f64 {
        0.05 * self.radius
    }

    /// Runs the impact at `steps_per_contact` steps per analytic contact time, from a gap of
    /// 5 % of a radius to three contact times after the touch.
    pub fn run<T: Real, const D: usize, K: Kernel>(
        &self,
        opts: &RunOptions,
        steps_per_contact: f64,
    ) -> Result<ImpactResult<T, D, K>> {
        if !(steps_per_contact >= 5.0 && steps_per_contact.is_finite()) {
            return input(format!(
                "--steps-per-contact must be at least 5, got {steps_per_contact}"
            ));
        }
        let (r, v, gap) = (self.radius, self.speed, self.gap());
        let case = self.build::<T, D, K>()?;
        let (mut scene, grain, analytic) = (case.scene, case.grains, case.contact_time);
        let step = step_size(analytic, steps_per_contact);
        let dt = analytic / steps_per_contact;
        let opts = RunOptions {
            t_end: opts.t_end.min(gap / v + 3.0 * analytic),
            ..opts.clone()
        };
        let mut track = Vec::new();
        // A sample at every step (the GPU stops for each).
        let mut probe = Every::new(dt, |scene: &Scene<T, D, K>, state: &RunState| {
            track.push((state.t, scene.get(grain).x[0][D - 1].f64()));
            Ok(())
        });
        let stats = run_scene(&mut scene, &opts, step, &mut probe)?;
        let g = scene.get(grain);
        if g.x[0][D - 1].f64() <= r {
            return input(format!(
                "the grain still touches the floor at t = {} s: run longer than {} s",
                stats.t,
                gap / v + 3.0 * analytic
            ));
        }
        let restitution = g.v[0][D - 1].f64() / v;
        let crossing = |a: (f64, f64), b: (f64, f64)| a.0 + (r - a.1) * (b.0 - a.0) / (b.1 - a.1);
        let touch = track.windows(2).find(|w| w[0].1 >= r && w[1].1 < r);
        let leave = track.windows(2).find(|w| w[0].1 < r && w[1].1 >= r);
        let contact_time = match (touch, leave) {
            (Some(a), Some(b)) => crossing(b[0], b[1]) - crossing(a[0], a[1]),
            _ => f64::NAN,
        };
        Ok(ImpactResult {
            scene,
            stats,
            restitution,
            contact_time,
            analytic_contact_time: analytic,
            track,
        })
    }
}
