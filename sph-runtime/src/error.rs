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
    },
    Io(String, std::io::Error),
}

pub type Result<T> = std::result::Result<T, Error>;

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Error::Input(m) => write!(f, "{m}"),
            Error::NonFinite { system, field, particle, value, time, step } => write!(
                f,
                "non-finite value {value} in field `{field}` of system `{system}`, particle {particle}, at t = {time:.6e} s (step {step}); \
                 the step size may be too large (lower the CFL number) or the initial data may be wrong"
            ),
            Error::Io(path, e) => write!(f, "{path}: {e}"),
        }
    }
}

impl std::error::Error for Error {}

pub fn input<T>(msg: impl Into<String>) -> Result<T> {
    Err(Error::Input(msg.into()))
}
