//! The objectives of the array search, their syntax, and their value with its
//! gradient with respect to the unit axes.
//!
//! An objective is a weighted sum of terms, written `er(1)`, `er(0) + er(1) + 0.5*er(2)`,
//! `worst`, `worst(2)`, `parity` or `er(1) + 0.3*parity`:
//!
//! * `er(m)`: E_R(n,m) = √(mean over the C(n,m) failure sets F of tr G_F⁻¹)
//!   (eqs 47–55), with G_F = Σ_{j∉F} aⱼaⱼᵀ; it is at least 3/√(n − m).
//! * `parts(m)`: E_R over m failed parts ([`crate::array::parts`]) = √(mean over the
//!   C(K,m) sets P of m of the K parts of tr G_S(P)⁻¹), S(P) the sensors the parts in P
//!   leave; with every sensor a part of its own it is `er(m)`. It is at least
//!   √(mean_P 9/|S(P)|) (tr G⁻¹ ≥ 9/tr G for k unit axes).
//! * `worst(K)` (`worst` = `worst(n−3)`): max over m = 0 … K of the efficiency loss
//!   r_m = E_R(n,m)·√(n − m)/3 ≥ 1. The raw E_R grows with m, so an unscaled maximum
//!   would only ever see m = K.
//! * `parity`: the parity-column index max_{i<j} |cos ∠(vᵢ, vⱼ)| of the columns of an
//!   orthonormal parity matrix V (V H = 0); cos² = P_ij²/(P_ii P_jj) with
//!   P = I − H G⁻¹ Hᵀ = VᵀV. Small means single faults are told apart well. It is at
//!   least [`parity_bound`]: 1 for n = 4, cos(π/5) for n = 5, the Welch bound
//!   √(3/((n − 3)(n − 1))) for n ≥ 6.
//!
//! The maxima are smoothed for the gradient search by the log-sum-exp
//! L_p(x) = max x + (1/p) ln Σ exp(p(xᵢ − max x)), which exceeds the maximum by at most
//! ln(count)/p; [`Objective::evaluate`] gives the exact (unsmoothed) value.
//!
//! Gradients (unit weights, a the unit axes, K = G⁻¹):
//! * ∂ tr G_F⁻¹/∂aⱼ = −2 G_F⁻² aⱼ for every survivor j ∉ F, so with T = Σ_F G_F⁻² and
//!   Uⱼ = Σ_{F∋j} G_F⁻²: ∂(Σ_F tr G_F⁻¹)/∂aⱼ = −2 (T − Uⱼ) aⱼ (F the sensors lost, for
//!   `er` and `parts` alike).
//! * for f(P) with df = Σ_ij W_ij dP_ij (W symmetric): ∂f/∂A = −2 P W A K.

use super::failure_table::FailureTable;
use crate::algebra::sym3::{self, Sym3};
use std::fmt;

/// The largest weight of a term.
pub const MAX_WEIGHT: f64 = 1e12;

/// The smallest weight of a term: below it a term is lost in the rounding of
/// the others (and a subnormal weight makes the search meaningless).
pub const MIN_WEIGHT: f64 = 1e-6;

/// The most different terms of an objective (a repeated term adds its weights).
pub const MAX_TERMS: usize = 16;

/// Splits an objective at each `+` outside parentheses that is not the sign of an
/// exponent (`1e+3`).
fn split_terms(text: &str) -> Vec<String> {
    let mut parts = vec![String::new()];
    let mut depth = 0i32;
    let mut prev: [char; 2] = [' ', ' '];
    for ch in text.chars() {
        let exponent = matches!(prev[1], 'e' | 'E') && (prev[0].is_ascii_digit() || prev[0] == '.');
        match ch {
            '(' => depth += 1,
            ')' => depth -= 1,
            _ => {}
        }
        if ch == '+' && depth == 0 && !exponent {
            parts.push(String::new());
        } else if let Some(last) = parts.last_mut() {
            last.push(ch);
        }
        if !ch.is_whitespace() {
            prev = [prev[1], ch];
        }
    }
    parts
}

/// The most axes a search takes (the parity index works on n × n matrices).
pub const MAX_AXES: usize = 256;

/// One term of an objective.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Term {
    /// E_R(n, m).
    Er(usize),
    /// E_R over m failed parts.
    Parts(usize),
    /// max over m ≤ K of E_R(n,m)·√(n−m)/3; `None` is K = n − 3.
    Worst(Option<usize>),
    /// The parity-column index max |cos|.
    Parity,
}

impl fmt::Display for Term {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Term::Er(m) => write!(f, "er({m})"),
            Term::Parts(m) => write!(f, "parts({m})"),
            Term::Worst(None) => write!(f, "worst"),
            Term::Worst(Some(k)) => write!(f, "worst({k})"),
            Term::Parity => write!(f, "parity"),
        }
    }
}

/// A weighted sum of terms.
#[derive(Clone, Debug, PartialEq)]
pub struct Objective {
    /// (weight, term), weights positive.
    pub terms: Vec<(f64, Term)>,
}

impl fmt::Display for Objective {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        for (i, (w, t)) in self.terms.iter().enumerate() {
            if i > 0 {
                write!(f, " + ")?;
            }
            if *w != 1.0 {
                write!(f, "{w}*")?;
            }
            write!(f, "{t}")?;
        }
        Ok(())
    }
}

impl Objective {
    /// Parses `er(1) + 0.5*parity`; the error says what is wrong and where.
    ///
    /// ```
    /// use redimu::analyses::design::{Objective, Term};
    /// let o = Objective::parse("er(1) + 0.5*parity").unwrap();
    /// assert_eq!(o.terms, vec![(1.0, Term::Er(1)), (0.5, Term::Parity)]);
    /// assert!(Objective::parse("er(1) +").is_err());
    /// ```
    pub fn parse(text: &str) -> Result<Objective, String> {
        let mut terms: Vec<(f64, Term)> = Vec::new();
        for (k, part) in split_terms(text).into_iter().enumerate() {
            let part: String = part.chars().filter(|c| !c.is_whitespace()).collect();
            let at = |msg: &str| {
                format!(
                    "objective {}, term {}: {msg}",
                    crate::error::quote(text),
                    k + 1
                )
            };
            if part.is_empty() {
                return Err(at("empty term"));
            }
            let (w, atom) = match part.split_once('*') {
                Some((w, a)) => {
                    let w: f64 = w.parse().map_err(|_| {
                        at(&format!(
                            "weight {} is not a number",
                            crate::error::quote(w)
                        ))
                    })?;
                    if !(w.is_finite() && (MIN_WEIGHT..=MAX_WEIGHT).contains(&w)) {
                        return Err(at(&format!(
                            "a weight must be between {MIN_WEIGHT:e} and {MAX_WEIGHT:e}"
                        )));
                    }
                    (w, a.to_string())
                }
                None => (1.0, part),
            };
            let arg = |name: &str| -> Result<Option<usize>, String> {
                let rest = &atom[name.len()..];
                if rest.is_empty() {
                    return Ok(None);
                }
                let inner = rest
                    .strip_prefix('(')
                    .and_then(|r| r.strip_suffix(')'))
                    .ok_or_else(|| {
                        at(&format!(
                            "expected {name}(M), got {}",
                            crate::error::quote(&atom)
                        ))
                    })?;
                inner.parse::<usize>().map(Some).map_err(|_| {
                    at(&format!(
                        "{} is not a number of failures",
                        crate::error::quote(inner)
                    ))
                })
            };
            let term = if atom.starts_with("er") {
                Term::Er(arg("er")?.ok_or_else(|| at("er needs a number of failures: er(M)"))?)
            } else if atom.starts_with("parts") {
                Term::Parts(
                    arg("parts")?
                        .ok_or_else(|| at("parts needs a number of failed parts: parts(M)"))?,
                )
            } else if atom.starts_with("worst") {
                Term::Worst(arg("worst")?)
            } else if atom == "parity" {
                Term::Parity
            } else {
                return Err(at(&format!(
                    "unknown term {} (expected er(M), parts(M), worst, worst(K) or parity)",
                    crate::error::quote(&atom)
                )));
            };
            match terms.iter_mut().find(|(_, t)| *t == term) {
                Some((v, _)) => *v += w,
                None => terms.push((w, term)),
            }
            if terms.len() > MAX_TERMS {
                return Err(at(&format!("more than {MAX_TERMS} different terms")));
            }
        }
        Ok(Objective { terms })
    }

    /// Whether some term is a maximum (smoothed in the search).
    pub fn is_minimax(&self) -> bool {
        self.terms
            .iter()
            .any(|(_, t)| matches!(t, Term::Worst(_) | Term::Parity))
    }

    /// The largest number of failures the objective looks at, for n sensors.
    pub fn max_failures(&self, n: usize) -> usize {
        let top = n.saturating_sub(3);
        self.terms
            .iter()
            .map(|(_, t)| match t {
                Term::Er(m) => *m,
                Term::Worst(k) => k.unwrap_or(top),
                Term::Parity | Term::Parts(_) => 0,
            })
            .max()
            .unwrap_or(0)
    }

    /// The largest number of failed parts the objective looks at (`parts(m)`), if any.
    pub fn max_part_failures(&self) -> Option<usize> {
        self.terms
            .iter()
            .filter_map(|(_, t)| match t {
                Term::Parts(m) => Some(*m),
                _ => None,
            })
            .max()
    }

    /// The failure table for n sensors in the parts `parts` (the sensors of each; empty:
    /// every sensor a part of its own), after [`Objective::check`].
    pub fn table(&self, n: usize, parts: &[Vec<usize>]) -> Result<FailureTable, String> {
        self.check(n)?;
        let table = FailureTable::new(n, self.max_failures(n))?;
        let Some(k) = self.max_part_failures() else {
            return Ok(table);
        };
        let single: Vec<Vec<usize>> = (0..n).map(|j| vec![j]).collect();
        let parts = if parts.is_empty() { &single[..] } else { parts };
        if k >= parts.len() {
            return Err(format!(
                "parts({k}): the array has {} parts, so at most {} may fail",
                parts.len(),
                parts.len().saturating_sub(1)
            ));
        }
        table.with_parts(parts, k)
    }

    /// Failure sets one evaluation visits for n axes (Σ over terms).
    pub fn sets_per_evaluation(&self, n: usize) -> u128 {
        use crate::array::failure_sets::binomial;
        self.terms
            .iter()
            .map(|(_, t)| match t {
                Term::Er(m) => binomial(n, *m),
                Term::Worst(k) => (0..=k.unwrap_or(n.saturating_sub(3)))
                    .map(|m| binomial(n, m))
                    .sum(),
                Term::Parity | Term::Parts(_) => 0,
            })
            .fold(0u128, |a, b| a.saturating_add(b))
    }

    /// Checks the objective against n: every m ≤ n − 3, n ≥ 4 for `parity`, n ≤
    /// [`MAX_AXES`], and at most [`super::failure_table::MAX_SETS`] failure sets an
    /// evaluation.
    pub fn check(&self, n: usize) -> Result<(), String> {
        if n < 3 {
            return Err(format!("n = {n}: an array needs at least three sensors"));
        }
        if n > MAX_AXES {
            return Err(format!("n = {n}: the search takes at most {MAX_AXES} axes"));
        }
        for (_, t) in &self.terms {
            match t {
                Term::Er(m) | Term::Worst(Some(m)) if *m > n - 3 => {
                    return Err(format!(
                        "{t}: with n = {n} at most n − 3 = {} sensors may fail",
                        n - 3
                    ))
                }
                Term::Parity if n < 4 => {
                    return Err("parity: n = 3 sensors have no parity relation".into())
                }
                _ => {}
            }
        }
        let sets = self.sets_per_evaluation(n);
        if sets > super::failure_table::MAX_SETS {
            return Err(format!(
                "n = {n}: one evaluation of {self} visits {sets} failure sets (at most {}): \
                 choose terms with fewer failures",
                super::failure_table::MAX_SETS
            ));
        }
        Ok(())
    }

    /// The exact value at unit axes (maxima unsmoothed), or `None` when some failure
    /// set that the objective needs is singular.
    pub fn evaluate(&self, table: &FailureTable, unit: &[[f64; 3]]) -> Option<f64> {
        self.value_grad(table, unit, f64::INFINITY, None)
    }

    /// The value, with maxima smoothed by L_p (p = ∞: exact), and when `grad` is given
    /// the gradient with respect to the unit axes added into it.
    pub fn value_grad(
        &self,
        table: &FailureTable,
        unit: &[[f64; 3]],
        p: f64,
        mut grad: Option<&mut [[f64; 3]]>,
    ) -> Option<f64> {
        let n = unit.len();
        let mut total = 0.0;
        let mut scratch = vec![[0.0; 3]; n];
        for (w, t) in &self.terms {
            let want = grad.is_some();
            for g in scratch.iter_mut() {
                *g = [0.0; 3];
            }
            let v = match t {
                Term::Er(m) => er(table, unit, *m, want.then_some(&mut scratch[..]))?,
                Term::Parts(m) => {
                    er_over(unit, table.part_sets(*m)?, want.then_some(&mut scratch[..]))?
                }
                Term::Worst(k) => worst(
                    table,
                    unit,
                    k.unwrap_or(n - 3),
                    p,
                    want.then_some(&mut scratch[..]),
                )?,
                Term::Parity => parity_index(unit, p, want.then_some(&mut scratch[..]))?,
            };
            total += w * v;
            if let Some(g) = grad.as_deref_mut() {
                for (gj, sj) in g.iter_mut().zip(&scratch) {
                    for c in 0..3 {
                        gj[c] += w * sj[c];
                    }
                }
            }
        }
        Some(total)
    }
}

/// E_R(n,m) = √(mean_F tr G_F⁻¹) over the m-sets F of failed sensors, with ∂E_R/∂aⱼ
/// added into `grad`.
pub fn er(
    table: &FailureTable,
    unit: &[[f64; 3]],
    m: usize,
    grad: Option<&mut [[f64; 3]]>,
) -> Option<f64> {
    if m == 0 {
        er_over(unit, std::iter::once(&[][..]), grad)
    } else {
        er_over(unit, table.sets(m).chunks_exact(m), grad)
    }
}

/// √(mean_F tr G_F⁻¹) over the sets F of lost sensors `sets`, with its gradient
/// −(1/(E_R·count)) (T − Uⱼ) aⱼ added into `grad` (T, Uⱼ as in the module doc); `None`
/// when some G_F is singular or there is no set.
pub fn er_over<'a>(
    unit: &[[f64; 3]],
    sets: impl Iterator<Item = &'a [u16]>,
    grad: Option<&mut [[f64; 3]]>,
) -> Option<f64> {
    let n = unit.len();
    let rows: Vec<Sym3> = unit.iter().map(|a| sym3::outer(a, 1.0)).collect();
    let g = rows.iter().fold([0.0; 6], |acc, r| sym3::add(&acc, r));
    let mut count = 0usize;
    let mut sum = 0.0;
    let mut t_all = [0.0; 6];
    let mut u = vec![[0.0; 6]; if grad.is_some() { n } else { 0 }];
    for f in sets {
        count += 1;
        let gf = f
            .iter()
            .fold(g, |acc, &j| sym3::sub(&acc, &rows[j as usize]));
        let inv = sym3::inverse(&gf)?;
        sum += sym3::trace(&inv);
        if grad.is_some() {
            let k2 = sym3::square(&inv);
            t_all = sym3::add(&t_all, &k2);
            for &j in f {
                u[j as usize] = sym3::add(&u[j as usize], &k2);
            }
        }
    }
    if count == 0 {
        return None;
    }
    let er = (sum / count as f64).sqrt();
    if let Some(grad) = grad {
        // ∂E_R/∂aⱼ = (1/(2 E_R)) · (1/count) · (−2 (T − Uⱼ) aⱼ)
        let s = -1.0 / (er * count as f64);
        for (j, gj) in grad.iter_mut().enumerate() {
            let v = sym3::mul_vec(&sym3::sub(&t_all, &u[j]), &unit[j]);
            for c in 0..3 {
                gj[c] += s * v[c];
            }
        }
    }
    Some(er)
}

/// L_p of `x` (p = ∞: the maximum) and the weights ∂L_p/∂xᵢ.
pub fn soft_max(x: &[f64], p: f64) -> (f64, Vec<f64>) {
    let (top, at) =
        x.iter().enumerate().fold(
            (f64::NEG_INFINITY, 0),
            |(b, i), (k, &v)| {
                if v > b {
                    (v, k)
                } else {
                    (b, i)
                }
            },
        );
    if p.is_infinite() {
        let mut w = vec![0.0; x.len()];
        if !w.is_empty() {
            w[at] = 1.0;
        }
        return (top, w);
    }
    let e: Vec<f64> = x.iter().map(|v| (p * (v - top)).exp()).collect();
    let s: f64 = e.iter().sum();
    (top + s.ln() / p, e.iter().map(|v| v / s).collect())
}

/// max over m ≤ K of r_m = E_R(n,m)·√(n−m)/3 (smoothed by L_p), with its gradient.
fn worst(
    table: &FailureTable,
    unit: &[[f64; 3]],
    k: usize,
    p: f64,
    grad: Option<&mut [[f64; 3]]>,
) -> Option<f64> {
    let n = unit.len();
    let want = grad.is_some();
    let mut r = Vec::with_capacity(k + 1);
    let mut gs = Vec::new();
    for m in 0..=k {
        let scale = ((n - m) as f64).sqrt() / 3.0;
        let mut g = vec![[0.0; 3]; if want { n } else { 0 }];
        let e = er(table, unit, m, want.then_some(&mut g[..]))?;
        r.push(scale * e);
        gs.push((scale, g));
    }
    let (v, w) = soft_max(&r, p);
    if let Some(grad) = grad {
        for ((scale, g), wm) in gs.iter().zip(&w) {
            for (gj, x) in grad.iter_mut().zip(g) {
                for c in 0..3 {
                    gj[c] += wm * scale * x[c];
                }
            }
        }
    }
    Some(v)
}

/// The parity projector P = I − A K Aᵀ (n × n, row-major) and the rows of B = A K
/// (K = G⁻¹).
pub fn parity_projector(unit: &[[f64; 3]]) -> Option<(Vec<f64>, Vec<[f64; 3]>)> {
    let n = unit.len();
    let k = sym3::inverse(&sym3::gram(unit))?;
    let b: Vec<[f64; 3]> = unit.iter().map(|a| sym3::mul_vec(&k, a)).collect();
    let mut p = vec![0.0; n * n];
    for i in 0..n {
        for j in 0..n {
            let q = sym3::dot(&unit[i], &b[j]);
            p[i * n + j] = (i == j) as i32 as f64 - q;
        }
    }
    Some((p, b))
}

/// max_{i<j} |cos| between parity columns (smoothed: √L_p of the cos²), with its
/// gradient. `None` when H has rank < 3 or a sensor lies in no parity relation
/// (P_jj = 0: its column of V vanishes).
pub fn parity_index(unit: &[[f64; 3]], p: f64, grad: Option<&mut [[f64; 3]]>) -> Option<f64> {
    let n = unit.len();
    let (pm, b) = parity_projector(unit)?;
    let d: Vec<f64> = (0..n).map(|i| pm[i * n + i]).collect();
    if d.iter().any(|&x| x <= 1e-12) {
        return None;
    }
    let mut c2 = Vec::with_capacity(n * (n - 1) / 2);
    for i in 0..n {
        for j in i + 1..n {
            let x = pm[i * n + j];
            c2.push(x * x / (d[i] * d[j]));
        }
    }
    let (l, pi) = soft_max(&c2, p);
    let l = l.max(0.0);
    let value = l.sqrt();
    if let Some(grad) = grad {
        if value == 0.0 {
            return Some(0.0);
        }
        // W: df = Σ_ij W_ij dP_ij for f = √L.
        let outer = 0.5 / value;
        let mut w = vec![0.0; n * n];
        let mut idx = 0;
        for i in 0..n {
            for j in i + 1..n {
                let x = pm[i * n + j];
                let off = pi[idx] * x / (d[i] * d[j]);
                w[i * n + j] += outer * off;
                w[j * n + i] += outer * off;
                w[i * n + i] -= outer * pi[idx] * c2[idx] / d[i];
                w[j * n + j] -= outer * pi[idx] * c2[idx] / d[j];
                idx += 1;
            }
        }
        // ∂f/∂A = −2 P W B with B = A K.
        let mut wb = vec![[0.0; 3]; n];
        for i in 0..n {
            for j in 0..n {
                for c in 0..3 {
                    wb[i][c] += w[i * n + j] * b[j][c];
                }
            }
        }
        for (i, gi) in grad.iter_mut().enumerate() {
            for j in 0..n {
                for c in 0..3 {
                    gi[c] -= 2.0 * pm[i * n + j] * wb[j][c];
                }
            }
        }
    }
    Some(value)
}

/// A lower bound on the parity-column index of n ≥ 4 axes. The normalised columns of V
/// are n unit vectors in d = n − 3 dimensions, so:
/// * d = 1 (n = 4): every column is ± the same vector, the index is 1;
/// * d = 2 (n = 5): n lines through the origin of a plane have two at an angle of at
///   most π/n, so the index is at least cos(π/n) (equally spaced lines attain it);
/// * d ≥ 3: the Welch bound max cos² ≥ (n − d)/(d(n − 1)) = 3/((n − 3)(n − 1)).
pub fn parity_bound(n: usize) -> f64 {
    match n {
        4 => 1.0,
        5 => (std::f64::consts::PI / 5.0).cos(),
        _ => (3.0 / ((n as f64 - 3.0) * (n as f64 - 1.0))).sqrt(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn axes(n: usize) -> Vec<[f64; 3]> {
        (0..n)
            .map(|k| {
                let t = 0.9 + 1.7 * k as f64;
                let z = (0.4 + 0.77 * k as f64).cos();
                let r = (1.0 - z * z).sqrt();
                [r * t.cos(), r * t.sin(), z]
            })
            .collect()
    }

    /// The analytic gradient against central differences in the ambient coordinates of
    /// each axis (the objectives are defined for any nonzero axes).
    fn check(text: &str, n: usize, p: f64) {
        let o = Objective::parse(text).unwrap();
        let table = FailureTable::new(n, o.max_failures(n)).unwrap();
        let a = axes(n);
        let mut g = vec![[0.0; 3]; n];
        o.value_grad(&table, &a, p, Some(&mut g)).unwrap();
        let h = 1e-6;
        for j in 0..n {
            for c in 0..3 {
                let mut ap = a.clone();
                let mut am = a.clone();
                ap[j][c] += h;
                am[j][c] -= h;
                let fp = o.value_grad(&table, &ap, p, None).unwrap();
                let fm = o.value_grad(&table, &am, p, None).unwrap();
                let fd = (fp - fm) / (2.0 * h);
                assert!(
                    (fd - g[j][c]).abs() <= 1e-6 * (1.0 + fd.abs()),
                    "{text}, n = {n}, axis {j}, component {c}: analytic {} vs {fd}",
                    g[j][c]
                );
            }
        }
    }

    #[test]
    fn gradients_match_central_differences() {
        check("er(0)", 5, f64::INFINITY);
        check("er(2)", 7, f64::INFINITY);
        check("worst", 6, 3.0);
        check("parity", 6, 7.0);
        check("parity", 8, 40.0);
        check("er(1) + 0.5*parity + 2*worst(2)", 7, 5.0);
    }

    #[test]
    fn parity_bound_cases() {
        assert_eq!(parity_bound(4), 1.0);
        assert!((parity_bound(5) - (5f64.sqrt() + 1.0) / 4.0).abs() < 1e-15);
        assert!((parity_bound(6) - 0.2f64.sqrt()).abs() < 1e-15);
    }

    #[test]
    fn soft_max_bounds_the_maximum() {
        let (v, w) = soft_max(&[1.0, 2.0, 2.0], 10.0);
        assert!(v > 2.0 && v <= 2.0 + 3f64.ln() / 10.0);
        assert!((w.iter().sum::<f64>() - 1.0).abs() < 1e-15);
        assert_eq!(soft_max(&[1.0, 3.0], f64::INFINITY), (3.0, vec![0.0, 1.0]));
    }

    #[test]
    fn parse_errors_name_the_term() {
        let e = Objective::parse("er(1) + bogus").unwrap_err();
        assert!(e.contains("term 2") && e.contains("bogus"), "{e}");
        assert!(Objective::parse("-1*er(1)").is_err());
        assert!(Objective::parse("er").is_err());
        assert!(Objective::parse("er(x)").is_err());
        assert!(Objective::parse("er(4)").unwrap().check(6).is_err());
        assert!(Objective::parse("parity").unwrap().check(3).is_err());
        assert_eq!(
            Objective::parse(" er(1)+0.5 * parity ")
                .unwrap()
                .to_string(),
            "er(1) + 0.5*parity"
        );
    }
}
