//! The figures `optimize` prints for a found array, certified at the axes it writes:
//! the objective's value, its lower bound and their ratio, the parity-column index and
//! the smallest angle between two axes, each with an absolute error bound against the
//! exact value on the written decimals (docs/numeric.md, "Certified figures of
//! `optimize`").
//!
//! * E_R(n,m) and E_R over failed parts by the certified sweep
//!   ([`crate::numeric::sweep::sweep`], [`crate::numeric::sweep::sweep_sets`]) with the
//!   exact rows of the decimals, so a set too ill-conditioned for the f64 bound is
//!   recomputed in rationals; `worst(K)` = maxₘ E_R(n,m)·√(n − m)/3 within the largest
//!   bound of its terms.
//! * The parity-column index exactly: with xⱼ the decimal axes, lⱼ = |xⱼ|²,
//!   G = Σ xⱼxⱼᵀ/lⱼ and qⱼₖ = xⱼᵀ adj G xₖ / det G, the projector is
//!   Pⱼₖ = δⱼₖ − qⱼₖ/√(lⱼlₖ), so cos²ⱼₖ = qⱼₖ²/(lⱼlₖPⱼⱼPₖₖ) is rational and its maximum
//!   exact; the index is its square root, rounded with [`certify::sqrt_bound`].
//! * The smallest angle: the largest cos² = (xᵢ·xⱼ)²/(lᵢlⱼ) exactly, its square root
//!   bounded, mapped through the decreasing arccos (interval ends, widened by 8u of the
//!   angle for the arccos and the conversion to degrees).
//! * A sum Σ wₖ·termₖ: Σ |wₖ|eₖ, plus u|wₖ·termₖ| for the weight's own rounding (the
//!   weight typed is a decimal) and (k + 1)u Σ|wₖ·termₖ| for the sum, times 1 + 2⁻²⁰.
//! * The lower bound: each term's f64 closed form (3/√(n − m), √(mean 9/(n − |F|)), 1,
//!   cos(π/5), √(3/((n − 3)(n − 1)))) within (sets + 8)u of itself.

use super::failure_table::FailureTable;
use super::objective::{Objective, Term};
use crate::algebra::sym3;
use crate::algebra::{OrderedField, Ring};
use crate::numeric::certify::{self, gamma, Bounded, ExactRows, U};
use crate::numeric::sweep::{self, SweepInput, SweepOptions};
use num_rational::BigRational;
use num_traits::{One, Signed, Zero};

/// Past this many axes the exact parity-column index is not computed (n² rationals
/// of n-fold denominators).
pub const EXACT_PARITY_MAX_N: usize = 32;

/// The certified figures of one array.
#[derive(Clone, Debug, PartialEq)]
pub struct Certified {
    /// The objective's value, `None` where some set it needs is singular (or no route
    /// certified it).
    pub value: Option<Bounded>,
    /// The objective's lower bound.
    pub lower_bound: Bounded,
    /// value / lower bound.
    pub ratio: Option<Bounded>,
    /// The parity-column index (n ≥ 4, n ≤ [`EXACT_PARITY_MAX_N`], every sensor in a
    /// relation).
    pub parity_index: Option<Bounded>,
    /// The smallest angle between two axes (as lines), in degrees.
    pub smallest_angle_deg: Option<Bounded>,
}

/// Enlarges a bound for its own rounding.
fn up(e: f64) -> f64 {
    e * (1.0 + 1.0 / 1_048_576.0)
}

/// Everything of [`Certified`] for the decimal axes `axes` under `objective` (its
/// failure sets in `table`); `lower_bound` is the f64 lower bound the report prints.
pub fn certify(
    objective: &Objective,
    table: &FailureTable,
    axes: &[[BigRational; 3]],
    lower_bound: f64,
) -> Certified {
    let value = value_at(objective, table, axes);
    let lb = (
        lower_bound,
        lower_bound_error(objective, table, lower_bound),
    );
    let ratio = value.map(|(v, e)| {
        let (l, el) = lb;
        let r = v / l;
        (r, up((e + r * el) / (l - el) + U * r))
    });
    Certified {
        value,
        lower_bound: lb,
        ratio,
        parity_index: (axes.len() >= 4 && axes.len() <= EXACT_PARITY_MAX_N)
            .then(|| parity_cos2(axes))
            .flatten()
            .map(|q| sqrt_of(&q)),
        smallest_angle_deg: smallest_angle(axes),
    }
}

/// The axes as `optimize --write` writes them: each component as is, or 0 where it
/// would print as zero to 15 decimals.
pub fn written_axes(axes: &[[f64; 3]]) -> Vec<[f64; 3]> {
    axes.iter()
        .map(|a| a.map(|x| if x.abs() < 5e-16 { 0.0 } else { x }))
        .collect()
}

/// The exact decimals of f64 axes (each the decimal it prints as).
pub fn decimals(axes: &[[f64; 3]]) -> Option<Vec<[BigRational; 3]>> {
    axes.iter()
        .map(|a| {
            let [x, y, z] = a.map(crate::array::file::decimal);
            Some([x?, y?, z?])
        })
        .collect()
}

/// The exact decimals of f64 axes printed to `places` decimals (`{:.places$}`, as
/// `optimize --rigid --write` writes its rotations).
pub fn fixed_decimals(axes: &[[f64; 3]], places: usize) -> Option<Vec<[BigRational; 3]>> {
    let parse = |x: f64| -> Option<BigRational> {
        let s = format!("{:.*}", places, x);
        let (neg, s) = s
            .strip_prefix('-')
            .map_or((false, s.as_str()), |r| (true, r));
        let (int, frac) = s.split_once('.').unwrap_or((s, ""));
        let digits: num_bigint::BigInt = format!("{int}{frac}").parse().ok()?;
        let q = BigRational::new(digits, num_traits::pow(10.into(), frac.len()));
        Some(if neg { -q } else { q })
    };
    written_axes(axes)
        .iter()
        .map(|a| {
            let [x, y, z] = a.map(|v| if v.is_finite() { parse(v) } else { None });
            Some([x?, y?, z?])
        })
        .collect()
}

/// √q of a nonnegative rational, with its bound.
fn sqrt_of(q: &BigRational) -> Bounded {
    let (x, e) = certify::rational_f64(q);
    certify::sqrt_bound(x, e)
}

/// The objective at the decimal axes with its bound; `None` where a set is singular.
pub fn value_at(
    objective: &Objective,
    table: &FailureTable,
    axes: &[[BigRational; 3]],
) -> Option<Bounded> {
    let n = axes.len();
    let one = vec![BigRational::one(); n];
    let rows = ExactRows::new(axes, &one)?;
    let f64_axes: Vec<[f64; 3]> = axes
        .iter()
        .map(|a| a.clone().map(|q| certify::rational_f64(&q).0))
        .collect();
    let unit = sym3::unit_rows(&f64_axes);
    let sigma = vec![1.0; n];
    let input = SweepInput {
        unit: &unit,
        sigma: &sigma,
        exact: Some(&rows),
    };
    let er = |m: usize| -> Option<Bounded> {
        let sw = sweep::sweep(&input, m, &SweepOptions::default());
        if !sw.exhaustive {
            return None;
        }
        sw.er()
    };
    combine(objective, n, &mut |t| match t {
        Term::Er(m) => er(*m),
        Term::Parts(m) => {
            let sets: Vec<Vec<usize>> = table
                .part_sets(*m)?
                .map(|s| s.iter().map(|&j| j as usize).collect())
                .collect();
            sweep::sweep_sets(&input, *m, sets.iter().map(|s| s.as_slice())).er()
        }
        Term::Parity => {
            if !(4..=EXACT_PARITY_MAX_N).contains(&n) {
                return None;
            }
            Some(sqrt_of(&parity_cos2(axes)?))
        }
        Term::Worst(_) => None,
    })
}

/// The objective Σ wₖ·termₖ of an array of n axes with its bound, from `term`, which
/// gives each of its terms `er(m)`, `parts(m)` and `parity` with its bound (`None`: not
/// certified, or a set singular); `worst(K)` is formed here from the `er(m)` of `term`.
/// One route for every array whose terms are certified (module docs: a sum within
/// Σ|wₖ|eₖ + uΣ|wₖ·termₖ| + γ_(k+1) Σ|wₖ·termₖ|; worst(K) within the largest bound of
/// its terms, each √(n − m)/3 · E_R(n,m) within 4u of itself).
pub fn combine(
    objective: &Objective,
    n: usize,
    term: &mut dyn FnMut(&Term) -> Option<Bounded>,
) -> Option<Bounded> {
    let (mut total, mut err, mut abs) = (0.0, 0.0, 0.0);
    for (w, t) in &objective.terms {
        let (v, e) = match t {
            Term::Worst(k) => {
                let mut best: Option<f64> = None;
                let mut e_max: f64 = 0.0;
                for m in 0..=k.unwrap_or(n - 3) {
                    let s = ((n - m) as f64).sqrt() / 3.0;
                    let (v, e) = term(&Term::Er(m))?;
                    let r = s * v;
                    e_max = e_max.max(s * e + 4.0 * U * r);
                    if best.is_none_or(|b| r > b) {
                        best = Some(r);
                    }
                }
                (best?, e_max)
            }
            t => term(t)?,
        };
        let wv = w * v;
        total += wv;
        err += w.abs() * e + U * wv.abs();
        abs += wv.abs();
    }
    let k = objective.terms.len() as f64;
    Some((total, up(err + gamma(k + 1.0) * abs)))
}

/// A bound on |`lb` − the exact lower bound| of `objective` (module docs).
fn lower_bound_error(objective: &Objective, table: &FailureTable, lb: f64) -> f64 {
    let sets = objective
        .terms
        .iter()
        .map(|(_, t)| match t {
            Term::Parts(m) => table.part_sets(*m).map_or(0, |s| s.count()),
            _ => 0,
        })
        .max()
        .unwrap_or(0);
    up(gamma(sets as f64 + 8.0 + objective.terms.len() as f64) * lb.abs())
}

/// max over j < k of cos² between the columns j, k of the parity projector, exactly on
/// the decimals; `None` for rank < 3 or a column of P that vanishes (Pⱼⱼ = 0).
pub fn parity_cos2(axes: &[[BigRational; 3]]) -> Option<BigRational> {
    parity_cos2_pair(axes).map(|(c2, _)| c2)
}

/// [`parity_cos2`] with the pair (j, k), j < k, first in lexicographic order to attain
/// it (`None` for n < 2).
///
/// In integers, without a gcd until the end: with aⱼ = xⱼ times the lcm of its
/// denominators (cos²ⱼₖ does not change when an axis is scaled), lⱼ = |aⱼ|²,
/// D = Πⱼ lⱼ and N = D·G = Σⱼ (D/lⱼ) aⱼaⱼᵀ, adj G / det G = D adj N / det N, so with
/// tⱼₖ = aⱼᵀ adj N aₖ and πⱼ = lⱼ det N − D tⱼⱼ (Pⱼⱼ = πⱼ/(lⱼ det N)),
/// cos²ⱼₖ = D² tⱼₖ² / (πⱼπₖ). The pairs are compared by cross-multiplication
/// (every πⱼ > 0), and only the maximum is formed as a rational, not reduced (its
/// value, order and f64 conversion do not need it; a gcd of such long integers would
/// cost more than the rest).
pub fn parity_cos2_pair(
    axes: &[[BigRational; 3]],
) -> Option<(BigRational, Option<(usize, usize)>)> {
    use num_bigint::BigInt;
    use num_integer::Integer;
    let n = axes.len();
    let a: Vec<[BigInt; 3]> = axes
        .iter()
        .map(|x| {
            let m = x.iter().fold(BigInt::one(), |m, q| m.lcm(q.denom()));
            std::array::from_fn(|i| x[i].numer() * (&m / x[i].denom()))
        })
        .collect();
    let idot = |u: &[BigInt; 3], v: &[BigInt; 3]| &u[0] * &v[0] + &u[1] * &v[1] + &u[2] * &v[2];
    let l: Vec<BigInt> = a.iter().map(|x| idot(x, x)).collect();
    if l.iter().any(|x| x.is_zero()) {
        return None;
    }
    // D/lⱼ as the product of the others (prefix · suffix), no division.
    let mut prefix = Vec::with_capacity(n + 1);
    prefix.push(BigInt::one());
    for lj in &l {
        let p = prefix.last().unwrap() * lj;
        prefix.push(p);
    }
    let d = prefix[n].clone();
    let mut suffix = BigInt::one();
    let mut g: [BigInt; 6] = std::array::from_fn(|_| BigInt::zero());
    for j in (0..n).rev() {
        let others = &prefix[j] * &suffix;
        let x = &a[j];
        let o = [(0, 0), (0, 1), (0, 2), (1, 1), (1, 2), (2, 2)];
        for (k, (r, c)) in o.iter().enumerate() {
            g[k] += &x[*r] * &x[*c] * &others;
        }
        suffix *= &l[j];
    }
    let (adj, det) = sym3::adj_det(&g);
    if !det.is_positive() {
        return None;
    }
    // adj N · aₖ
    let ka: Vec<[BigInt; 3]> = a
        .iter()
        .map(|x| {
            let m = |i: usize, k: usize| &adj[[[0, 1, 2], [1, 3, 4], [2, 4, 5]][i][k]];
            std::array::from_fn(|i| m(i, 0) * &x[0] + m(i, 1) * &x[1] + m(i, 2) * &x[2])
        })
        .collect();
    let pi: Vec<BigInt> = (0..n)
        .map(|j| &l[j] * &det - &d * idot(&a[j], &ka[j]))
        .collect();
    if pi.iter().any(|x| !x.is_positive()) {
        return None;
    }
    // Each pair by key = log₂ tⱼₖ² − log₂ πⱼπₖ in f64 (each log within 1e-9 of the
    // exact, [`log2_int`]); where two keys are within 1e-6 the order is
    // decided exactly, t₁²·π′ vs t₂²·π by cross-multiplication.
    let lpi: Vec<f64> = pi.iter().map(log2_int).collect();
    let mut best: Option<(BigInt, f64, (usize, usize))> = None;
    for j in 0..n {
        for k in j + 1..n {
            let t = idot(&a[j], &ka[k]);
            let key = if t.is_zero() {
                f64::NEG_INFINITY
            } else {
                2.0 * log2_int(&t) - lpi[j] - lpi[k]
            };
            let better = match &best {
                None => true,
                Some((bt, bkey, (bj, bk))) => {
                    if t.is_zero() || key < bkey - 1e-6 {
                        false
                    } else if bt.is_zero() || key > bkey + 1e-6 {
                        true
                    } else {
                        &t * &t * (&pi[*bj] * &pi[*bk]) > bt * bt * (&pi[j] * &pi[k])
                    }
                }
            };
            if better {
                best = Some((t, key, (j, k)));
            }
        }
    }
    Some(match best {
        // Not reduced: a gcd of numbers this long would cost more than all the rest.
        Some((t, _, (j, k))) => (
            BigRational::new_raw(&d * &d * &t * &t, &pi[j] * &pi[k]),
            Some((j, k)),
        ),
        None => (BigRational::zero(), None),
    })
}

/// log₂|x| of a nonzero integer from its top 64 bits: x = m·2ˢ with the truncation
/// and the conversion of m to f64 within 2⁻⁵² relative, libm's log₂ within a few ulp,
/// and the sum with s rounded once, so within 1e-9 of log₂|x| for x of fewer than
/// 2²⁰ bits (those here: n ≤ [`EXACT_PARITY_MAX_N`] rows of decimals).
fn log2_int(x: &num_bigint::BigInt) -> f64 {
    let bits = x.bits();
    let shift = bits.saturating_sub(64);
    let top: num_bigint::BigUint = x.magnitude() >> shift;
    let m = num_traits::ToPrimitive::to_f64(&top).unwrap_or(f64::NAN);
    m.log2() + shift as f64
}

/// [`parity_cos2`] over any ordered field, for the tower numbers of a paper system's axes
/// at a rational point of the circle: the formula of the module docs in that field's
/// arithmetic ([`parity_cos2_pair`] is its integer form for decimals, fast for n ≤ 32).
pub fn parity_cos2_in<F: OrderedField>(axes: &[[F; 3]]) -> Option<F> {
    let n = axes.len();
    let l: Vec<F> = axes.iter().map(|x| dot_in(x, x)).collect();
    if l.iter().any(|x| x.is_zero()) {
        return None;
    }
    let mut g: [F; 6] = std::array::from_fn(|_| F::zero());
    for (x, lj) in axes.iter().zip(&l) {
        let o = [(0, 0), (0, 1), (0, 2), (1, 1), (1, 2), (2, 2)];
        for (k, (a, b)) in o.iter().enumerate() {
            g[k] = g[k].clone() + &(x[*a].clone() * &x[*b]).div(lj).ok()?;
        }
    }
    let (adj, det) = adj_det_in(&g);
    if det.is_zero() {
        return None;
    }
    // adj G · xₖ / det G
    let kx: Vec<[F; 3]> = axes
        .iter()
        .map(|x| {
            let m = |i: usize, k: usize| &adj[[[0, 1, 2], [1, 3, 4], [2, 4, 5]][i][k]];
            let row = |i: usize| {
                (m(i, 0).clone() * &x[0] + &(m(i, 1).clone() * &x[1]) + &(m(i, 2).clone() * &x[2]))
                    .div(&det)
            };
            Some([row(0).ok()?, row(1).ok()?, row(2).ok()?])
        })
        .collect::<Option<_>>()?;
    let p: Vec<F> = (0..n)
        .map(|j| {
            dot_in(&axes[j], &kx[j])
                .div(&l[j])
                .map(|x| F::one() - &x)
                .ok()
        })
        .collect::<Option<_>>()?;
    if p.iter().any(|x| x.signum() <= 0) {
        return None;
    }
    let mut best = F::zero();
    for j in 0..n {
        for k in j + 1..n {
            let q = dot_in(&axes[j], &kx[k]);
            let c2 = (q.clone() * &q)
                .div(&(l[j].clone() * &l[k] * &p[j] * &p[k]))
                .ok()?;
            if c2.cmp_exact(&best) == std::cmp::Ordering::Greater {
                best = c2;
            }
        }
    }
    Some(best)
}

/// (adj G, det G) of a packed symmetric G over a ring of the crate, by
/// [`sym3::adj_det`] (the closed form written once) through [`ByRef`].
fn adj_det_in<F: Ring>(g: &[F; 6]) -> ([F; 6], F) {
    let (adj, det) = sym3::adj_det(&g.clone().map(ByRef));
    (adj.map(|x| x.0), det.0)
}

/// A ring element with the by-value and by-reference arithmetic [`sym3::adj_det`]
/// asks for (the crate's rings take the right operand by reference).
#[derive(Clone)]
struct ByRef<F>(F);

impl<F: Ring> std::ops::Add for ByRef<F> {
    type Output = Self;
    fn add(self, o: Self) -> Self {
        ByRef(self.0 + &o.0)
    }
}

impl<F: Ring> std::ops::Sub for ByRef<F> {
    type Output = Self;
    fn sub(self, o: Self) -> Self {
        ByRef(self.0 - &o.0)
    }
}

impl<'x, F: Ring> std::ops::Mul<&'x ByRef<F>> for &'x ByRef<F> {
    type Output = ByRef<F>;
    fn mul(self, o: &'x ByRef<F>) -> ByRef<F> {
        ByRef(self.0.clone() * &o.0)
    }
}

fn dot_in<F: Ring>(a: &[F; 3], b: &[F; 3]) -> F {
    a[0].clone() * &b[0] + &(a[1].clone() * &b[1]) + &(a[2].clone() * &b[2])
}

fn dot(a: &[BigRational; 3], b: &[BigRational; 3]) -> BigRational {
    &a[0] * &b[0] + &a[1] * &b[1] + &a[2] * &b[2]
}

/// The smallest angle between two of the decimal axes (as lines), in degrees.
pub fn smallest_angle(axes: &[[BigRational; 3]]) -> Option<Bounded> {
    let mut best: Option<BigRational> = None;
    for (i, a) in axes.iter().enumerate() {
        for b in &axes[i + 1..] {
            let d = dot(a, b);
            let den = dot(a, a) * dot(b, b);
            if den.is_zero() {
                return None;
            }
            let c2 = &d * &d / den;
            if best.as_ref().is_none_or(|x| c2 > *x) {
                best = Some(c2);
            }
        }
    }
    let (c, e) = sqrt_of(&best?);
    let lo_c = (c - e).clamp(0.0, 1.0);
    let hi_c = (c + e).clamp(0.0, 1.0);
    let hi = lo_c.acos().to_degrees();
    let lo = hi_c.acos().to_degrees();
    let mid = 0.5 * (lo + hi);
    Some((mid, up(0.5 * (hi - lo) + 8.0 * U * hi)))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn q(n: i64, d: i64) -> BigRational {
        BigRational::new(n.into(), d.into())
    }

    /// The tetrahedron's parity index is 1 (n = 4, one relation) and its axes are
    /// arccos(1/3) apart.
    #[test]
    fn tetrahedron_exactly() {
        let a = [[1, 1, 1], [1, -1, -1], [-1, 1, -1], [-1, -1, 1]]
            .map(|r| r.map(|x: i64| q(x, 1)))
            .to_vec();
        assert_eq!(parity_cos2(&a), Some(BigRational::one()));
        let (v, e) = smallest_angle(&a).unwrap();
        let exact = (1.0f64 / 3.0).acos().to_degrees();
        assert!((v - exact).abs() <= e + 1e-13 && e < 1e-12, "{v} ± {e}");
    }

    /// A triad has no parity relation; three axes span, so E_R(3,0) = √3.
    #[test]
    fn triad_value() {
        let a = [[1, 0, 0], [0, 2, 0], [0, 0, 3]]
            .map(|r| r.map(|x: i64| q(x, 1)))
            .to_vec();
        assert_eq!(parity_cos2(&a), None);
        let o = Objective::parse("er(0)").unwrap();
        let t = o.table(3, &[]).unwrap();
        let (v, e) = value_at(&o, &t, &a).unwrap();
        assert!((v - 3f64.sqrt()).abs() <= e && e < 1e-12, "{v} ± {e}");
    }

    /// The integer route of [`parity_cos2_pair`] against cos²ⱼₖ = qⱼₖ²/(lⱼlₖPⱼⱼPₖₖ)
    /// in BigRational directly (the formula of the module docs), on seeded 17-digit
    /// decimal axes, n = 4…32: the same maximum and the same first pair; and the
    /// tetrahedron with its axes scaled (cos² = 1 for all six pairs, an exact tie that
    /// the f64 keys cannot decide) keeps the first pair (0, 1).
    #[test]
    fn integer_route_matches_the_rationals() {
        fn direct(x: &[[BigRational; 3]]) -> (BigRational, (usize, usize)) {
            let n = x.len();
            let l: Vec<BigRational> = x.iter().map(|v| dot(v, v)).collect();
            let mut g: [BigRational; 6] = std::array::from_fn(|_| BigRational::zero());
            for (v, lj) in x.iter().zip(&l) {
                let o = [(0, 0), (0, 1), (0, 2), (1, 1), (1, 2), (2, 2)];
                for (k, (a, b)) in o.iter().enumerate() {
                    g[k] += &v[*a] * &v[*b] / lj;
                }
            }
            let (adj, det) = sym3::adj_det(&g);
            let m = |i: usize, k: usize| &adj[[[0, 1, 2], [1, 3, 4], [2, 4, 5]][i][k]];
            let kx: Vec<[BigRational; 3]> = x
                .iter()
                .map(|v| {
                    std::array::from_fn(|i| {
                        (m(i, 0) * &v[0] + m(i, 1) * &v[1] + m(i, 2) * &v[2]) / &det
                    })
                })
                .collect();
            let p: Vec<BigRational> = (0..n)
                .map(|j| BigRational::one() - dot(&x[j], &kx[j]) / &l[j])
                .collect();
            let mut best = (BigRational::zero(), (0, 0));
            for j in 0..n {
                for k in j + 1..n {
                    let q = dot(&x[j], &kx[k]);
                    let c2 = &q * &q / (&l[j] * &l[k] * &p[j] * &p[k]);
                    if c2 > best.0 || (j, k) == (0, 1) {
                        best = (c2, (j, k));
                    }
                }
            }
            best
        }
        let mut state: u64 = 296;
        let mut next = || {
            state = state
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (state >> 1) as i64 % 200_000_000_000_000_000 - 100_000_000_000_000_000
        };
        for n in [4usize, 5, 7, 12, 32] {
            let x: Vec<[BigRational; 3]> = (0..n)
                .map(|_| std::array::from_fn(|_| q(next(), 100_000_000_000_000_000)))
                .collect();
            let (c2, pair) = parity_cos2_pair(&x).unwrap();
            let (want, want_pair) = direct(&x);
            assert_eq!(c2, want, "n = {n}");
            assert_eq!(pair, Some(want_pair), "n = {n}");
        }
        let t = [[1, 1, 1], [-3, 3, 3], [-1, 1, -1], [-7, -7, 7]]
            .map(|r| r.map(|x: i64| q(x, 3)))
            .to_vec();
        assert_eq!(
            parity_cos2_pair(&t),
            Some((BigRational::one(), Some((0, 1))))
        );
    }
}
