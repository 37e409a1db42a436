//! A new SPH variant written outside the sph crates, through its public API only: WCSPH
//! with XSPH, Morris viscosity and a linear equation of state (`variant.rs`, 30 lines of
//! DSL, and three built-in terms), on DualSPHysics' dynamic boundary (walls are fluid particles that do not move),
//! run on the dam break of TrixiParticles (H = 0.6 m, W = 2H, tank 5.366 H).

pub mod variant;

use sph::methods::fluid::{MorrisViscosity, PressureGradient};
use sph::methods::kernels::WendlandC2;
use sph::methods::wcsph::Continuity;
use sph::{Real, Scene, Vector};
use variant::*;

pub const H: f64 = 0.6;
pub const G: f64 = 9.81;

/// The scene and the indices of its two systems.
pub struct DamBreak<T: Real> {
    pub scene: Scene<T, 2, WendlandC2>,
    pub fluid: usize,
    pub walls: usize,
    pub c0: f64,
    pub nu: f64,
}

/// Particles at rest, their density in hydrostatic balance with the linear equation of
/// state, p = c0^2 (rho - rho0) = rho0 g (H - y).
fn particles<T: Real>(x: Vec<Vector<T, 2>>, dp: f64, c0: f64, nu: f64) -> Fluid<T, 2> {
    let (rho0, n) = (1000.0, x.len());
    let mut f = Fluid::<T, 2>::new(x);
    f.rho =
        f.x.iter()
            .map(|x| T::of(rho0 + rho0 * G * (H - x[1].f64()).max(0.0) / (c0 * c0)))
            .collect();
    f.m = vec![T::of(rho0 * dp * dp); n];
    (f.rho0, f.c0, f.nu, f.eps) = (T::of(rho0), T::of(c0), T::of(nu), T::of(0.5));
    f.g = Vector::<T, 2>::new(T::zero(), T::of(-G));
    f
}

pub fn dam_break<T: Real>(particles_per_height: usize) -> sph::Result<DamBreak<T>> {
    let dp = H / particles_per_height as f64;
    let (h, c0, layers) = (1.3 * dp, 20.0 * (G * H).sqrt(), 3);
    // The viscosity of Monaghan's alpha = 0.02 (alpha h c0 / 8).
    let nu = sph::methods::fluid::alpha_viscosity(0.02, h, c0);
    let n = |len: f64| (len / dp).round() as usize;
    let fluid_x = sph::setups::lattice::<T, 2>(dp, [0.5 * dp; 2], [n(2.0 * H), n(H)])?;
    let (length, height) = (5.366 * H, 2.0 * H);
    let origin = [(0.5 - layers as f64) * dp; 2];
    let counts = [n(length) + 2 * layers, n(height) + layers];
    let walls_x: Vec<Vector<T, 2>> = sph::setups::lattice::<T, 2>(dp, origin, counts)?
        .into_iter()
        .filter(|x| x[0].f64() < 0.0 || x[0].f64() > length || x[1].f64() < 0.0)
        .collect();
    let mut scene = Scene::<T, 2, WendlandC2>::new(h)?;
    let f = scene.add("fluid", particles(fluid_x, dp, c0, nu));
    let w = scene.add("walls", particles(walls_x, dp, c0, nu));
    scene.update(f, (LinearEos,));
    scene.update(w, (LinearEos,));
    scene.pairs(f, f, (Continuity, PressureGradient, MorrisViscosity, Xsph));
    scene.pairs(f, w, (Continuity, PressureGradient, MorrisViscosity));
    scene.pairs(w, f, (Continuity,));
    scene.update(f, (AdvectAndFall,));
    scene.step_limit(f, StepBound);
    Ok(DamBreak {
        scene,
        fluid: f.index,
        walls: w.index,
        c0,
        nu,
    })
}

/// The step: the fluid's `step_bound` at CFL 0.5, for the Carpenter-Kennedy 2N54
/// integrator. (With Verlet the XSPH velocity, computed before the kick, lags the velocity
/// it corrects, and this variant goes unstable.)
pub fn step_size() -> sph::integrators::StepSize {
    sph::integrators::StepSize::cfl(0.5)
}

/// The surge front: the largest x of the fluid.
pub fn front<T: Real>(c: &DamBreak<T>) -> f64 {
    let x = c.scene.positions(c.fluid);
    x.iter().map(|p| p[0].f64()).fold(f64::MIN, f64::max)
}
