//! The Turek & Hron CSM3 benchmark: an elastic beam clamped in a rigid cylinder, bending
//! and oscillating under its own weight (TLSPH, as TrixiParticles' `oscillating_beam_2d`).

use super::cases::{interpolate, reference_rows, run_scene, RunOptions};
use super::structure::{add_solid, ElasticMaterial, SolidSpec};
use crate::callbacks::{Every, RunState};
use crate::integrators::{RunStats, StepSize};
use crate::methods::tlsph::TlsphSolid;
use crate::setups::{lattice, sphere};
use crate::{input, Kernel, Real, Result, Scene};

#[derive(Clone, Debug)]
pub struct BeamSetup {
    /// Particles across the thickness (the resolution).
    pub particles_across: usize,
    pub length: f64,
    pub thickness: f64,
    /// Radius of the clamping cylinder, centred on the beam's axis at x = 0.
    pub clamp_radius: f64,
    pub material: ElasticMaterial,
    pub gravity: f64,
    /// Smoothing length over particle spacing.
    pub smoothing_factor: f64,
    /// Hourglass penalty coefficient (0: none, as in TrixiParticles' beam).
    pub hourglass: f64,
}

impl BeamSetup {
    pub fn new(particles_across: usize) -> Self {
        BeamSetup {
            particles_across,
            length: 0.35,
            thickness: 0.02,
            clamp_radius: 0.05,
            material: ElasticMaterial {
                density: 1000.0,
                young: 1.4e6,
                poisson: 0.4,
            },
            gravity: 2.0,
            smoothing_factor: std::f64::consts::SQRT_2,
            hourglass: 0.0,
        }
    }

    /// Particles sit on the beam's surfaces: `particles_across` of them span the thickness.
    pub fn spacing(&self) -> f64 {
        self.thickness / (self.particles_across.max(2) - 1) as f64
    }

    /// The beam's particles (from the cylinder's centre to the tip), then the cylinder's,
    /// which are clamped; the tip particle is the middle one of the beam's end.
    pub fn build<T: Real, K: Kernel>(&self) -> Result<BeamScene<T, K>> {
        if self.particles_across < 2 {
            return input(format!(
                "a beam needs at least 2 particles across, got {}",
                self.particles_across
            ));
        }
        for (name, v) in [
            ("length", self.length),
            ("thickness", self.thickness),
            ("clamp radius", self.clamp_radius),
        ] {
            if !(v > 0.0 && v.is_finite()) {
                return input(format!("the beam's {name} must be positive, got {v}"));
            }
        }
        let dp = self.spacing();
        let clamp_cells = (self.clamp_radius / dp).round() as usize;
        let along = (self.length / dp).round() as usize + clamp_cells + 1;
        let across = self.particles_across;
        let mut positions = lattice::<T, 2>(dp, [0.0, 0.0], [along, across])?;
        let beam = positions.len();
        let centre = [0.0, 0.5 * self.thickness];
        let tol = 1e-9 * dp;
        let in_beam = |x: f64, y: f64| {
            x >= -tol && x <= self.clamp_radius + tol && y >= -tol && y <= self.thickness + tol
        };
        // (chosen in f64, so that every precision holds the same particles)
        positions.extend(
            sphere::<f64, 2>(dp, centre, self.clamp_radius + 0.5 * dp, None)?
                .into_iter()
                .filter(|p| !in_beam(p[0], p[1]))
                .map(|p| p.map(T::of)),
        );
        let clamped = (0..positions.len()).map(|i| i >= beam).collect();
        let tip = (across / 2 + 1) * along - 1;
        let h = self.smoothing_factor * dp;
        let mut scene = Scene::new(h)?;
        let solid = add_solid(
            &mut scene,
            "beam",
            SolidSpec {
                positions,
                clamped,
                spacing: dp,
                material: self.material,
                gravity: [0.0, -self.gravity],
                hourglass: self.hourglass,
            },
        )?;
        Ok(BeamScene {
            scene,
            solid: solid.index,
            tip,
            setup: self.clone(),
        })
    }
}

pub struct BeamScene<T: Real, K: Kernel> {
    pub scene: Scene<T, 2, K>,
    pub solid: usize,
    /// The particle at the middle of the beam's free end (Turek & Hron's point A).
    pub tip: usize,
    pub setup: BeamSetup,
}

impl<T: Real, K: Kernel> BeamScene<T, K> {
    pub fn solid(&self) -> &TlsphSolid<T, 2> {
        let h = self
            .scene
            .handle(self.solid)
            .expect("the beam is a TLSPH solid");
        self.scene.get(h)
    }
    /// The largest distance any particle moved from its initial position.
    pub fn max_displacement(&self) -> f64 {
        let s = self.solid();
        s.x.iter()
            .zip(&s.x0)
            .map(|(x, x0)| (x - x0).norm().f64())
            .fold(0.0, f64::max)
    }
}

pub struct BeamResult<T: Real, K: Kernel> {
    pub beam: BeamScene<T, K>,
    pub stats: RunStats,
    /// (t, ux, uy) of the tip every `TIP_INTERVAL` seconds from t = 0.
    pub tip: Vec<(f64, f64, f64)>,
}

/// The reference's sampling interval, which the tip probe uses too.
pub const TIP_INTERVAL: f64 = 0.005;

/// Builds and runs the beam to `opts.t_end`.
pub fn run_beam<T: Real, K: Kernel>(
    setup: &BeamSetup,
    opts: &RunOptions,
) -> Result<BeamResult<T, K>> {
    let mut beam = setup.build::<T, K>()?;
    let step = StepSize::cfl(opts.cfl);
    let (solid, tip) = (beam.solid, beam.tip);
    let mut samples = Vec::new();
    let mut probe = Every::new(TIP_INTERVAL, |scene: &Scene<T, 2, K>, state: &RunState| {
        let x0 = scene
            .reference_positions(solid)
            .expect("a solid has reference positions");
        let u = scene.positions(solid)[tip] - x0[tip];
        samples.push((state.t, u[0].f64(), u[1].f64()));
        Ok(())
    });
    let stats = run_scene(&mut beam.scene, opts, step, &mut probe)?;
    Ok(BeamResult {
        beam,
        stats,
        tip: samples,
    })
}

/// Turek & Hron's CSM3 tip displacement, (t, ux, uy) in s and m.
pub fn turek_hron_reference() -> Vec<(f64, f64, f64)> {
    let text = include_str!("../../validation-data/oscillating_beam_turek_hron_csm3.csv");
    reference_rows(text, 3)
        .into_iter()
        .map(|r| (r[0], r[1], r[2]))
        .collect()
}

/// Mean, amplitude and period of an oscillation, from its interior extrema.
#[derive(Clone, Copy, Debug)]
pub struct Oscillation {
    pub mean: f64,
    pub amplitude: f64,
    pub period: f64,
}

impl Oscillation {
    /// From a sampled signal (t, y): an extremum counts once the signal has turned back
    /// from it by a tenth of its whole range (so noise is no extremum), and is refined by
    /// a parabola through its sample and their neighbours; the amplitude is half the mean
    /// swing between successive extrema, the period twice their mean spacing. `None` with
    /// fewer than two extrema.
    pub fn of(series: &[(f64, f64)]) -> Option<Oscillation> {
        let (lo, hi) = series
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), p| {
                (l.min(p.1), h.max(p.1))
            });
        let turn = 0.1 * (hi - lo);
        // Indices of confirmed extrema: the running extreme since the last one, kept
        // until the signal has come back by `turn`.
        let mut found = Vec::new();
        let mut candidate = 0;
        let mut rising: Option<bool> = None;
        for (i, p) in series.iter().enumerate() {
            let c = series[candidate].1;
            match rising {
                None => {
                    if (p.1 - series[0].1).abs() > turn {
                        rising = Some(p.1 > series[0].1);
                        candidate = i;
                    }
                }
                Some(true) if p.1 >= c => candidate = i,
                Some(false) if p.1 <= c => candidate = i,
                Some(up) => {
                    if (p.1 - c).abs() > turn {
                        found.push(candidate);
                        rising = Some(!up);
                        candidate = i;
                    }
                }
            }
        }
        let mut extrema = Vec::new();
        for &i in found.iter().filter(|&&i| i > 0 && i + 1 < series.len()) {
            let (a, b, c) = (series[i - 1], series[i], series[i + 1]);
            // The parabola's vertex (uniform sampling).
            let dt = 0.5 * (c.0 - a.0);
            let curv = a.1 - 2.0 * b.1 + c.1;
            let (t, y) = if curv.abs() > 0.0 {
                let s = 0.5 * (a.1 - c.1) / curv;
                (b.0 + s * dt, b.1 - 0.25 * (a.1 - c.1) * s)
            } else {
                (b.0, b.1)
            };
            extrema.push((t, y));
        }
        if extrema.len() < 2 {
            return None;
        }
        let pairs = extrema.len() - 1;
        let swing: f64 = extrema.windows(2).map(|w| (w[1].1 - w[0].1).abs()).sum();
        let centre: f64 = extrema.windows(2).map(|w| 0.5 * (w[1].1 + w[0].1)).sum();
        let span = extrema.last().unwrap().0 - extrema[0].0;
        Some(Oscillation {
            mean: centre / pairs as f64,
            amplitude: 0.5 * swing / pairs as f64,
            period: 2.0 * span / pairs as f64,
        })
    }
}

/// The simulated tip's uy against the reference over the simulated time: (simulated,
/// reference, RMS difference in m).
pub fn compare_with_reference(tip: &[(f64, f64, f64)]) -> Option<(Oscillation, Oscillation, f64)> {
    let t_end = tip.last()?.0;
    let reference: Vec<(f64, f64)> = turek_hron_reference()
        .into_iter()
        .filter(|r| r.0 <= t_end + 1e-9)
        .map(|r| (r.0, r.2))
        .collect();
    let sim: Vec<(f64, f64)> = tip.iter().map(|t| (t.0, t.2)).collect();
    let ours = Oscillation::of(&sim)?;
    let theirs = Oscillation::of(&reference)?;
    let sq: f64 = sim
        .iter()
        .map(|&(t, y)| (y - interpolate(&reference, t)).powi(2))
        .sum();
    Some((ours, theirs, (sq / sim.len() as f64).sqrt()))
}
