//! The validation cases as functions: the examples add flags and files around them, the
//! tests call them at small resolution and check the results.

use super::tank::{escaped, front, TankScene, TankSetup, MARTIN_MOYCE_A};
use crate::callbacks::{Callback, Progress, RunState, SaveSolution};
use crate::energy::EnergyBudget;
use crate::integrators::{run_on, Backend, Integrator, RunStats, StepSize};
use crate::probes::{PressureSensors, Sensor};
use crate::vtk::VtkFormat;
use crate::{Kernel, Real, Result, Scene};
use std::path::PathBuf;

#[derive(Clone, Debug)]
pub struct RunOptions {
    pub t_end: f64,
    pub integrator: Integrator,
    pub cfl: f64,
    /// VTK output folder and interval (none when `None` or the interval is 0).
    pub vtk: Option<(PathBuf, f64)>,
    /// How the `.vtu` files hold their arrays.
    pub vtk_format: VtkFormat,
    pub quiet: bool,
    pub backend: Backend,
    /// Stop with an error after this many seconds of wall time.
    pub wall_limit: Option<f64>,
    /// The crawl guard's floor, a fraction of the first step (`Scene::step_floor`).
    pub step_floor: f64,
    /// Run Verlet or symplectic Euler where `check_integrator` refuses them.
    pub force_integrator: bool,
    /// Checkpoints into this folder every this many simulated seconds, and at the end.
    pub checkpoint: Option<(PathBuf, f64)>,
    /// The checkpoint to continue from (its file, or the folder holding it).
    pub restart: Option<PathBuf>,
}

impl RunOptions {
    /// A run to `t_end` on `backend` as most tests take it: Carpenter-Kennedy at CFL 0.9,
    /// no VTK, no progress bar, no wall-time limit, the default crawl guard.
    pub fn quiet(t_end: f64, backend: Backend) -> Self {
        RunOptions {
            t_end,
            integrator: Integrator::CarpenterKennedy2N54,
            cfl: 0.9,
            vtk: None,
            vtk_format: VtkFormat::default(),
            quiet: true,
            backend,
            wall_limit: None,
            step_floor: crate::scene::DEFAULT_STEP_FLOOR,
            force_integrator: false,
            checkpoint: None,
            restart: None,
        }
    }
}

/// Stops a run that has taken longer than its wall-time limit.
struct WallLimit(f64);

impl<T: Real, const D: usize, K: Kernel> Callback<T, D, K> for WallLimit {
    fn step(&mut self, _: &Scene<T, D, K>, state: &RunState) -> Result<()> {
        if state.wall_seconds > self.0 {
            return crate::input(format!(
                "stopped at t = {:.6} s (step {}, step size {:.3e} s): the run took more than its wall-time limit of {} s",
                state.t, state.step, state.dt, self.0
            ));
        }
        Ok(())
    }
}

/// A run with nothing to probe (the energy budget and the options' outputs only).
pub struct NoProbe;

impl<T: Real, const D: usize, K: Kernel> Callback<T, D, K> for NoProbe {
    fn needs_state(&self) -> bool {
        false
    }
    fn step(&mut self, _: &Scene<T, D, K>, _: &RunState) -> Result<()> {
        Ok(())
    }
}

/// Samples of the surge front per run: steps land on these times (on the GPU the
/// particles come back for them), so they are few, and the curve is interpolated.
pub const FRONT_SAMPLES: f64 = 200.0;

pub struct CaseResult<T: Real, K: Kernel> {
    pub tank: TankScene<T, K>,
    pub stats: RunStats,
    /// (t, largest fluid x) at `FRONT_SAMPLES` times, starting at t = 0.
    pub front: Vec<(f64, f64)>,
    /// Largest number of fluid particles outside the tank at any sample time.
    pub max_escaped: usize,
    /// Largest |rho / rho0 - 1| of any fluid particle at any sample time.
    pub max_density_deviation: f64,
    /// The wall pressure sensors, where the run sampled them.
    pub sensors: Option<PressureSensors<2>>,
    /// Largest fluid speed at any sample time.
    pub max_speed: f64,
    /// (t, relative L2 error of the pressure against rho0 g (H - y)) at the sample times:
    /// the column at rest's measure (meaningless once the fluid moves).
    pub pressure_l2: Vec<(f64, f64)>,
}

struct Probe {
    front: Vec<(f64, f64)>,
    max_escaped: usize,
    max_density_deviation: f64,
    max_speed: f64,
    pressure_l2: Vec<(f64, f64)>,
    setup: TankSetup,
    fluid: usize,
    tank_size: [f64; 2],
    every: f64,
    next: f64,
}

impl<T: Real, K: Kernel> Callback<T, 2, K> for Probe {
    fn next_time(&self) -> Option<f64> {
        Some(self.next)
    }
    fn start(&mut self, scene: &Scene<T, 2, K>, state: &RunState) -> Result<()> {
        self.next = 0.0;
        self.step(scene, state)
    }
    fn finish(&mut self, scene: &Scene<T, 2, K>, state: &RunState) -> Result<()> {
        if self.front.last().is_none_or(|f| f.0 < state.t) {
            self.next = state.t;
            return self.step(scene, state);
        }
        Ok(())
    }
    fn step(&mut self, scene: &Scene<T, 2, K>, state: &RunState) -> Result<()> {
        if state.t < self.next * (1.0 - 1e-9) {
            return Ok(());
        }
        while self.next <= state.t * (1.0 + 1e-9) {
            self.next += self.every;
        }
        let x = scene.positions(self.fluid);
        self.front.push((state.t, front(x)));
        self.max_escaped = self.max_escaped.max(escaped(x, self.tank_size));
        let rho0 = self.setup.rho0;
        if let Some(crate::FieldData::Scalar(rho)) = scene.field(self.fluid, "rho") {
            let dev = rho
                .iter()
                .map(|r| (r.f64() / rho0 - 1.0).abs())
                .fold(0.0, f64::max);
            self.max_density_deviation = self.max_density_deviation.max(dev);
        }
        self.max_speed = self
            .max_speed
            .max(scene.system(self.fluid).max_speed().f64());
        if let Some(crate::FieldData::Scalar(p)) = scene.field(self.fluid, "p") {
            let profile = hydrostatic_profile(&self.setup, x, p.iter().map(|p| p.f64()));
            self.pressure_l2
                .push((state.t, pressure_l2_error(&profile)));
        }
        Ok(())
    }
}

/// Runs a scene to `opts.t_end` with a probe, the progress bar and the VTK output the
/// options ask for: what every case's run shares.
pub fn run_scene<T: Real, const D: usize, K: Kernel>(
    scene: &mut Scene<T, D, K>,
    opts: &RunOptions,
    step: StepSize,
    probe: &mut dyn Callback<T, D, K>,
) -> Result<RunStats> {
    scene.set_step_floor(opts.step_floor);
    if let Some((dir, every)) = &opts.checkpoint {
        scene.set_checkpoints(dir, *every)?;
    }
    if let Some(path) = &opts.restart {
        scene.set_restart(crate::checkpoint::Checkpoint::read(path)?);
    }
    if !opts.force_integrator {
        check_integrator(scene, opts.integrator)?;
    }
    let mut progress = Progress::new(opts.quiet);
    let mut saver = opts
        .vtk
        .as_ref()
        .filter(|(_, dt)| *dt > 0.0)
        .map(|(dir, dt)| SaveSolution::new(dir, *dt).with_format(opts.vtk_format));
    let mut limit = opts.wall_limit.map(WallLimit);
    let mut energy = EnergyBudget::new(opts.t_end / ENERGY_SAMPLES);
    let mut callbacks: Vec<&mut dyn Callback<T, D, K>> = vec![probe, &mut progress, &mut energy];
    if let Some(s) = saver.as_mut() {
        callbacks.push(s);
    }
    if let Some(l) = limit.as_mut() {
        callbacks.push(l);
    }
    let mut stats = run_on(
        opts.backend,
        scene,
        opts.integrator,
        step,
        opts.t_end,
        &mut callbacks,
    )?;
    if let Some((dir, _)) = &opts.vtk {
        crate::summary::write_csv(
            &dir.join("energy.csv"),
            &energy.log.header(),
            &energy.log.rows,
        )?;
    }
    stats.energy = Some(energy.log);
    Ok(stats)
}

/// The fluids whose density (WCSPH with the continuity equation) or pressure (EDAC) is
/// advanced from a rate that depends on the velocity: (system type, rate field, what it
/// advances).
const ACOUSTIC_RATES: &[(&str, &str, &str)] = &[
    ("WcsphFluid", "d_rho", "density"),
    ("EdacFluid", "d_p", "pressure"),
];

/// Refuses Verlet and symplectic Euler for a scene with such a fluid. Both kick its
/// density (or pressure) and its velocity from one evaluation, and on a sound wave, an
/// oscillation between the two, that is explicit Euler: the wave grows by about
/// 1 + (omega dt)^2 / 2 each step, at every CFL number. Measured: the Martin & Moyce dam
/// break at 16 particles per height blew up (the crawl guard stopped it) at CFL 0.25, 0.2,
/// 0.15 and 0.1, at h/dp from 1 to 2, with either density diffusion or none, while
/// summation density (a function of the positions) ran; EDAC's dam break too. The
/// granular and structure scenes, whose states are positions and velocities, keep them.
/// `--force-integrator` runs them anyway: a strongly viscous flow survives (the channel
/// at Re = 10), and a throughput measurement over a few hundred steps does not see it.
pub fn check_integrator<T: Real, const D: usize, K: Kernel>(
    scene: &mut Scene<T, D, K>,
    integrator: Integrator,
) -> Result<()> {
    if !matches!(
        integrator,
        Integrator::VerletKdk | Integrator::SymplecticEuler
    ) {
        return Ok(());
    }
    scene.prepare()?;
    for index in 0..scene.system_count() {
        let system = scene.system(index);
        let kicked = ACOUSTIC_RATES
            .iter()
            .find(|(ty, rate, _)| system.type_name() == *ty && scene.accumulates(index, rate));
        if let Some((_, _, what)) = kicked {
            return crate::input(format!(
                "--integrator {} cannot run system `{}`: it advances the fluid's {} and its velocity \
                 from one evaluation, which on sound waves is explicit Euler and grows at every CFL \
                 number. Use ck2n54 (the default) or dp54, or, for WCSPH, --density summation \
                 (--force-integrator runs it anyway)",
                integrator.name(),
                scene.name(index),
                what
            ));
        }
    }
    Ok(())
}

/// Samples of the energy budget per run (steps land on them, as on the front's).
pub const ENERGY_SAMPLES: f64 = 200.0;

/// Builds and runs a tank scene to `opts.t_end`.
pub fn run_tank<T: Real, K: Kernel>(
    setup: &TankSetup,
    opts: &RunOptions,
) -> Result<CaseResult<T, K>> {
    run_tank_with_sensors(setup, opts, None)
}

/// The wall pressure sensors of De Courcy et al. (2024), as TrixiParticles'
/// `validation/dam_break_2d` places them (Lobovsky et al. 2014's gauges): on the right
/// wall, 8.4 mm segments centred at y = 6, 30, 60 and 160 mm for H = 0.6 m, scaled by
/// H / 0.6 m.
pub fn wall_sensors(setup: &TankSetup) -> Vec<Sensor<2>> {
    let scale = setup.fluid_size[1] / 0.6;
    let x = setup.tank_size[0];
    [6e-3, 30e-3, 60e-3, 160e-3]
        .iter()
        .enumerate()
        .map(|(k, y)| Sensor {
            name: format!("P{}", k + 1),
            from: [x, (y - 4.2e-3) * scale],
            to: [x, (y + 4.2e-3) * scale],
        })
        .collect()
}

/// What the battery checks of a sensor's signal `(t, p)`, in units of rho0 g H and of
/// the time scale sqrt(H / g): the first arrival (where p first exceeds 0.3 rho0 g H, an
/// impact's rise: the column's own hydrostatic pressure at a gauge before the front arrives
/// is zero), the peak within 0.5 time units after it, the largest isolated spike (a
/// sample above both its neighbours by that much), and the noise: the root mean square
/// of the signal less its running median over 7 samples, which a single spike, chaotic
/// from run to run, moves little.
#[derive(Clone, Copy, Debug, serde::Serialize)]
pub struct SensorSignal {
    pub arrival: Option<f64>,
    pub peak: f64,
    pub largest_spike: f64,
    pub noise: f64,
}

pub fn sensor_signal(series: &[(f64, f64)], pressure_scale: f64, time_scale: f64) -> SensorSignal {
    let p: Vec<f64> = series.iter().map(|s| s.1 / pressure_scale).collect();
    let t: Vec<f64> = series.iter().map(|s| s.0 / time_scale).collect();
    let first = p.iter().position(|&p| p > 0.3);
    let arrival = first.map(|i| t[i]);
    let peak = first.map_or(0.0, |i| {
        (i..p.len())
            .take_while(|&k| t[k] <= t[i] + 0.5)
            .map(|k| p[k])
            .fold(0.0, f64::max)
    });
    let largest_spike = (1..p.len().saturating_sub(1))
        .map(|k| p[k] - p[k - 1].max(p[k + 1]))
        .fold(0.0, f64::max);
    SensorSignal {
        arrival,
        peak,
        largest_spike,
        noise: noise_about_running_median(&p, 3),
    }
}

/// Each gauge's name and signal (`sensor_signal`) from what `sensors` sampled.
pub fn sensor_signals(
    sensors: &PressureSensors<2>,
    pressure_scale: f64,
    time_scale: f64,
) -> Vec<(String, SensorSignal)> {
    sensors
        .sensors
        .iter()
        .enumerate()
        .map(|(k, sensor)| {
            let series: Vec<(f64, f64)> = sensors.rows.iter().map(|r| (r[0], r[k + 1])).collect();
            let signal = sensor_signal(&series, pressure_scale, time_scale);
            (sensor.name.clone(), signal)
        })
        .collect()
}

/// The root mean square of `p` less its median over the `half` samples either side (the
/// ends, without a full window, left out).
fn noise_about_running_median(p: &[f64], half: usize) -> f64 {
    let window = 2 * half + 1;
    if p.len() < window {
        return 0.0;
    }
    let squares: Vec<f64> = p
        .windows(window)
        .map(|w| {
            let mut sorted = w.to_vec();
            sorted.sort_by(f64::total_cmp);
            (w[half] - sorted[half]).powi(2)
        })
        .collect();
    (squares.iter().sum::<f64>() / squares.len() as f64).sqrt()
}

/// As `run_tank`, sampling the `wall_sensors` every `sensors` seconds where given.
pub fn run_tank_with_sensors<T: Real, K: Kernel>(
    setup: &TankSetup,
    opts: &RunOptions,
    sensors: Option<f64>,
) -> Result<CaseResult<T, K>> {
    let mut tank = setup.build::<T, K>()?;
    let step = StepSize::cfl(opts.cfl);
    let mut probe = Probe {
        front: Vec::new(),
        max_escaped: 0,
        max_density_deviation: 0.0,
        max_speed: 0.0,
        pressure_l2: Vec::new(),
        setup: setup.clone(),
        fluid: tank.fluid,
        tank_size: setup.tank_size,
        every: opts.t_end / FRONT_SAMPLES,
        next: 0.0,
    };
    let (stats, sensors) = match sensors {
        Some(every) => {
            let sensors = PressureSensors::new(tank.fluid, wall_sensors(setup), every)?;
            let mut both = (probe, sensors);
            let stats = run_scene(&mut tank.scene, opts, step, &mut both)?;
            probe = both.0;
            (stats, Some(both.1))
        }
        None => (run_scene(&mut tank.scene, opts, step, &mut probe)?, None),
    };
    Ok(CaseResult {
        tank,
        stats,
        front: probe.front,
        max_escaped: probe.max_escaped,
        max_density_deviation: probe.max_density_deviation,
        max_speed: probe.max_speed,
        pressure_l2: probe.pressure_l2,
        sensors,
    })
}

/// The rows of a reference CSV with a header line, each with at least `columns` numbers
/// (rows that are not are skipped).
pub fn reference_rows(text: &str, columns: usize) -> Vec<Vec<f64>> {
    text.lines()
        .skip(1)
        .filter_map(|l| {
            let row: Vec<f64> = l
                .split(',')
                .map(|v| v.trim().parse::<f64>())
                .collect::<std::result::Result<_, _>>()
                .ok()?;
            (row.len() >= columns).then_some(row)
        })
        .collect()
}

/// The experiment's surge front, (T, Z), T = t sqrt(2 g / a), Z = x / a.
pub fn martin_moyce_reference() -> Vec<(f64, f64)> {
    let text = include_str!("../../validation-data/martin_moyce_1952_surge_front.csv");
    reference_rows(text, 2)
        .into_iter()
        .map(|r| (r[0], r[1]))
        .collect()
}

/// Linear interpolation of a time series at t (clamped to its ends).
pub fn interpolate(series: &[(f64, f64)], t: f64) -> f64 {
    match series.iter().position(|p| p.0 >= t) {
        None => series.last().map(|p| p.1).unwrap_or(f64::NAN),
        Some(0) => series[0].1,
        Some(i) => {
            let (a, b) = (series[i - 1], series[i]);
            a.1 + (b.1 - a.1) * (t - a.0) / (b.0 - a.0)
        }
    }
}

/// For every experimental point within the simulated time: (T, Z_experiment, Z_simulated,
/// relative error).
pub fn surge_front_errors(front: &[(f64, f64)], gravity: f64) -> Vec<(f64, f64, f64, f64)> {
    let a = MARTIN_MOYCE_A;
    let scale = (2.0 * gravity / a).sqrt();
    let t_max = front.last().map(|p| p.0).unwrap_or(0.0) * scale;
    martin_moyce_reference()
        .into_iter()
        .filter(|(t, _)| *t <= t_max + 1e-9)
        .map(|(t, z)| {
            let zs = interpolate(front, t / scale) / a;
            (t, z, zs, (zs - z).abs() / z)
        })
        .collect()
}

/// (y, p, p_exact) for every fluid particle, p_exact = rho0 g (H - y).
pub fn pressure_profile<T: Real, K: Kernel>(tank: &TankScene<T, K>) -> Vec<(f64, f64, f64)> {
    hydrostatic_profile(&tank.setup, tank.positions(), tank.pressure())
}

/// (y, p, rho0 g (H - y)) for each of these positions and pressures.
fn hydrostatic_profile<T: Real>(
    s: &TankSetup,
    x: &[crate::Vector<T, 2>],
    p: impl IntoIterator<Item = f64>,
) -> Vec<(f64, f64, f64)> {
    x.iter()
        .zip(p)
        .map(|(x, p)| {
            let y = x[1].f64();
            (y, p, s.rho0 * s.gravity * (s.fluid_size[1] - y))
        })
        .collect()
}

/// Relative L2 error of the pressure over the column.
pub fn pressure_l2_error(profile: &[(f64, f64, f64)]) -> f64 {
    let num: f64 = profile.iter().map(|(_, p, e)| (p - e) * (p - e)).sum();
    let den: f64 = profile.iter().map(|(_, _, e)| e * e).sum();
    (num / den).sqrt()
}

/// The time scale of the Martin & Moyce comparison.
pub fn martin_moyce_time(t_nondimensional: f64, gravity: f64) -> f64 {
    t_nondimensional / (2.0 * gravity / MARTIN_MOYCE_A).sqrt()
}

/// The mean absolute pressure error over the column in units of rho0 g H (the measure
/// PySPH's hydrostatic tank reports).
pub fn pressure_mean_error_over_rho_g_h(profile: &[(f64, f64, f64)], setup: &TankSetup) -> f64 {
    let scale = setup.rho0 * setup.gravity * setup.fluid_size[1];
    let sum: f64 = profile.iter().map(|(_, p, e)| (p - e).abs()).sum();
    sum / (profile.len().max(1) as f64 * scale)
}
