//! A one-parameter family at one angle (`--alpha DEG` or `--u EXPR` of `accuracy`,
//! `reliability` and `analyze`).
//!
//! `--u EXPR` gives u = sin²α exactly (a tower element). `--alpha DEG` gives α in f64;
//! u is then sin²α rounded to f64 *taken as the rational it is*, so everything after it
//! is exact at that rational u and only the input carries the rounding. Values at the
//! angle are E_R(n,m)² = f(u) for the reduced rational function f of
//! [`super::accuracy_report`], computed exactly, then rounded with their error bound.

use crate::algebra::alpha_zeros::AngleValue;
use crate::algebra::{parse_surd, Field, OrderedField, RatFunc, Ring, Surd, ToF64, Tower, Q};
use crate::error::{quote, Error, Result};
use num_rational::BigRational;

/// The angle as given on the command line.
#[derive(Clone, Debug, PartialEq)]
pub enum AngleArg {
    /// `--alpha DEG`.
    Degrees(f64),
    /// `--u EXPR`.
    U(String),
}

/// The angle, resolved.
#[derive(Clone, Debug)]
pub struct At {
    /// α in degrees: the `--alpha` typed, or the midpoint of `alpha_enclosure`.
    pub alpha_deg: f64,
    /// With `--u`: an enclosure of the exact α = asin(√u) in degrees
    /// ([`crate::algebra::f64_interval::F64Interval::sin2_to_degrees`]); `None` for a typed
    /// `--alpha`, which is the input itself.
    pub alpha_enclosure: Option<crate::algebra::f64_interval::F64Interval>,
    /// u exactly: the expression of `--u`, or the rational value of the f64 sin²α.
    pub u: Surd,
    /// Whether u came exactly from `--u`.
    pub exact: bool,
}

impl At {
    /// u in f64.
    pub fn u_f64(&self) -> f64 {
        self.u.to_f64()
    }
    /// α in degrees for text: with `--u` the digits of the enclosure (at most 6
    /// decimals), with `--alpha` the number typed, said so.
    pub fn alpha_text(&self) -> String {
        match &self.alpha_enclosure {
            Some(e) => format!("{}°", crate::numeric::certify::fmt_degrees(e, 6)),
            None => format!("{}° as typed", short_decimal(self.alpha_deg)),
        }
    }
    /// The absolute bound of `alpha_deg` (JSON `alpha_deg_bound`): the radius of the
    /// enclosure with `--u`, `None` (null) for the `--alpha` typed, echoed.
    pub fn alpha_deg_bound(&self) -> Option<f64> {
        self.alpha_enclosure.map(|e| e.radius())
    }
    /// The flag and its value, for messages: `--alpha 30` or `--u 1/4`.
    pub fn given(&self, arg: &AngleArg) -> String {
        match arg {
            AngleArg::Degrees(d) => format!("--alpha {}", short_decimal(*d)),
            AngleArg::U(e) => format!("--u {}", quote(e)),
        }
    }
}

/// The shortest round-trip decimal of `d` as a user would type it: plain (`0.25`),
/// or scientific (`1e-300`) where the plain one would pass 24 characters (a 300-digit
/// `0.000…1` is not what was typed).
pub fn short_decimal(d: f64) -> String {
    let plain = format!("{d}");
    if plain.len() > 24 {
        format!("{d:e}")
    } else {
        plain
    }
}

/// `--alpha DEG` checked: DEG in (0°, 90°), else a usage error (exit status 2).
pub fn check_degrees(d: f64) -> Result<f64> {
    if d.is_finite() && d > 0.0 && d < 90.0 {
        Ok(d)
    } else {
        Err(Error::Usage(format!(
            "--alpha {}: the angle must be in (0, 90) degrees",
            short_decimal(d)
        )))
    }
}

/// Resolves `arg` (exit status 2 for an angle outside (0°, 90°) or a bad expression).
pub fn resolve(arg: &AngleArg, tower: &mut Tower) -> Result<At> {
    match arg {
        AngleArg::Degrees(d) => {
            check_degrees(*d)?;
            let s = d.to_radians().sin();
            let typed = short_decimal(*d);
            let q = BigRational::from_float(s * s)
                .ok_or_else(|| Error::Usage(format!("--alpha {typed}: sin²α is not finite")))?;
            // Rounded to f64, sin²α may leave (0, 1) though α is inside (0°, 90°).
            if q <= BigRational::from_integer(0.into()) || q >= BigRational::from_integer(1.into())
            {
                return Err(Error::Usage(format!(
                    "--alpha {typed}: u = sin²α rounds to {} in f64, which is not in (0, 1); \
                     give u exactly instead (--u EXPR)",
                    if q <= BigRational::from_integer(0.into()) {
                        0
                    } else {
                        1
                    }
                )));
            }
            Ok(At {
                alpha_deg: *d,
                alpha_enclosure: None,
                u: Surd::Rat(q),
                exact: false,
            })
        }
        AngleArg::U(e) => {
            let q = quote(e);
            let u = parse_surd(e, tower).map_err(|x| Error::Input(format!("--u {q}: {x}")))?;
            if u.signum() <= 0 || (Surd::one() - &u).signum() <= 0 {
                return Err(Error::Input(format!(
                    "--u {q}: u = sin²α = {} is not in (0, 1)",
                    quote(&u.to_string())
                )));
            }
            let a =
                AngleValue::from_u(&u, tower).map_err(|x| Error::Input(format!("--u {q}: {x}")))?;
            Ok(At {
                alpha_deg: a.degrees,
                alpha_enclosure: Some(a.degrees_enclosure),
                u,
                exact: true,
            })
        }
    }
}

/// f(u) exactly, `None` where the denominator of f vanishes (E_R undefined: a failure
/// set loses rank there).
pub fn eval(f: &RatFunc<Q>, u: &Surd) -> Option<Surd> {
    let embed = |q: &Q| Surd::Rat(q.0.clone());
    let den = f.denom().eval_in(u, embed);
    if den.is_zero() {
        return None;
    }
    f.numer().eval_in(u, embed).div(&den).ok()
}

/// √x in f64 for an exact x ≥ 0, with a relative error bound: x rounds within
/// e = `x.f64_rel_error_bound()`, and the square root halves that and adds one rounding.
pub fn sqrt_f64(x: &Surd) -> (f64, f64) {
    (
        x.to_f64().sqrt(),
        x.f64_rel_error_bound() / 2.0 + f64::EPSILON,
    )
}

/// E_R(n,m)² at the angle, per m of an accuracy report: `None` where E_R is undefined
/// there (a failure set of that size loses rank at this u, or at every u).
pub fn er2_at(r: &super::accuracy_report::AccuracyReport, at: &At) -> Vec<Option<Surd>> {
    r.by_failures
        .iter()
        .map(|b| b.er2.as_ref().and_then(|f| eval(f, &at.u)))
        .collect()
}

/// The reliability polynomial at the angle: the generic one, or that of the rank
/// exception whose u equals this u exactly.
pub fn reliability_at<'a>(
    r: &'a super::reliability::ReliabilityReport,
    at: &At,
) -> Result<(
    &'a crate::algebra::Poly<Q>,
    Option<&'a super::reliability::RankException>,
)> {
    let u = crate::algebra::expr::surd_to_real_alg(&at.u, &Tower::new())?;
    match r.geometric.exceptions.iter().find(|e| e.u == u) {
        Some(e) => Ok((&e.polynomial, Some(e))),
        None => Ok((&r.polynomial, None)),
    }
}

/// With `--alpha`, an exceptional angle (a rank exception or a singular angle of E_R)
/// within 10⁻⁹° of α, which only `--u` can hit exactly: (its u, an enclosure of its α
/// in degrees), the first whose enclosure comes that near.
pub fn near_exception(
    alpha_deg: f64,
    exceptional: &[(String, crate::algebra::f64_interval::F64Interval)],
) -> Option<(String, crate::algebra::f64_interval::F64Interval)> {
    exceptional
        .iter()
        .find(|(_, e)| e.lo - 1e-9 < alpha_deg && alpha_deg < e.hi + 1e-9)
        .cloned()
}
