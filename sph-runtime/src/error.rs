//! Errors a user can act on: each says what was wrong and how to fix it.

use std::fmt;

#[derive(Debug)]
pub enum Error {
    /// Bad input to a setup or scene: the message names the value and the fix.
    Input(String),
    /// The watchdog found a non-finite value.
    NonFinite {
        system: String,
        field: String,
        particle: usize,
        value: f64,
        time: f64,
        step: u64,
        /// Where the value was born: the pass that first wrote one, or the integration of a
        /// state field (`None` where the backend cannot tell, e.g. after a GPU batch).
        origin: Option<String>,
    },
    /// The crawl guard: the step size fell below its floor.
    Crawl(Box<Crawl>),
    Io(String, std::io::Error),
}

pub type Result<T> = std::result::Result<T, Error>;

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Error::Input(m) => write!(f, "{m}"),
            Error::NonFinite {
                system,
                field,
                particle,
                value,
                time,
                step,
                origin,
            } => {
                write!(
                    f,
                    "non-finite value {value} in field `{field}` of system `{system}`, particle {particle}, at t = {time:.6e} s (step {step})"
                )?;
                if let Some(o) = origin {
                    write!(f, ", first written by {o}")?;
                }
                write!(
                    f,
                    "; the step size may be too large (lower the CFL number) or the initial data may be wrong"
                )
            }
            Error::Crawl(c) => c.fmt(f),
            Error::Io(path, e) => write!(f, "{path}: {e}"),
        }
    }
}

impl std::error::Error for Error {}

/// A run whose step size fell below its floor, with the particles that drove it down.
#[derive(Debug, Clone)]
pub struct Crawl {
    pub dt: f64,
    pub floor: f64,
    /// The floor as a fraction of the first step.
    pub fraction: f64,
    pub first_dt: f64,
    pub time: f64,
    pub step: u64,
    /// (system, particle, speed) of the fastest particle.
    pub fastest: Option<(String, usize, f64)>,
    /// (system, particle, |dv/dt|) of the particle with the largest acceleration.
    pub accelerated: Option<(String, usize, f64)>,
}

impl fmt::Display for Crawl {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "the run is crawling: the step size fell to {:.3e} s at t = {:.6e} s (step {}), below its floor of {:.3e} s ({} of the first step, {:.3e} s)",
            self.dt, self.time, self.step, self.floor, self.fraction, self.first_dt
        )?;
        if let Some((s, i, v)) = &self.fastest {
            write!(
                f,
                "; the fastest particle is {i} of system `{s}` at {v:.4e} m/s"
            )?;
        }
        if let Some((s, i, a)) = &self.accelerated {
            write!(
                f,
                "; the largest acceleration is {a:.4e} m/s^2, particle {i} of system `{s}`"
            )?;
        }
        write!(
            f,
            ". Lower the CFL number or check the set-up where those particles are; --step-floor (Scene::step_floor) sets the floor, 0 turns the guard off"
        )
    }
}

pub fn input<T>(msg: impl Into<String>) -> Result<T> {
    Err(Error::Input(msg.into()))
}
