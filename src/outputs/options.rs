//! Options shared by several commands, each parsed and checked once here (bad values:
//! exit status 2): the angle of a family (`--alpha`, `--u`), mission times (`--t`), and
//! the Monte Carlo study (`--trials`, `--pfa`, `--bias`, `--sigma`).

use crate::analyses::at_angle::{self, AngleArg};
use crate::analyses::parity;
use crate::analyses::parity_float::{SimOptions, DEFAULT_P_FA, DEFAULT_TRIALS};
use crate::error::{Error, Result};

/// Most trials of one fault size, and most fault sizes, of a simulation.
pub const MAX_TRIALS: u64 = 100_000_000;
/// Most fault sizes of a simulation and most mission times.
pub const MAX_VALUES: usize = 1000;
/// The noise σ of a simulation lies in [1/`SIGMA_RANGE`, `SIGMA_RANGE`] and a fault size
/// b in [0, [`MAX_BIAS`]], so that every measurement (b + noise)·σ and its square stay
/// normal f64 numbers: past them the squares overflow or underflow and the rates printed
/// were wrong (σ = 1e160: no false alarm and every fault missed; b = 1e160: no fault
/// isolated), though the χ² test does not depend on σ.
pub const SIGMA_RANGE: f64 = 1e100;
/// The largest fault size b of a simulation (units of σ); see [`SIGMA_RANGE`].
pub const MAX_BIAS: f64 = 1e50;

/// `--alpha DEG | --u EXPR`: a one-parameter family at one angle.
#[derive(clap::Args, Debug, Clone, Default)]
pub struct AngleArgs {
    /// At α in degrees, in (0, 90): accuracy, reliability and analyze take u = sin²α
    /// rounded to f64 as the exact rational it is; parity reads α at the precision typed
    /// (± half its last decimal; docs/numeric.md).
    #[arg(
        long,
        value_name = "DEG",
        conflicts_with = "u",
        allow_negative_numbers = true,
        value_parser = parse_alpha
    )]
    pub alpha: Option<f64>,
    /// Evaluate the family at u = sin²α, exactly (the expression syntax, e.g. `1/3`).
    #[arg(long, value_name = "EXPR")]
    pub u: Option<String>,
}

/// `--alpha DEG` as typed: a decimal in (0°, 90°) once rounded to f64, else a usage
/// error (exit status 2) that clap prints with the text typed, not its rounding.
fn parse_alpha(text: &str) -> std::result::Result<f64, String> {
    let d: f64 = text
        .trim()
        .parse()
        .map_err(|_| "not a number of degrees".to_string())?;
    at_angle::check_degrees(d).map_err(|_| {
        let shown = at_angle::short_decimal(d);
        let rounded = if d.is_finite() && shown != text.trim() {
            format!(" (it rounds to {shown} in f64)")
        } else {
            String::new()
        };
        format!("the angle must be in (0, 90) degrees{rounded}")
    })
}

impl AngleArgs {
    /// The angle given, if any.
    pub fn arg(&self) -> Option<AngleArg> {
        match (&self.alpha, &self.u) {
            (Some(d), _) => Some(AngleArg::Degrees(*d)),
            (None, Some(e)) => Some(AngleArg::U(e.clone())),
            _ => None,
        }
    }
}

impl AngleArgs {
    /// Where `parity` is done: at the angle given (α checked once, by
    /// [`at_angle::check_degrees`]), else for α as a variable.
    pub fn parity_at(&self) -> Result<parity::At> {
        Ok(match self.arg() {
            Some(AngleArg::Degrees(d)) => parity::At::Degrees(at_angle::check_degrees(d)?),
            Some(AngleArg::U(e)) => parity::At::U(e),
            None => parity::At::Generic,
        })
    }
}

/// `--t T[,T…]`: mission times in units of t0.
#[derive(clap::Args, Debug, Clone, Default)]
pub struct TimeArgs {
    /// P(t), the probability that the array still works, at these times t (units of t0),
    /// comma-separated.
    #[arg(
        long = "t",
        value_name = "T[,T…]",
        value_delimiter = ',',
        allow_negative_numbers = true
    )]
    pub t: Vec<f64>,
}

impl TimeArgs {
    /// The times, each finite and ≥ 0, at most [`MAX_VALUES`].
    pub fn checked(&self) -> Result<Vec<f64>> {
        if self.t.len() > MAX_VALUES {
            return Err(Error::Usage(format!(
                "--t: {} times, at most {MAX_VALUES}",
                self.t.len()
            )));
        }
        for &t in &self.t {
            if !(t.is_finite() && t >= 0.0) {
                return Err(Error::Usage(format!(
                    "--t {t}: a time must be finite and ≥ 0 (units of t0)"
                )));
            }
        }
        Ok(self.t.clone())
    }
}

/// The options of a Monte Carlo study of detection and isolation.
#[derive(clap::Args, Debug, Clone)]
pub struct SimArgs {
    /// Simulation: trials per fault size.
    #[arg(long, value_name = "N", default_value_t = DEFAULT_TRIALS, requires = "simulate")]
    pub trials: u64,
    /// Simulation: false-alarm probability P_FA of the χ² detection test.
    #[arg(long, value_name = "P", default_value_t = DEFAULT_P_FA, requires = "simulate")]
    pub pfa: f64,
    /// Simulation: fault sizes b (bias on one sensor in units of σ), comma-separated;
    /// b = 0 measures the false-alarm rate.
    #[arg(
        long,
        value_name = "B[,B…]",
        value_delimiter = ',',
        default_value = "0,1,2,3,4,5,6,7,8,9,10",
        requires = "simulate"
    )]
    pub bias: Vec<f64>,
    /// Simulation: noise σ of every sensor.
    #[arg(
        long,
        value_name = "SIGMA",
        default_value_t = 1.0,
        requires = "simulate"
    )]
    pub sigma: f64,
}

impl SimArgs {
    /// The checked options, with the seed of the command.
    pub fn options(&self, seed: u64) -> Result<SimOptions> {
        if self.trials == 0 || self.trials > MAX_TRIALS {
            return Err(Error::Usage(format!(
                "--trials {}: must be in 1 … {MAX_TRIALS}",
                self.trials
            )));
        }
        if !(self.pfa > 0.0 && self.pfa < 1.0) {
            return Err(Error::Usage(format!(
                "--pfa {}: a probability in (0, 1)",
                self.pfa
            )));
        }
        if self.bias.is_empty() || self.bias.len() > MAX_VALUES {
            return Err(Error::Usage(format!(
                "--bias: 1 … {MAX_VALUES} fault sizes, got {}",
                self.bias.len()
            )));
        }
        if let Some(b) = self.bias.iter().find(|b| !(b.is_finite() && **b >= 0.0)) {
            return Err(Error::Usage(format!(
                "--bias {b}: a fault size must be finite and ≥ 0"
            )));
        }
        if let Some(b) = self.bias.iter().find(|b| **b > MAX_BIAS) {
            return Err(Error::Usage(format!(
                "--bias {}: a fault size may be at most {MAX_BIAS:e} (units of σ), so that \
                 its square stays in the f64 range",
                at_angle::short_decimal(*b)
            )));
        }
        if !(self.sigma.is_finite() && self.sigma > 0.0) {
            return Err(Error::Usage(format!(
                "--sigma {}: must be finite and > 0",
                self.sigma
            )));
        }
        if !(1.0 / SIGMA_RANGE..=SIGMA_RANGE).contains(&self.sigma) {
            return Err(Error::Usage(format!(
                "--sigma {}: must be in [{:e}, {SIGMA_RANGE:e}], so that the squares of the \
                 measurements stay in the f64 range (the rates do not depend on σ)",
                at_angle::short_decimal(self.sigma),
                1.0 / SIGMA_RANGE
            )));
        }
        Ok(SimOptions {
            biases: self.bias.clone(),
            trials: self.trials,
            seed,
            p_fa: self.pfa,
            k: 1,
            sigma: self.sigma,
        })
    }
}
