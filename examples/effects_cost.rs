//! What each effect costs: the dam break (WCSPH, TrixiParticles' geometry) with more and
//! more terms named, in particle-steps per second, and the bytes of particle data per
//! particle. The last row names density diffusion with its coefficient zero: it costs what
//! the term costs, while leaving the term out costs nothing. Figures, not assertions.
//!
//! `cargo run --release --example effects_cost -- --particles-per-height 200`

use clap::Parser;
use sph::integrators::{Backend, Integrator, StepSize};
use sph::methods::kernels::WendlandC2;
use sph::scenes::fluid::{FluidTerms, PhysicalViscosity, ShiftingModel};
use sph::scenes::tank::{DensityDiffusion, DensityModel, Scheme, TankSetup};

#[derive(Parser, Debug)]
#[command(about = "Particle-steps per second of the dam break as terms are added", long_about = None)]
struct Cli {
    #[arg(long, default_value_t = 200)]
    particles_per_height: usize,
    /// Timed steps per configuration (after one untimed step).
    #[arg(long, default_value_t = 10)]
    steps: usize,
    /// cpu or gpu.
    #[arg(long, value_parser = sph::cli::named::<Backend>(), default_value = "cpu")]
    backend: Backend,
}

/// The configurations: name, the terms, and the coefficients (alpha, delta).
fn configurations() -> Vec<(&'static str, FluidTerms, f64, f64)> {
    let base = FluidTerms {
        scheme: Scheme::Wcsph,
        density: DensityModel::Continuity,
        diffusion: DensityDiffusion::None,
        artificial_viscosity: false,
        viscosity: PhysicalViscosity::None,
        transport_velocity: false,
        shifting: ShiftingModel::None,
        average_pressure: false,
        no_slip: false,
        gravity: true,
        clip_negative_wall_pressure: false,
    };
    let visc = FluidTerms {
        artificial_viscosity: true,
        ..base
    };
    let diffusion = FluidTerms {
        diffusion: DensityDiffusion::MolteniColagrossi,
        ..visc
    };
    let tvf = FluidTerms {
        transport_velocity: true,
        ..diffusion
    };
    let shifting = FluidTerms {
        shifting: ShiftingModel::FreeSurface,
        ..diffusion
    };
    vec![
        ("pressure only", base, 0.0, 0.0),
        ("+ viscosity (Monaghan)", visc, 0.02, 0.0),
        ("+ density diffusion", diffusion, 0.02, 0.1),
        ("+ transport velocity", tvf, 0.02, 0.1),
        (
            "+ shifting (instead of the transport velocity)",
            shifting,
            0.02,
            0.1,
        ),
        ("viscosity, diffusion named, delta 0", diffusion, 0.02, 0.0),
    ]
}

fn run(cli: &Cli) -> sph::Result<()> {
    if cli.steps == 0 || cli.particles_per_height < 2 {
        return sph::input("--steps must be at least 1 and --particles-per-height at least 2");
    }
    println!(
        "dam break, {} particles per height, {} steps of Carpenter-Kennedy 2N54, {}, f32",
        cli.particles_per_height,
        cli.steps,
        cli.backend.name()
    );
    println!(
        "| scene | particles | M particle-steps/s | relative | bytes/particle |\n|---|---|---|---|---|"
    );
    let mut first = None;
    for (name, terms, alpha, delta) in configurations() {
        let setup = TankSetup {
            alpha,
            delta,
            terms: Some(terms),
            ..TankSetup::dam_break(cli.particles_per_height)
        };
        let mut tank = setup.build::<f32, WendlandC2>()?;
        if terms.transport_velocity {
            // Background pressure rho0 c0^2 over the step of CFL 0.25, as the cavity's.
            let (c0, h) = (setup.sound_speed, setup.smoothing_length());
            let f = tank.wcsph_mut();
            f.p_tv = (setup.rho0 * c0 * c0) as f32;
            f.tv_time = (0.25 * h / c0) as f32;
        }
        let rule = StepSize::cfl(Integrator::CarpenterKennedy2N54.default_cfl());
        let particles = tank.scene.particles();
        let bytes = tank.scene.bytes() as f64 / particles as f64;
        let seconds = sph::driver::time_steps(
            cli.backend,
            &mut tank.scene,
            Integrator::CarpenterKennedy2N54,
            &rule,
            cli.steps,
        )?;
        let rate = particles as f64 * cli.steps as f64 / seconds;
        let base = *first.get_or_insert(rate);
        println!(
            "| {name} | {particles} | {:.3} | {:.2} | {bytes:.0} |",
            rate / 1e6,
            rate / base
        );
    }
    Ok(())
}

fn main() {
    sph::cli::exit_on_error(run(&Cli::parse()));
}
