//! Our dam break against PySPH's on this machine, back to back in one run, and how our
//! cost grows with the particle count. Figures, not assertions: machines are shared and
//! noisy, so the peer is run in the same session, right after our own runs.
//!
//! Side by side: TrixiParticles' 2D dam break at `--particles-per-height` (200: 94,988
//! particles) with h = 1.3 dp (about 21 neighbours, as PySPH's), velocity Verlet (one
//! right-hand side per step), no output, to `--t-end`; PySPH 1.0b2's `dam_break_2d` through
//! `../shared/peers/pysph_dam_break.sh DX T_END THREADS` (installed into a virtual
//! environment on first use, about 3 minutes). Each of our runs prints where its time
//! went: the grid build, the clearing, each pass, the integration and the cell sort.
//!
//! 3D: PySPH's `dam_break_3d` (through `peers/pysph_dam_break_3d.sh`) and ours in the same
//! tank at the same spacing and h = 1.3 dp (about 74 neighbours), compared per fluid
//! particle and right-hand side (its integrator makes two a step).
//!
//! Scaling: the default dam break (h = dp, Carpenter-Kennedy 2N54) at about 1e5, 1e6
//! and 1e7 particles for a few steps each: time per step, particle-RHS/s and bytes per
//! particle (the fields, and the process's peak resident memory).
//!
//! `cargo run --release --example benchmark_peers`

use clap::{Parser, ValueEnum};
use serde_json::{json, Value};
use sph::integrators::{Backend, Integrator, StepSize};
use sph::methods::kernels::WendlandC2;
use sph::scene::PhaseTimes;
use sph::scenes::tank::TankSetup;
use sph::{Kernel, Real};
use std::path::PathBuf;
use std::process::Command;

#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
enum Precision {
    F64,
    F32,
}

#[derive(Parser, Debug)]
#[command(
    about = "Our 2D dam break against PySPH's, side by side, and our cost over 1e5 to 1e7 particles",
    long_about = None
)]
struct Cli {
    /// Fluid particles across the column height of the side-by-side runs.
    #[arg(long, default_value_t = 200)]
    particles_per_height: usize,
    /// Simulated seconds of the side-by-side runs (ours and PySPH's).
    #[arg(long, default_value_t = 0.01)]
    t_end: f64,
    /// Thread counts of the side-by-side runs.
    #[arg(long, value_delimiter = ',', default_value = "1,2")]
    threads: Vec<usize>,
    /// Our precisions in the side-by-side runs.
    #[arg(long, value_enum, value_delimiter = ',', default_value = "f64,f32")]
    precision: Vec<Precision>,
    /// PySPH's particle spacing (0.005 gives 89,450 particles, as ours at 200 per height).
    #[arg(long, default_value_t = 0.005)]
    pysph_dx: f64,
    /// The script that runs PySPH [default: ../shared/peers/pysph_dam_break.sh beside the
    /// project].
    #[arg(long)]
    pysph: Option<PathBuf>,
    /// Leave PySPH out (our runs and the scaling only).
    #[arg(long)]
    no_peers: bool,
    /// The 3D comparison's particle spacing, ours and PySPH's (0.02 m: about 84,000
    /// fluid particles).
    #[arg(long, default_value_t = 0.02)]
    spacing_3d: f64,
    /// Leave the 3D comparison out.
    #[arg(long)]
    no_3d: bool,
    /// The script that runs PySPH's 3D dam break [default: peers/pysph_dam_break_3d.sh].
    #[arg(long)]
    pysph_3d: Option<PathBuf>,
    /// Particle counts of the scaling run (rounded to whole resolutions).
    #[arg(long, value_delimiter = ',', default_value = "1e5,1e6,1e7")]
    scaling: Vec<f64>,
    /// Leave the scaling run out.
    #[arg(long)]
    no_scaling: bool,
    /// Sort the storage by cell every this many steps (0: never; `Scene::set_cell_sort`).
    #[arg(long, default_value_t = sph::scene::DEFAULT_CELL_SORT)]
    cell_sort: usize,
    /// Create the fluid's particles in a random order (what a long run's mixing does to
    /// memory order): shows what the cell sort recovers.
    #[arg(long)]
    shuffle: bool,
    /// Timed steps per scaling run (after one untimed step).
    #[arg(long, default_value_t = 3)]
    scaling_steps: usize,
    /// Write the figures as JSON here (benchmark_peers.json).
    #[arg(long)]
    out: Option<PathBuf>,
}

/// One of our side-by-side runs.
struct Ours {
    precision: &'static str,
    threads: usize,
    particles: usize,
    steps: u64,
    seconds: f64,
    phases: PhaseTimes,
    passes: Vec<(String, f64)>,
}

impl Ours {
    fn rate(&self) -> f64 {
        self.particles as f64 * self.steps as f64 / self.seconds
    }
}

struct Peer {
    threads: usize,
    particles: usize,
    steps: u64,
    seconds: f64,
}

impl Peer {
    fn rate(&self) -> f64 {
        self.particles as f64 * self.steps as f64 / self.seconds
    }
}

fn pool(threads: usize) -> sph::Result<sph::rayon_pool::ThreadPool> {
    sph::rayon_pool::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .map_err(|e| sph::Error::Input(format!("cannot start {threads} threads: {e}")))
}

fn ours<T: Real, K: Kernel>(cli: &Cli, threads: usize) -> sph::Result<Ours> {
    let mut setup = TankSetup::dam_break(cli.particles_per_height);
    setup.smoothing_factor = 1.3;
    pool(threads)?.install(|| {
        let mut tank = setup.build::<T, K>()?;
        prepare(&mut tank, cli);
        let integrator = Integrator::VerletKdk;
        let step = StepSize::cfl(integrator.default_cfl());
        let stats = sph::driver::run(&mut tank.scene, integrator, step, cli.t_end, &mut [])?;
        Ok(Ours {
            precision: T::NAME,
            threads,
            particles: tank.scene.particles(),
            steps: stats.time_steps,
            seconds: stats.wall_seconds,
            phases: tank.scene.times(),
            passes: tank.scene.pass_times(),
        })
    })
}

/// The run's cell-sort interval, and the fluid shuffled if asked.
fn prepare<T: Real, K: Kernel>(tank: &mut sph::scenes::tank::TankScene<T, K>, cli: &Cli) {
    tank.scene.set_cell_sort(cli.cell_sort);
    if cli.shuffle {
        tank.shuffle_fluid(1);
    }
}

fn print_profile(o: &Ours) {
    let p = &o.phases;
    let total = p.total().max(1e-300);
    let share = |t: f64| 100.0 * t / total;
    println!(
        "    grid build {:.1} %, clearing {:.1} %, passes {:.1} %, integration {:.1} % (of which the watchdog {:.1} %), cell sort {:.1} %",
        share(p.neighbor_search),
        share(p.clearing),
        share(p.interactions),
        share(p.integration),
        share(p.watchdog),
        share(p.sorting)
    );
    for (pass, t) in &o.passes {
        println!("      {:>5.1} %  {pass}", share(*t));
    }
}

/// Runs one of the peers' scripts (`bash SCRIPT DX T_END THREADS`) and returns its last
/// line that starts with `tag`, as `key=value` pairs.
fn peer_line(
    script: &PathBuf,
    tag: &str,
    dx: f64,
    t_end: f64,
    threads: usize,
) -> sph::Result<Vec<(String, f64)>> {
    let out = Command::new("bash")
        .arg(script)
        .args([dx.to_string(), t_end.to_string(), threads.to_string()])
        .output()
        .map_err(|e| sph::Error::Io(script.display().to_string(), e))?;
    let text = String::from_utf8_lossy(&out.stdout);
    let line = text.lines().rev().find(|l| l.starts_with(tag));
    let Some(line) = line.filter(|_| out.status.success()) else {
        return sph::input(format!(
            "{} failed ({}): {}{}",
            script.display(),
            out.status,
            text,
            String::from_utf8_lossy(&out.stderr)
        ));
    };
    Ok(line
        .split_whitespace()
        .filter_map(|kv| {
            let (k, v) = kv.split_once('=')?;
            Some((k.to_string(), v.parse().ok()?))
        })
        .collect())
}

/// The value of `key` in a peer's line.
fn value(line: &[(String, f64)], key: &str) -> sph::Result<f64> {
    line.iter()
        .find(|(k, _)| k == key)
        .map(|(_, v)| *v)
        .ok_or_else(|| sph::Error::Input(format!("PySPH's script printed no {key}= ({line:?})")))
}

/// PySPH through the peers' script; its last line is
/// `pysph particles=N steps=S seconds=T particle_steps_per_second=R`.
fn peer(script: &PathBuf, dx: f64, t_end: f64, threads: usize) -> sph::Result<Peer> {
    eprintln!("running PySPH ({threads} thread(s)); the first run installs it (about 3 minutes)");
    let line = peer_line(script, "pysph ", dx, t_end, threads)?;
    Ok(Peer {
        threads,
        particles: value(&line, "particles")? as usize,
        steps: value(&line, "steps")? as u64,
        seconds: value(&line, "seconds")?,
    })
}

/// The dam break's resolution nearest to `particles` (fluid 2 n^2, walls about 75 n).
fn resolution_for(particles: f64) -> usize {
    (((75.0f64 * 75.0 + 8.0 * particles).sqrt() - 75.0) / 4.0)
        .round()
        .max(2.0) as usize
}

/// The process's peak resident memory in bytes (Linux), if it can be read.
fn peak_resident_bytes() -> Option<f64> {
    let status = std::fs::read_to_string("/proc/self/status").ok()?;
    let line = status.lines().find(|l| l.starts_with("VmHWM:"))?;
    let kb: f64 = line.split_whitespace().nth(1)?.parse().ok()?;
    Some(kb * 1024.0)
}

fn scaling_row(cli: &Cli, particles: f64, steps: usize) -> sph::Result<Value> {
    let pph = resolution_for(particles);
    let mut tank = TankSetup::dam_break(pph).build::<f64, WendlandC2>()?;
    prepare(&mut tank, cli);
    let integrator = Integrator::CarpenterKennedy2N54;
    let rule = StepSize::cfl(integrator.default_cfl());
    let rhs0 = tank.scene.rhs_evaluations();
    let seconds = sph::driver::time_steps(Backend::Cpu, &mut tank.scene, integrator, &rule, steps)?;
    // One untimed step first: five right-hand sides of 2N54.
    let rhs = (tank.scene.rhs_evaluations() - rhs0).saturating_sub(5);
    let n = tank.scene.particles();
    let field_bytes = tank.scene.bytes() as f64 / n as f64;
    let resident = peak_resident_bytes().map(|b| b / n as f64);
    let rate = n as f64 * rhs as f64 / seconds;
    println!(
        "{:>10} particles ({pph:>5} per height)  {:>8.3} s/step  {:>6.2} M particle-RHS/s  {:>5.0} B/particle in fields, {} peak resident",
        n,
        seconds / steps as f64,
        rate / 1e6,
        field_bytes,
        resident.map_or("?".into(), |b| format!("{b:.0} B/particle")),
    );
    Ok(json!({
        "particles": n, "particles_per_height": pph, "steps": steps,
        "seconds_per_step": seconds / steps as f64, "particle_rhs_per_second": rate,
        "field_bytes_per_particle": field_bytes, "peak_resident_bytes_per_particle": resident,
    }))
}

/// PySPH's 3D dam break (SPHERIC Test 2) without its obstacle: water 1.228 x 1.0 x 0.55 m
/// at one end of a tank 3.22 x 1.0 x 1.0 m, c0 = 10 sqrt(2 g 0.55) as PySPH's, h = 1.3 dp
/// (about 74 neighbours with either Wendland kernel), three layers of dummy particles
/// (PySPH: one layer of its own boundary particles), our default fluid terms.
fn dam_break_3d<T: Real>(dp: f64) -> sph::Result<(sph::Scene<T, 3, WendlandC2>, usize)> {
    use sph::scenes::fluid::{add_wcsph, DensityDiffusion, FluidTerms, TaitFluid};
    use sph::setups::lattice;
    let (tank, water, layers, g) = ([3.22, 1.0, 1.0], [1.228, 1.0, 0.55], 3usize, 9.81);
    let cells = |len: f64| (len / dp).round() as usize;
    let fluid_x = lattice::<T, 3>(dp, [0.5 * dp; 3], water.map(cells))?;
    let l = layers as f64;
    let mut counts = tank.map(|v| cells(v) + 2 * layers);
    counts[2] = cells(tank[2]) + layers;
    let inner = |x: &sph::Vector<f64, 3>| (0..3).all(|k| x[k] > 0.0 && (k == 2 || x[k] < tank[k]));
    let wall_x: Vec<sph::Vector<T, 3>> = lattice::<f64, 3>(dp, [(0.5 - l) * dp; 3], counts)?
        .into_iter()
        .filter(|x| !inner(x))
        .map(|x| x.map(T::of))
        .collect();
    let tait = TaitFluid {
        rho0: 1000.0,
        c0: 10.0 * (2.0 * g * water[2]).sqrt(),
        gamma: 7.0,
    };
    let volume = dp.powi(3);
    let gravity = sph::Vector::<T, 3>::from([T::zero(), T::zero(), T::of(-g)]);
    let mut fluid = tait.fluid(fluid_x, volume, |x| 1000.0 * g * (water[2] - x[2].f64()));
    let terms = FluidTerms::wcsph_continuity(DensityDiffusion::MolteniColagrossi, 0.02, 0.1, true);
    fluid.alpha = T::of(0.02);
    fluid.delta = T::of(0.1);
    fluid.g = gravity;
    let wall = tait.walls(wall_x, volume, gravity);
    let mut scene = sph::Scene::<T, 3, WendlandC2>::new(1.3 * dp)?;
    let f = scene.add("fluid", fluid);
    let w = scene.add("wall", wall);
    add_wcsph(&mut scene, f, Some(w), &terms);
    Ok((scene, f.index))
}

/// Our 3D run: fluid particles, all particles, steps, evaluations, seconds.
fn ours_3d(cli: &Cli, threads: usize) -> sph::Result<(usize, usize, u64, u64, f64)> {
    pool(threads)?.install(|| {
        let (mut scene, fluid) = dam_break_3d::<f64>(cli.spacing_3d)?;
        scene.set_cell_sort(cli.cell_sort);
        let integrator = Integrator::VerletKdk;
        let step = StepSize::cfl(integrator.default_cfl());
        let stats = sph::driver::run(&mut scene, integrator, step, cli.t_end, &mut [])?;
        print_profile(&Ours {
            precision: "f64",
            threads,
            particles: scene.particles(),
            steps: stats.time_steps,
            seconds: stats.wall_seconds,
            phases: scene.times(),
            passes: scene.pass_times(),
        });
        Ok((
            scene.system(fluid).len(),
            scene.particles(),
            stats.time_steps,
            stats.rhs_evaluations,
            stats.wall_seconds,
        ))
    })
}

/// PySPH's 3D run through our script; its last line is
/// `pysph3d particles=N fluid=F steps=S evaluations=E seconds=T`.
fn peer_3d(
    script: &PathBuf,
    dx: f64,
    t_end: f64,
    threads: usize,
) -> sph::Result<(usize, usize, u64, u64, f64)> {
    eprintln!("running PySPH's 3D dam break ({threads} thread(s))");
    let line = peer_line(script, "pysph3d ", dx, t_end, threads)?;
    Ok((
        value(&line, "fluid")? as usize,
        value(&line, "particles")? as usize,
        value(&line, "steps")? as u64,
        value(&line, "evaluations")? as u64,
        value(&line, "seconds")?,
    ))
}

/// The 3D comparison, per thread count: fluid-particle evaluations per second (PySPH's
/// EPEC makes two evaluations a step, our Verlet one; our walls have three layers to its
/// one, so rates over all particles would flatter us).
fn compare_3d(cli: &Cli, script: &PathBuf) -> sph::Result<Vec<Value>> {
    println!(
        "\n3D dam break (PySPH's dam_break_3d without the obstacle), dp = {} m, h = 1.3 dp, t_end = {} s",
        cli.spacing_3d, cli.t_end
    );
    println!("\n| code | threads | fluid | all particles | steps | evaluations | wall s | M fluid-particle evaluations/s | vs PySPH |");
    println!("|---|---|---|---|---|---|---|---|---|");
    let mut rows = Vec::new();
    for &threads in &cli.threads {
        let o = ours_3d(cli, threads)?;
        let q = if cli.no_peers {
            None
        } else {
            Some(peer_3d(script, cli.spacing_3d, cli.t_end, threads)?)
        };
        let rate = |r: &(usize, usize, u64, u64, f64)| r.0 as f64 * r.3 as f64 / r.4;
        for (code, r) in [("sph f64", Some(o)), ("PySPH f64", q)] {
            let Some(r) = r else { continue };
            let ratio = q.map_or("".into(), |q| format!("{:.2}x", rate(&r) / rate(&q)));
            println!(
                "| {code} | {threads} | {} | {} | {} | {} | {:.2} | {:.3} | {ratio} |",
                r.0,
                r.1,
                r.2,
                r.3,
                r.4,
                rate(&r) / 1e6
            );
            rows.push(json!({
                "code": code, "threads": threads, "fluid_particles": r.0, "particles": r.1,
                "steps": r.2, "evaluations": r.3, "wall_seconds": r.4,
                "fluid_particle_evaluations_per_second": rate(&r),
            }));
        }
    }
    Ok(rows)
}

fn run(cli: &Cli) -> sph::Result<()> {
    if cli.particles_per_height < 2 {
        return sph::input("--particles-per-height must be at least 2");
    }
    if !(cli.t_end > 0.0 && cli.t_end.is_finite()) {
        return sph::input(format!("--t-end must be positive, got {}", cli.t_end));
    }
    if cli.threads.contains(&0) || cli.scaling_steps == 0 {
        return sph::input("--threads and --scaling-steps must be at least 1");
    }
    let script = cli.pysph.clone().unwrap_or_else(|| {
        PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../shared/peers/pysph_dam_break.sh")
    });
    if !cli.no_peers && !script.exists() {
        return sph::input(format!(
            "PySPH's script {} is not there: give --pysph PATH, or --no-peers",
            script.display()
        ));
    }

    println!(
        "2D dam break, {} particles per height, h = 1.3 dp, Verlet, t_end = {} s, no output",
        cli.particles_per_height, cli.t_end
    );
    let mut mine = Vec::new();
    let mut peers = Vec::new();
    for &threads in &cli.threads {
        for &p in &cli.precision {
            let o = match p {
                Precision::F64 => ours::<f64, WendlandC2>(cli, threads)?,
                Precision::F32 => ours::<f32, WendlandC2>(cli, threads)?,
            };
            println!(
                "  sph {} {} thread(s): {} particles, {} steps, {:.2} s, {:.2} M particle-steps/s",
                o.precision,
                threads,
                o.particles,
                o.steps,
                o.seconds,
                o.rate() / 1e6
            );
            print_profile(&o);
            mine.push(o);
        }
        if !cli.no_peers {
            let q = peer(&script, cli.pysph_dx, cli.t_end, threads)?;
            println!(
                "  PySPH f64 {} thread(s): {} particles, {} steps, {:.2} s, {:.2} M particle-steps/s",
                threads,
                q.particles,
                q.steps,
                q.seconds,
                q.rate() / 1e6
            );
            peers.push(q);
        }
    }

    println!("\n| code | threads | particles | steps | wall s | M particle-steps/s | vs PySPH |");
    println!("|---|---|---|---|---|---|---|");
    for &threads in &cli.threads {
        let peer = peers.iter().find(|q| q.threads == threads);
        for o in mine.iter().filter(|o| o.threads == threads) {
            let ratio = peer.map_or("".into(), |q| format!("{:.2}x", o.rate() / q.rate()));
            println!(
                "| sph {} | {threads} | {} | {} | {:.2} | {:.2} | {ratio} |",
                o.precision,
                o.particles,
                o.steps,
                o.seconds,
                o.rate() / 1e6
            );
        }
        if let Some(q) = peer {
            println!(
                "| PySPH f64 | {threads} | {} | {} | {:.2} | {:.2} | 1 |",
                q.particles,
                q.steps,
                q.seconds,
                q.rate() / 1e6
            );
        }
    }
    for p in &cli.precision {
        let name = if *p == Precision::F64 { "f64" } else { "f32" };
        let at = |t: usize| mine.iter().find(|o| o.threads == t && o.precision == name);
        if let (Some(one), Some(two)) = (at(1), at(2)) {
            println!(
                "sph {name}: 2 threads {:.2}x 1 thread",
                two.rate() / one.rate()
            );
        }
    }

    let script_3d = cli.pysph_3d.clone().unwrap_or_else(|| {
        PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("peers/pysph_dam_break_3d.sh")
    });
    let three_d = if cli.no_3d {
        Vec::new()
    } else {
        compare_3d(cli, &script_3d)?
    };

    let mut scaling = Vec::new();
    if !cli.no_scaling {
        println!(
            "\nScaling: the default dam break (h = dp, 2N54, f64, all cores), {} timed steps each",
            cli.scaling_steps
        );
        for &n in &cli.scaling {
            if !(n >= 100.0 && n.is_finite()) {
                return sph::input(format!(
                    "--scaling takes particle counts of at least 100, got {n}"
                ));
            }
            scaling.push(scaling_row(cli, n, cli.scaling_steps)?);
        }
    }

    if let Some(dir) = &cli.out {
        let runs: Vec<Value> = mine
            .iter()
            .map(|o| {
                json!({
                    "code": "sph", "precision": o.precision, "threads": o.threads,
                    "particles": o.particles, "steps": o.steps, "wall_seconds": o.seconds,
                    "particle_steps_per_second": o.rate(),
                    "grid_seconds": o.phases.neighbor_search, "clearing_seconds": o.phases.clearing,
                    "passes_seconds": o.phases.interactions, "integration_seconds": o.phases.integration,
                    "sorting_seconds": o.phases.sorting, "watchdog_seconds": o.phases.watchdog,
                    "passes": o.passes.iter().map(|(p, t)| json!({"pass": p, "seconds": t})).collect::<Vec<_>>(),
                })
            })
            .chain(peers.iter().map(|q| {
                json!({
                    "code": "pysph", "precision": "f64", "threads": q.threads,
                    "particles": q.particles, "steps": q.steps, "wall_seconds": q.seconds,
                    "particle_steps_per_second": q.rate(),
                })
            }))
            .collect();
        let mut m = serde_json::Map::new();
        m.insert("runs".into(), json!(runs));
        m.insert("scaling".into(), json!(scaling));
        m.insert("three_d".into(), json!(three_d));
        sph::summary::write(&dir.join("benchmark_peers.json"), &m)?;
    }
    Ok(())
}

fn main() {
    let cli = Cli::parse();
    sph::cli::exit_on_error(run(&cli));
}
