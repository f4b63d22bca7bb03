//! Certified float output (issue 12): every E_R, worst E_T, Pejsa bound and E_x that
//! `analyze` prints for a float array is compared with exact rational arithmetic on the
//! same decimals, written here independently of the library (a 3×3 rational adjugate).
//! The inputs of the issue each as a regression test with its right outcome.

use num_bigint::BigInt;
use num_rational::BigRational as Q;
use num_traits::{Signed, Zero};
use quickcheck::{Gen, QuickCheck, TestResult};
use redimu::analyses::analyze::{analyze, Options};
use redimu::array::file::{decimal, parse_str};
use std::path::PathBuf;
use std::process::{Command, Output};

fn run(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_redimu"))
        .args(args)
        .output()
        .expect("run redimu")
}

pub(crate) fn q(x: f64) -> Q {
    decimal(x).unwrap()
}

/// The reference: tr G⁻¹ of the weighted Gram of the kept sensors, exactly, and the
/// rank rule det G_u > 1e-10 (tr G_u/3)³ on the unweighted one.
pub(crate) struct Reference {
    unit: Vec<[Q; 6]>,
    w: Vec<Q>,
}

impl Reference {
    pub(crate) fn new(axes: &[[f64; 3]], sigma: &[f64]) -> Reference {
        let unit = axes
            .iter()
            .map(|a| {
                let x = a.map(q);
                let l2 = &x[0] * &x[0] + &x[1] * &x[1] + &x[2] * &x[2];
                let o = |i: usize, k: usize| &x[i] * &x[k] / &l2;
                [o(0, 0), o(0, 1), o(0, 2), o(1, 1), o(1, 2), o(2, 2)]
            })
            .collect();
        let w = sigma.iter().map(|&s| (q(s) * q(s)).recip()).collect();
        Reference { unit, w }
    }
    fn gram(&self, kept: &[usize], weighted: bool) -> [Q; 6] {
        let mut g: [Q; 6] = std::array::from_fn(|_| Q::zero());
        for &j in kept {
            for (k, gk) in g.iter_mut().enumerate() {
                let x = if weighted {
                    &self.unit[j][k] * &self.w[j]
                } else {
                    self.unit[j][k].clone()
                };
                *gk = &*gk + x;
            }
        }
        g
    }
    /// adj G of the packed symmetric G, as a full 3 × 3 matrix.
    fn adj(g: &[Q; 6]) -> [[Q; 3]; 3] {
        let [a, b, c, d, e, f] = g;
        [
            [d * f - e * e, c * e - b * f, b * e - c * d],
            [c * e - b * f, a * f - c * c, b * c - a * e],
            [b * e - c * d, b * c - a * e, a * d - b * b],
        ]
    }
    /// (tr adj, det).
    fn parts(g: &[Q; 6]) -> (Q, Q) {
        let [a, b, c, d, e, f] = g;
        let m0 = d * f - e * e;
        let m1 = c * e - b * f;
        let m2 = b * e - c * d;
        let det = a * &m0 + b * &m1 + c * &m2;
        (m0 + (a * f - c * c) + (a * d - b * b), det)
    }
    pub(crate) fn spans(&self, kept: &[usize]) -> bool {
        let g = self.gram(kept, false);
        let (_, det) = Self::parts(&g);
        let t = (&g[0] + &g[3] + &g[5]) / Q::from_integer(3.into());
        det > Q::from_float(1e-10).unwrap() * &t * &t * &t
    }
    /// (E_T², [E_x1², E_x2², E_x3²]) = (tr adj G, (adj G)ᵢᵢ)/det G.
    pub(crate) fn et2_ex2(&self, kept: &[usize]) -> (Q, [Q; 3]) {
        let g = self.gram(kept, true);
        let (tr, det) = Self::parts(&g);
        let [a, b, c, d, e, f] = &g;
        let diag = [d * f - e * e, a * f - c * c, a * d - b * b].map(|x| x / &det);
        (tr / det, diag)
    }
    fn pejsa2(&self, kept: &[usize]) -> Q {
        let g = self.gram(kept, true);
        Q::from_integer(9.into()) / (&g[0] + &g[3] + &g[5])
    }
}

pub(crate) fn subsets(n: usize, m: usize) -> Vec<Vec<usize>> {
    let mut out = Vec::new();
    let mut idx: Vec<usize> = (0..m).collect();
    loop {
        out.push(idx.clone());
        let mut i = m;
        loop {
            if i == 0 {
                return out;
            }
            i -= 1;
            if idx[i] < n - m + i {
                break;
            }
        }
        idx[i] += 1;
        for j in i + 1..m {
            idx[j] = idx[j - 1] + 1;
        }
    }
}

/// √x lies within b of v: (v − b)² ≤ x ≤ (v + b)², in rationals.
pub(crate) fn sqrt_within(x: &Q, v: f64, b: f64) -> bool {
    let lo = (v - b).max(0.0);
    let (lo, hi) = (q(lo), Q::from_float(v + b).unwrap());
    &(&lo * &lo) <= x && x <= &(&hi * &hi)
}

/// The printed decimal p (d decimals) is the correct rounding of √x:
/// (p − ½·10⁻ᵈ)² ≤ x ≤ (p + ½·10⁻ᵈ)².
fn printed_rounds(x: &Q, printed: &str) -> bool {
    let d = printed.split_once('.').map_or(0, |(_, f)| f.len());
    let Some(p) = parse_decimal(printed) else {
        return false;
    };
    let half = Q::new(
        1.into(),
        BigInt::from(2) * num_traits::pow(BigInt::from(10), d),
    );
    let (lo, hi) = (&p - &half, &p + &half);
    (!lo.is_positive() || &(&lo * &lo) <= x) && x <= &(&hi * &hi)
}

fn parse_decimal(s: &str) -> Option<Q> {
    let (i, f) = s.split_once('.').unwrap_or((s, ""));
    let digits: BigInt = format!("{i}{f}").parse().ok()?;
    Some(Q::new(digits, num_traits::pow(BigInt::from(10), f.len())))
}

/// A random ill-conditioned array: nearly coplanar, nearly parallel or generic axes,
/// σ over 12 decades.
fn arbitrary_array(g: &mut Gen) -> (Vec<[f64; 3]>, Vec<f64>) {
    let r = |g: &mut Gen| -> f64 {
        (<u32 as quickcheck::Arbitrary>::arbitrary(g) as f64 + 0.5) / 4294967296.0
    };
    let n = 4 + (<u8 as quickcheck::Arbitrary>::arbitrary(g) % 5) as usize;
    let kind = <u8 as quickcheck::Arbitrary>::arbitrary(g) % 3;
    let eps = 10f64.powf(-2.0 - 6.0 * r(g));
    let mut axes = Vec::with_capacity(n);
    for j in 0..n {
        let a = match kind {
            // nearly coplanar (one axis off the plane so the whole array spans)
            0 => {
                let t = std::f64::consts::TAU * r(g);
                let z = if j == 0 {
                    0.5
                } else {
                    eps * (2.0 * r(g) - 1.0)
                };
                [t.cos(), t.sin(), z]
            }
            // nearly parallel pairs
            1 => {
                let base = [[1.0, 0.2, 0.1], [0.1, 1.0, -0.3], [-0.2, 0.3, 1.0]][j % 3];
                [
                    base[0] + eps * (2.0 * r(g) - 1.0),
                    base[1] + eps * (2.0 * r(g) - 1.0),
                    base[2] + eps * (2.0 * r(g) - 1.0),
                ]
            }
            _ => [2.0 * r(g) - 1.0, 2.0 * r(g) - 1.0, 2.0 * r(g) - 1.0 + 0.01],
        };
        axes.push(a);
    }
    let sigma = (0..n).map(|_| 10f64.powf(12.0 * r(g) - 6.0)).collect();
    (axes, sigma)
}

fn toml_of(axes: &[[f64; 3]], sigma: &[f64]) -> String {
    let mut s = String::new();
    for (j, (a, sg)) in axes.iter().zip(sigma).enumerate() {
        s += &format!(
            "[[sensor]]\nname = \"s{j}\"\naxis = [{:?}, {:?}, {:?}]\nsigma = {:?}\n",
            a[0], a[1], a[2], sg
        );
    }
    s
}

fn fmt9(v: f64, e: f64) -> String {
    redimu::numeric::certify::fmt_certified(v, e, 9)
}

fn check_array(axes: &[[f64; 3]], sigma: &[f64], max_sets: u64) -> Result<(), String> {
    let text = toml_of(axes, sigma);
    let Ok(arr) = parse_str(&text, "prop.toml") else {
        return Ok(()); // the whole array does not span: refused, exit 2
    };
    let rep = analyze(&arr, &Options::default()).map_err(|e| format!("analyze: {e}"))?;
    let refr = Reference::new(axes, sigma);
    let n = axes.len();
    for row in rep.rows.iter().filter(|r| r.total <= max_sets) {
        let m = row.m;
        let mut sum = Q::zero();
        let mut pej = Q::zero();
        let mut singular = 0u64;
        let mut spanning = 0u64;
        let mut worst: Option<(Vec<usize>, Q)> = None;
        let mut ex_sum: [Q; 3] = std::array::from_fn(|_| Q::zero());
        let mut ex_max: [Q; 3] = std::array::from_fn(|_| Q::zero());
        for f in subsets(n, m) {
            let kept: Vec<usize> = (0..n).filter(|j| !f.contains(j)).collect();
            if !refr.spans(&kept) {
                singular += 1;
                continue;
            }
            spanning += 1;
            let (t, ex2) = refr.et2_ex2(&kept);
            pej += refr.pejsa2(&kept);
            for (i, x) in ex2.into_iter().enumerate() {
                if x > ex_max[i] {
                    ex_max[i] = x.clone();
                }
                ex_sum[i] += x;
            }
            if row.sweep.worst.as_ref().is_some_and(|w| w.0 == f) {
                worst = Some((f.clone(), t.clone()));
            }
            sum += t;
        }
        let sw = &row.sweep;
        if sw.singular_count != singular {
            return Err(format!(
                "m = {m}: {} singular sets, exactly {singular}",
                sw.singular_count
            ));
        }
        if spanning == 0 {
            continue;
        }
        let (bv, bb) = sw.bound().unwrap();
        let pm = pej / Q::from_integer(spanning.into());
        if !sqrt_within(&pm, bv, bb) || !printed_rounds(&pm, &fmt9(bv, bb)) {
            return Err(format!(
                "m = {m}: Pejsa bound {bv} ± {bb:e} against the exact one"
            ));
        }
        if let Some((_, t)) = &worst {
            let (v, b) = sw.worst_et().unwrap();
            if b.is_finite() && (!sqrt_within(t, v, b) || !printed_rounds(t, &fmt9(v, b))) {
                return Err(format!(
                    "m = {m}: worst E_T {v} ± {b:e}, printed {}",
                    fmt9(v, b)
                ));
            }
        }
        let ex_worst = sw.ex_worst_certified().unwrap();
        for (i, &(v, b)) in ex_worst.iter().enumerate() {
            if b.is_finite()
                && (!sqrt_within(&ex_max[i], v, b) || !printed_rounds(&ex_max[i], &fmt9(v, b)))
            {
                return Err(format!(
                    "m = {m}: worst E_x{} {v} ± {b:e}, printed {}",
                    i + 1,
                    fmt9(v, b)
                ));
            }
        }
        if singular == 0 {
            let k = Q::from_integer(BigInt::from(spanning));
            for (i, &(v, b)) in sw.ex_rms_certified().unwrap().iter().enumerate() {
                let mean = &ex_sum[i] / &k;
                if b.is_finite()
                    && (!sqrt_within(&mean, v, b) || !printed_rounds(&mean, &fmt9(v, b)))
                {
                    return Err(format!(
                        "m = {m}: RMS E_x{} {v} ± {b:e}, printed {}",
                        i + 1,
                        fmt9(v, b)
                    ));
                }
            }
            let mean = sum / Q::from_integer(BigInt::from(spanning));
            let (v, b) = sw.er().unwrap();
            let printed = fmt9(v, b);
            if b.is_finite() && (!sqrt_within(&mean, v, b) || !printed_rounds(&mean, &printed)) {
                return Err(format!("m = {m}: E_R {v} ± {b:e}, printed {printed}"));
            }
        }
    }
    check_m_matrix(&rep, &refr, axes)?;
    check_column_index(&rep, axes)
}

/// A signed printed decimal p is the correct rounding of s·√x2 (s the sign, x2 ≥ 0):
/// the signs agree (or p is zero) and |p| rounds √x2.
fn printed_rounds_signed(x2: &Q, negative: bool, printed: &str) -> bool {
    let (neg_p, digits) = printed
        .strip_prefix('-')
        .map_or((false, printed), |r| (true, r));
    let zero = parse_decimal(digits).is_some_and(|p| p.is_zero());
    (zero || neg_p == negative) && printed_rounds(x2, digits)
}

/// Every entry of M = G⁻¹HᵀW printed (the sensor table) is the correct rounding of the
/// exact entry on the decimals, Mᵢⱼ = wⱼ(G⁻¹xⱼ)ᵢ/|xⱼ|, and within its bound.
fn check_m_matrix(
    rep: &redimu::analyses::analyze::AnalyzeReport,
    refr: &Reference,
    axes: &[[f64; 3]],
) -> Result<(), String> {
    let n = axes.len();
    let Some(cols) = &rep.m_columns else {
        return Err("no M for an array that spans".into());
    };
    let all: Vec<usize> = (0..n).collect();
    let g = refr.gram(&all, true);
    let adj = Reference::adj(&g);
    let (_, det) = Reference::parts(&g);
    for (j, col) in cols.iter().enumerate() {
        let x = axes[j].map(q);
        let l = &x[0] * &x[0] + &x[1] * &x[1] + &x[2] * &x[2];
        for (i, &(v, bd)) in col.iter().enumerate() {
            let s =
                (&adj[i][0] * &x[0] + &adj[i][1] * &x[1] + &adj[i][2] * &x[2]) * &refr.w[j] / &det;
            let m2 = &s * &s / &l;
            let printed = fmt9(v, bd);
            if !bd.is_finite()
                || !sqrt_within(&m2, v.abs(), bd)
                || (v != 0.0 && s.is_negative() != (v < 0.0) && !s.is_zero())
                || !printed_rounds_signed(&m2, s.is_negative(), &printed)
            {
                return Err(format!(
                    "M[{i}][{j}] = {v} ± {bd:e}, printed {printed}, exact² {m2}"
                ));
            }
        }
    }
    Ok(())
}

/// The column index printed is the correct rounding of √(max cos²) over the columns of
/// the parity projector P = I − Â G⁻¹Âᵀ of the unit decimal axes, exactly, and its pair
/// attains the maximum.
fn check_column_index(
    rep: &redimu::analyses::analyze::AnalyzeReport,
    axes: &[[f64; 3]],
) -> Result<(), String> {
    let n = axes.len();
    let Ok(p) = &rep.parity else { return Ok(()) };
    if n < 4 {
        return Ok(());
    }
    let x: Vec<[Q; 3]> = axes.iter().map(|a| a.map(q)).collect();
    let l: Vec<Q> = x
        .iter()
        .map(|v| &v[0] * &v[0] + &v[1] * &v[1] + &v[2] * &v[2])
        .collect();
    let refr = Reference::new(axes, &vec![1.0; n]);
    let all: Vec<usize> = (0..n).collect();
    let g = refr.gram(&all, false);
    let adj = Reference::adj(&g);
    let (_, det) = Reference::parts(&g);
    let qf = |j: usize, k: usize| -> Q {
        (0..3)
            .map(|r| {
                &x[j][r] * (&adj[r][0] * &x[k][0] + &adj[r][1] * &x[k][1] + &adj[r][2] * &x[k][2])
            })
            .fold(Q::zero(), |s, t| s + t)
            / &det
    };
    let pjj: Vec<Q> = (0..n)
        .map(|j| Q::from_integer(1.into()) - qf(j, j) / &l[j])
        .collect();
    if pjj.iter().any(|v| !v.is_positive()) {
        return Ok(()); // a sensor no relation sees: not certified, printed as such
    }
    let cos2 = |j: usize, k: usize| {
        let v = qf(j, k);
        &v * &v / (&l[j] * &l[k] * &pjj[j] * &pjj[k])
    };
    let mut best = Q::zero();
    for j in 0..n {
        for k in j + 1..n {
            best = best.max(cos2(j, k));
        }
    }
    let Some(((v, bd), pair)) = p.index_certified else {
        return Err("the column index is not certified for rational axes, n ≤ 32".into());
    };
    let printed = fmt9(v, bd);
    if !sqrt_within(&best, v, bd) || !printed_rounds(&best, &printed) {
        return Err(format!(
            "column index {v} ± {bd:e}, printed {printed}, exact² {best}"
        ));
    }
    match pair {
        Some((j, k)) if cos2(j, k) == best => Ok(()),
        _ => Err(format!("column index pair {pair:?} does not attain {best}")),
    }
}

/// The seeded property of issue 12: ill-conditioned float arrays (nearly coplanar,
/// nearly parallel, σ over 12 decades); every E_R, worst E_T, Pejsa bound, RMS and
/// worst E_x1…E_x3, every entry of M and the parity-column index within its
/// certified bound of the exact value on the same decimals, and every printed digit
/// the correct rounding. REDIMU_CERT_SEED and REDIMU_CERT_CASES override.
#[test]
fn printed_figures_are_certified() {
    let seed = env_u64("REDIMU_CERT_SEED", 296);
    let cases = env_u64("REDIMU_CERT_CASES", 40);
    eprintln!("printed_figures_are_certified: seed {seed}, {cases} cases");
    fn prop(case: u64) -> TestResult {
        let mut g = Gen::new(8);
        let mut g2 = Gen::from_size_and_seed(8, case);
        let _ = &mut g;
        let (axes, sigma) = arbitrary_array(&mut g2);
        match check_array(&axes, &sigma, u64::MAX) {
            Ok(()) => TestResult::passed(),
            Err(e) => {
                eprintln!("case {case}: {e}\n{}", toml_of(&axes, &sigma));
                TestResult::failed()
            }
        }
    }
    QuickCheck::new()
        .rng(Gen::from_size_and_seed(100, seed))
        .tests(cases)
        .quickcheck(prop as fn(u64) -> TestResult);
}

/// `toml_of` with failure groups: sensor j in group `g{k}` for `groups[j] = Some(k)`.
fn toml_of_groups(axes: &[[f64; 3]], sigma: &[f64], groups: &[Option<u8>]) -> String {
    let mut s = String::new();
    for (j, (a, sg)) in axes.iter().zip(sigma).enumerate() {
        s += &format!(
            "[[sensor]]\nname = \"s{j}\"\naxis = [{:?}, {:?}, {:?}]\nsigma = {:?}\n",
            a[0], a[1], a[2], sg
        );
        if let Some(k) = groups[j] {
            s += &format!("group = \"g{k}\"\n");
        }
    }
    s
}

/// The part rows of `analyze` (E_R over m failed parts and the worst E_T) against exact
/// rationals on the same decimals: the singular sets by the rank rule, and each printed
/// figure within its bound and the correct rounding. `Ok(false)` when the file is
/// refused (exit 2: the whole array or every part failure loses rank).
fn check_parts(axes: &[[f64; 3]], sigma: &[f64], groups: &[Option<u8>]) -> Result<bool, String> {
    let text = toml_of_groups(axes, sigma, groups);
    let Ok(arr) = parse_str(&text, "prop.toml") else {
        return Ok(false);
    };
    let rep = analyze(&arr, &Options::default()).map_err(|e| format!("analyze: {e}"))?;
    let Some(Ok(pr)) = &rep.parts else {
        return Err("no part analysis".into());
    };
    // The report's parts are the groups written (and each ungrouped sensor alone).
    let n = axes.len();
    for p in &pr.parts {
        let g = groups[p.sensors[0]];
        let want: Vec<usize> = match g {
            Some(k) => (0..n).filter(|&j| groups[j] == Some(k)).collect(),
            None => vec![p.sensors[0]],
        };
        if p.sensors != want {
            return Err(format!(
                "part {}: sensors {:?}, written {want:?}",
                p.name, p.sensors
            ));
        }
    }
    let refr = Reference::new(axes, sigma);
    let k = pr.parts.len();
    for row in &pr.rows {
        let m = row.m;
        EXACT_ROUTE.fetch_add(row.sweep.exact_sets, std::sync::atomic::Ordering::Relaxed);
        let mut sum = Q::zero();
        let mut singular = 0u64;
        let mut worst = None;
        for f in subsets(k, m) {
            let kept: Vec<usize> = (0..n)
                .filter(|j| !f.iter().any(|&p| pr.parts[p].sensors.contains(j)))
                .collect();
            if kept.len() < 3 || !refr.spans(&kept) {
                singular += 1;
                continue;
            }
            let (t, _) = refr.et2_ex2(&kept);
            if row.worst.as_ref().is_some_and(|w| w.0 == f) {
                worst = Some(t.clone());
            }
            sum += t;
        }
        if row.sweep.singular_count != singular {
            return Err(format!(
                "{m} failed parts: {} singular sets, exactly {singular}",
                row.sweep.singular_count
            ));
        }
        if let Some(t) = &worst {
            let (v, b) = row.worst_et.unwrap();
            if b.is_finite() && (!sqrt_within(t, v, b) || !printed_rounds(t, &fmt9(v, b))) {
                return Err(format!(
                    "{m} failed parts: worst E_T {v} ± {b:e}, printed {}",
                    fmt9(v, b)
                ));
            }
        } else if row.worst.is_some() {
            return Err(format!(
                "{m} failed parts: the worst set is not a spanning one"
            ));
        }
        match (singular, row.er) {
            (0, Some((v, b))) => {
                let mean = sum / Q::from_integer(BigInt::from(row.sets));
                let printed = fmt9(v, b);
                if b.is_finite() && (!sqrt_within(&mean, v, b) || !printed_rounds(&mean, &printed))
                {
                    return Err(format!(
                        "{m} failed parts: E_R {v} ± {b:e}, printed {printed}"
                    ));
                }
            }
            (0, None) => return Err(format!("{m} failed parts: no E_R, none singular")),
            (_, Some(_)) => return Err(format!("{m} failed parts: E_R with singular sets")),
            (_, None) => {}
        }
    }
    Ok(true)
}

/// Sets of part rows that the exact route decided (the property must reach it).
static EXACT_ROUTE: std::sync::atomic::AtomicU64 = std::sync::atomic::AtomicU64::new(0);

/// The property of [`printed_figures_are_certified`] over failures of whole parts: the
/// same ill-conditioned arrays (nearly coplanar, nearly parallel, σ over 12 decades)
/// with their sensors in failure groups (docs/input.md), every printed part figure
/// (E_R over m failed parts, worst E_T) within its bound of the exact value on the same
/// decimals and each digit the correct rounding. REDIMU_CERT_SEED and
/// REDIMU_CERT_CASES override.
#[test]
fn printed_part_figures_are_certified() {
    let seed = env_u64("REDIMU_CERT_SEED", 296);
    let cases = env_u64("REDIMU_CERT_CASES", 60);
    eprintln!("printed_part_figures_are_certified: seed {seed}, {cases} cases");
    static CHECKED: std::sync::atomic::AtomicU64 = std::sync::atomic::AtomicU64::new(0);
    fn prop(case: u64) -> TestResult {
        let mut g = Gen::from_size_and_seed(8, case ^ 0x9a27);
        let (axes, sigma) = arbitrary_array(&mut g);
        // each sensor alone, or in one of two groups
        let mut groups: Vec<Option<u8>> = (0..axes.len())
            .map(
                |_| match <u8 as quickcheck::Arbitrary>::arbitrary(&mut g) % 4 {
                    0 | 1 => None,
                    k => Some(k - 2),
                },
            )
            .collect();
        if groups.iter().all(Option::is_none) {
            groups[0] = Some(0);
        }
        match check_parts(&axes, &sigma, &groups) {
            Ok(checked) => {
                if checked {
                    CHECKED.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
                }
                TestResult::passed()
            }
            Err(e) => {
                eprintln!(
                    "case {case}: {e}\n{}",
                    toml_of_groups(&axes, &sigma, &groups)
                );
                TestResult::failed()
            }
        }
    }
    QuickCheck::new()
        .rng(Gen::from_size_and_seed(100, seed))
        .tests(cases)
        .quickcheck(prop as fn(u64) -> TestResult);
    let checked = CHECKED.load(std::sync::atomic::Ordering::Relaxed);
    let exact = EXACT_ROUTE.load(std::sync::atomic::Ordering::Relaxed);
    eprintln!(
        "printed_part_figures_are_certified: {checked} of {cases} arrays analysed, \
         {exact} sets by the exact route"
    );
    assert!(
        checked * 2 >= cases,
        "only {checked} of {cases} arrays were accepted"
    );
    assert!(cases < 20 || exact > 0, "no set reached the exact route");
}

/// The part rows of an exact array carry their bounds too (the four IMUs, one failing
/// as a unit): every E_R and worst E_T is certified and holds the exact value.
#[test]
fn exact_part_rows_carry_bounds() {
    let v = analyze_ok(&data("imu4_groups.toml"), &[]);
    let rows = v["parts"]["by_failures"].as_array().unwrap();
    let exact = [0.75, 1.0, 1.5, 3.0];
    assert_eq!(rows.len(), exact.len());
    for (r, x) in rows.iter().zip(exact) {
        let (e, b) = (
            r["er_f64"].as_f64().unwrap(),
            r["er_bound"].as_f64().unwrap(),
        );
        assert!(b < 1e-12 && (e - f64::sqrt(x)).abs() <= b, "{r}");
        let (w, wb) = (
            r["worst_et_f64"].as_f64().unwrap(),
            r["worst_et_bound"].as_f64().unwrap(),
        );
        assert!(wb < 1e-12 && w >= e - b, "{r}");
        assert_eq!(r["uncertified_sets"], 0);
    }
    assert!(v["parts"]["bounds"].as_str().unwrap().contains("er_bound"));
}

fn data(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("tests/data")
        .join(name)
}

fn tmp(name: &str, text: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("redimu-cert-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let p = dir.join(name);
    std::fs::write(&p, text).unwrap();
    p
}

fn analyze_ok(p: &std::path::Path, extra: &[&str]) -> serde_json::Value {
    let mut args = vec!["analyze", p.to_str().unwrap(), "--json"];
    args.extend_from_slice(extra);
    let out = run(&args);
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}: {}",
        p.display(),
        String::from_utf8_lossy(&out.stderr)
    );
    serde_json::from_slice(&out.stdout).unwrap()
}

/// The issue's example: 12 random unit axes with full f64 digits, every m with at most
/// 220 sets (m = 0, 1, 2, 3, 9), against
/// the exact rational E_R on the same decimals.
#[test]
fn twelve_random_axes_every_digit() {
    let mut g = Gen::from_size_and_seed(8, 12);
    let axes: Vec<[f64; 3]> = (0..12)
        .map(|_| {
            let mut r =
                || (<u32 as quickcheck::Arbitrary>::arbitrary(&mut g) as f64) / 2147483648.0 - 1.0;
            let a = [r(), r(), r()];
            let l = (a[0] * a[0] + a[1] * a[1] + a[2] * a[2]).sqrt();
            [a[0] / l, a[1] / l, a[2] / l]
        })
        .collect();
    check_array(&axes, &[1.0; 12], 220).unwrap();
}

/// x, y, z with σ = 0.001 and w = (1, 1, 1): σ does not decide rank. m = 0 spans, the
/// float MTTF is the integer array's 7/12.
#[test]
fn weights_never_decide_rank() {
    let float = "[[sensor]]\nname=\"x\"\naxis=[1.0,0,0]\nsigma=0.001\n[[sensor]]\nname=\"y\"\naxis=[0,1.0,0]\nsigma=0.001\n[[sensor]]\nname=\"z\"\naxis=[0,0,1.0]\nsigma=0.001\n[[sensor]]\nname=\"w\"\naxis=[1.0,1,1]\n";
    let v = analyze_ok(&tmp("xyzw.toml", float), &[]);
    assert_eq!(v["by_failures"][0]["singular_count"], 0);
    assert!(v["by_failures"][0]["er_f64"].is_number());
    assert_eq!(v["reliability"]["mttf"], "7/12");
    let exact = float.replace("1.0", "1");
    let e = analyze_ok(&tmp("xyzw_exact.toml", &exact), &[]);
    assert_eq!(e["reliability"]["mttf"], "7/12");
}

/// σ = 1e300 on one sensor of a 3-axis array (P(R) was 0) and σ = 1e-320 (M, E_x and the
/// bound were NaN): weights (σ_max/σ)² past 1e100 cannot be formed in f64 (det G_S, a
/// product of three, would overflow), so the file is refused, exit 2, at the σ concerned.
/// At a ratio of 1e50 (the largest accepted) every figure is finite and right.
#[test]
fn extreme_sigma() {
    for s in ["1e300", "1e-320"] {
        let t = format!(
            "[[sensor]]\nname=\"x\"\naxis=[1.0,0,0]\nsigma={s}\n[[sensor]]\nname=\"y\"\naxis=[0,1.0,0]\n[[sensor]]\nname=\"z\"\naxis=[0,0,1.0]\n"
        );
        let p = tmp("extreme.toml", &t);
        let out = run(&["analyze", p.to_str().unwrap()]);
        assert_eq!(out.status.code(), Some(2), "σ = {s}");
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(
            err.contains("extreme.toml:4:") && err.contains("sensor 'x'") && err.contains("1e50"),
            "σ = {s}: {err}"
        );
        assert!(out.stdout.is_empty(), "σ = {s}: nothing half-written");
    }
    for s in ["1e50", "1e-50"] {
        let t = format!(
            "[[sensor]]\nname=\"x\"\naxis=[1.0,0,0]\nsigma={s}\n[[sensor]]\nname=\"y\"\naxis=[0,1.0,0]\n[[sensor]]\nname=\"z\"\naxis=[0,0,1.0]\n[[sensor]]\nname=\"w\"\naxis=[1.0,1,1]\n"
        );
        let v = analyze_ok(&tmp("extreme_ok.toml", &t), &[]);
        let row = &v["by_failures"][0];
        let got = row["er_f64"].as_f64().unwrap();
        assert!(got.is_finite() && got > 0.0, "σ = {s}: E_R {got}");
        if s == "1e-50" {
            // x is known to 1e-50: E_T² = 1e-100 + tr of the (y, z) block's inverse,
            // (I + ⅓·[[1, 1], [1, 1]])⁻¹, 1 + 3/5.
            assert!((got - 1.6f64.sqrt()).abs() < 1e-9, "σ = {s}: E_R {got}");
        }
        let m = v["m_matrix"].as_array().expect("M of the full set");
        for c in m {
            for x in c.as_array().unwrap() {
                assert!(x.as_f64().is_some_and(f64::is_finite), "σ = {s}: M {c}");
            }
        }
    }
}

/// The exact arrays with extreme σ that exited 1 ("exact and float differ"): the float
/// cross-check's tolerance now follows the SVD route's κ-scaled error bound, and the
/// sweep agrees within its certified bound.
#[test]
fn exact_arrays_with_extreme_sigma_agree() {
    let tt = std::fs::read_to_string(data("tetra_triad.toml")).unwrap();
    for s in ["10000", "0.00001"] {
        let t = tt.replace("sigma = 2", &format!("sigma = {s}"));
        assert_ne!(t, tt);
        let v = analyze_ok(&tmp("tt.toml", &t), &[]);
        assert!(v["by_failures"][0]["er_f64"].is_number());
    }
    // 6S with σ = 0.001 on c, a family: its exact E_R(6,2)²(u) (degree 16, 130-bit
    // coefficients) is within the work budget (docs/input.md), exit 0. Its minimisers
    // are u = (5 ∓ √5)/10, and the f64 sweep at the chosen angle (the minimiser) agrees
    // with the exact minimum within the sweep's certified bound.
    let six = std::fs::read_to_string(data("6S.toml")).unwrap();
    let t = six.replacen("name = \"c\"", "name = \"c\"\nsigma = 0.001", 1);
    assert_ne!(t, six);
    let v = analyze_ok(&tmp("6s.toml", &t), &[]);
    let row = &v["accuracy"]["by_failures"][2];
    let u: Vec<&str> = row["minimizers"]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x["u"].as_str().unwrap())
        .collect();
    assert_eq!(u, ["(5 - sqrt(5))/10", "(5 + sqrt(5))/10"], "{row}");
    assert_eq!(
        row["min_er"].as_str(),
        Some("sqrt(286000516000316000076000006)/11000008000001")
    );
    let exact = row["min_er_f64"].as_f64().unwrap();
    let alpha = v["alpha_deg"].as_f64().unwrap();
    assert!((alpha - row["minimizers"][0]["alpha_deg"].as_f64().unwrap()).abs() < 1e-12);
    let sweep = &v["by_failures"][2];
    let (f, bound) = (
        sweep["er_f64"].as_f64().unwrap(),
        sweep["er_bound"].as_f64().unwrap(),
    );
    assert!((f - exact).abs() <= bound, "{f} vs {exact} (bound {bound})");
    // The same file in f64 at an angle (one entry a plain float) is analysed too.
    let f = t
        .replacen(
            "axis = [\"s\", \"0\", \"c\"]",
            "axis = [\"s\", 0.0, \"c\"]",
            1,
        )
        .replacen("name = \"6S\"", "name = \"6S\"\nalpha_deg = 35", 1);
    assert_ne!(f, t);
    let v = analyze_ok(&tmp("6s_f64.toml", &f), &[]);
    assert!(v["by_failures"][2]["er_f64"].is_number());
}

/// The κ-scaled tolerance of the SVD route: tight for a well-conditioned set, wider in
/// proportion to κ, and no bound where κ·u·k reaches 1.
#[test]
fn svd_tolerance_follows_condition_number() {
    use redimu::numeric::failures::svd_rel_error;
    let a = svd_rel_error(1.0, 6).unwrap();
    let b = svd_rel_error(1e4, 6).unwrap();
    assert!(a < 1e-13);
    assert!(b > 1e3 * a && b < 1e5 * a);
    assert!(svd_rel_error(1e16, 6).is_none());
}

/// The whole default run of a float cone of 100 (33 s before issue 12's fix, about 1 s
/// of CPU now): exit 0, every E_R finite, and nothing on stderr, since the progress bar
/// is never drawn when stderr is not a terminal.
#[test]
fn float_cone_of_100_default_run_is_quiet_on_a_pipe() {
    let p = tmp(
        "cone100_all.toml",
        "name = \"cone of 100\"\n[[cone]]\nname = \"k\"\nn = 100\nhalf_angle_deg = 54.7356\n",
    );
    let out = run(&["analyze", p.to_str().unwrap(), "--json"]);
    assert_eq!(out.status.code(), Some(0));
    assert!(
        out.stderr.is_empty(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let rows = v["by_failures"].as_array().unwrap();
    assert_eq!(rows.len(), 98);
    for r in rows {
        assert!(
            r["er_f64"].as_f64().is_some_and(f64::is_finite),
            "m = {}",
            r["m"]
        );
    }
}

/// A float cone of 100 well-conditioned axes (the magic angle): the certified f64 bound
/// suffices for every set of small m (none recomputed exactly), and the sampled m stop
/// once their standard error is below 1e-4·E_R.
#[test]
fn float_cone_of_100_is_certified_in_f64() {
    let p = tmp(
        "cone100.toml",
        "name = \"cone of 100\"\n[[cone]]\nname = \"k\"\nn = 100\nhalf_angle_deg = 54.7356\n",
    );
    let v = analyze_ok(&p, &["--max-failures", "6"]);
    for r in v["by_failures"].as_array().unwrap() {
        assert_eq!(r["exact_sets"], 0, "m = {}", r["m"]);
        assert_eq!(r["uncertified_sets"], 0, "m = {}", r["m"]);
        if r["exhaustive"] == false {
            let se = r["er_standard_error"].as_f64().unwrap();
            assert!(
                se <= 1.0001e-4 * r["er_f64"].as_f64().unwrap(),
                "m = {}",
                r["m"]
            );
            assert!(r["examined"].as_u64().unwrap() >= 10_000);
        }
    }
}

/// A sampled E_R is an estimate: exit 0 with a standard error and a confidence
/// interval, and the exact value's distance in standard errors.
#[test]
fn sampled_rows_are_estimates() {
    let v = analyze_ok(&data("imu4.toml"), &["--limit", "100"]);
    let rows = v["by_failures"].as_array().unwrap();
    let sampled: Vec<_> = rows.iter().filter(|r| r["exhaustive"] == false).collect();
    assert!(!sampled.is_empty());
    for r in sampled {
        if r["singular_count"] == 0 {
            assert!(r["er_standard_error"].as_f64().unwrap() >= 0.0);
            assert_eq!(r["er_ci95"].as_array().unwrap().len(), 2);
        }
    }
    let out = run(&[
        "analyze",
        data("imu4.toml").to_str().unwrap(),
        "--limit",
        "100",
    ]);
    assert_eq!(out.status.code(), Some(0));
    assert!(String::from_utf8_lossy(&out.stdout).contains("standard error"));
}

/// `parity 6S --alpha 31.717474` (the angle the tool prints) is the exact angle of
/// v2–v14 at the typed precision: they hold, and FDI is done there. At 40° they fail,
/// with their residual printed.
#[test]
fn typed_alpha_is_read_at_its_precision() {
    let out = run(&["parity", "6S", "--alpha", "31.717474", "--json"]);
    assert_eq!(out.status.code(), Some(0));
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    for r in v["relations"].as_array().unwrap() {
        assert_eq!(r["holds_at_alpha"], true, "{}", r["name"]);
    }
    let out = run(&["parity", "6S", "--alpha", "40", "--json"]);
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let v2 = &v["relations"][1];
    assert_eq!(v2["holds_at_alpha"], false);
    let over = v2["residual_over_interval"].as_array().unwrap();
    assert!(over[0].as_f64().unwrap() > 0.0);
    assert!(
        v2["residual_at_alpha"].as_f64().unwrap() > v2["residual_at_alpha_bound"].as_f64().unwrap()
    );
}

/// Issue 12's "two rank rules": `optimize --n 9 --objective "worst(2)" --write F`
/// printed E_R(9,6) and a worst E_T for a set that `analyze F` called singular. The
/// search's table and `analyze` now decide rank by the one rule: for every m, E_R is
/// given by both or by neither, and the worst E_T agree within their bounds.
#[test]
fn optimize_and_analyze_share_the_rank_rule() {
    let dir = std::env::temp_dir().join(format!("redimu-rank-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let f = dir.join("worst2.toml");
    let out = run(&[
        "optimize",
        "--n",
        "9",
        "--objective",
        "worst(2)",
        "--starts",
        "4",
        "--seed",
        "1",
        "--write",
        f.to_str().unwrap(),
        "--json",
    ]);
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let o: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let a = analyze_ok(&f, &[]);
    let (ro, ra) = (
        o["by_failures"].as_array().unwrap(),
        a["by_failures"].as_array().unwrap(),
    );
    assert_eq!(ro.len(), ra.len());
    for (x, y) in ro.iter().zip(ra) {
        let m = &x["m"];
        assert_eq!(
            x["er_f64"].is_null(),
            y["singular_count"] != 0,
            "m = {m}: optimize {x}, analyze {y}"
        );
        assert_eq!(x["er_f64"].is_null(), y["er_f64"].is_null(), "m = {m}");
        if let (Some(p), Some(q)) = (x["worst_et_f64"].as_f64(), y["worst_et_f64"].as_f64()) {
            let b = x["worst_et_bound"].as_f64().unwrap() + y["worst_et_bound"].as_f64().unwrap();
            assert!(
                (p - q).abs() <= b + 1e-12 * q,
                "m = {m}: worst E_T {p} and {q}"
            );
        }
    }
    let _ = std::fs::remove_dir_all(&dir);
}

/// Issue 12's `analyze FILE --limit 5` on a dodecahedron (exit 1 before: a sampled
/// mean compared as if exact): exit 0, each sampled row an estimate with its standard
/// error, and its distance from the exact E_R in standard errors.
#[test]
fn sampled_dodecahedron_is_an_estimate() {
    let p = tmp("dodeca.toml", "[[solid]]\nkind = \"dodecahedron\"\n");
    let v = analyze_ok(&p, &["--limit", "5"]);
    let sampled: Vec<_> = v["by_failures"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|r| r["exhaustive"] == false)
        .collect();
    assert!(!sampled.is_empty());
    for r in sampled {
        if r["singular_count"] == 0 {
            assert!(r["er_standard_error"].as_f64().is_some(), "{r}");
            assert!(r["exact_z"].as_f64().is_some(), "{r}");
        }
    }
}

/// Issue 12's exact input that is refused, with its reason and its file: the
/// docs/input.md example as a whole (18 exact sensors; exit 1 after 10.8 s before).
/// (6S plus a tetrahedron, refused before, is analysed exactly now:
/// `exact_arrays::six_s_tetrahedron_family_has_closed_forms_and_minimisers`.)
#[test]
fn refused_exact_inputs_name_file_and_reason() {
    let doc =
        std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/docs/input.md")).unwrap();
    let example = doc
        .split_once("```toml\n")
        .and_then(|(_, r)| r.split_once("```"))
        .unwrap()
        .0;
    let p = tmp("input_example.toml", example);
    let out = run(&["analyze", p.to_str().unwrap()]);
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{err}");
    assert!(
        err.contains("input_example.toml")
            && err.contains("18 exact sensors")
            && err.contains("at most 16"),
        "{err}"
    );
}

/// [lo, hi] with lo² ≤ x ≤ hi², hi − lo ≈ 10⁻¹⁵ √x, checked in rationals.
fn enclose_sqrt(x: &Q) -> (Q, Q) {
    let s = num_traits::ToPrimitive::to_f64(x).unwrap().sqrt();
    let (lo, hi) = (q(s * (1.0 - 5e-16)), q(s * (1.0 + 5e-16)));
    assert!(&(&lo * &lo) <= x && x <= &(&hi * &hi), "enclosure of √{s}²");
    (lo, hi)
}

/// [lo, hi] ⊂ [c − b, c + b] for the decimal c and the bound b.
fn within(lo: &Q, hi: &Q, c: &Q, b: &Q) -> bool {
    &(c - b) <= lo && hi <= &(c + b)
}

/// `optimize`'s best value, ratio and parity-column index, printed and in JSON, against
/// the exact values on the decimals that `--write` wrote: E_R(7,1) = √(mean tr G_F⁻¹)
/// and the index √(max qⱼₖ²/(lⱼlₖPⱼⱼPₖₖ)) (P = I − H G⁻¹ Hᵀ of the unit rows,
/// qⱼₖ = xⱼᵀG⁻¹xₖ, lⱼ = |xⱼ|²), in rationals.
#[test]
fn optimize_value_is_certified_at_the_written_axes() {
    let dir = tmp("o7.toml", "");
    let file = dir.to_str().unwrap();
    let args = [
        "optimize",
        "--n",
        "7",
        "--objective",
        "er(1) + 0.5*parity",
        "--starts",
        "3",
        "--quiet",
        "--write",
        file,
    ];
    let out = run(&args);
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = String::from_utf8_lossy(&out.stdout).to_string();
    let mut jargs = args[..8].to_vec();
    jargs.push("--json");
    let v: serde_json::Value = serde_json::from_slice(&run(&jargs).stdout).unwrap();
    let written: toml::Value = toml::from_str(&std::fs::read_to_string(&dir).unwrap()).unwrap();
    let axes: Vec<[f64; 3]> = written["sensor"]
        .as_array()
        .unwrap()
        .iter()
        .map(|s| {
            let a = s["axis"].as_array().unwrap();
            std::array::from_fn(|i| a[i].as_float().unwrap())
        })
        .collect();
    let n = axes.len();
    let r = Reference::new(&axes, &vec![1.0; n]);
    let mut er2 = Q::zero();
    for f in subsets(n, 1) {
        let kept: Vec<usize> = (0..n).filter(|j| !f.contains(j)).collect();
        er2 += r.et2_ex2(&kept).0;
    }
    er2 /= Q::from_integer(n.into());
    // the parity index, exactly
    let x: Vec<[Q; 3]> = axes.iter().map(|a| a.map(q)).collect();
    let dot = |a: &[Q; 3], b: &[Q; 3]| &a[0] * &b[0] + &a[1] * &b[1] + &a[2] * &b[2];
    let l: Vec<Q> = x.iter().map(|a| dot(a, a)).collect();
    let g = r.gram(&(0..n).collect::<Vec<_>>(), false);
    let adj = Reference::adj(&g);
    let (_, det) = Reference::parts(&g);
    let kx: Vec<[Q; 3]> = x
        .iter()
        .map(|v| std::array::from_fn(|i| dot(&adj[i], v) / &det))
        .collect();
    let p: Vec<Q> = (0..n)
        .map(|j| Q::from_integer(1.into()) - dot(&x[j], &kx[j]) / &l[j])
        .collect();
    let mut c2 = Q::zero();
    for j in 0..n {
        for k in j + 1..n {
            let qjk = dot(&x[j], &kx[k]);
            c2 = c2.max(&qjk * &qjk / (&l[j] * &l[k] * &p[j] * &p[k]));
        }
    }
    let (e_lo, e_hi) = enclose_sqrt(&er2);
    let (p_lo, p_hi) = enclose_sqrt(&c2);
    let half = Q::new(1.into(), 2.into());
    let (v_lo, v_hi) = (&e_lo + &half * &p_lo, &e_hi + &half * &p_hi);
    // JSON: |value − exact| ≤ value_bound, and the index likewise
    let num = |k: &str| q(v[k].as_f64().unwrap_or_else(|| panic!("{k}: {}", v[k])));
    assert!(
        within(&v_lo, &v_hi, &num("value"), &num("value_bound")),
        "{v}"
    );
    let pi = |k: &str| v[k].as_f64().unwrap();
    assert!(sqrt_within(
        &c2,
        pi("parity_index"),
        pi("parity_index_bound")
    ));
    assert!(v["value_bound"].as_f64().unwrap() < 1e-12);
    // text: each printed digit is the rounding of the exact value
    let field = |line: &str, key: &str| -> Q {
        let rest = line.split(key).nth(1).unwrap().trim_start();
        parse_decimal(rest.split_whitespace().next().unwrap()).unwrap()
    };
    let digits = |line: &str, key: &str| -> usize {
        let rest = line.split(key).nth(1).unwrap().trim_start();
        let t = rest.split_whitespace().next().unwrap();
        t.split_once('.').map_or(0, |(_, f)| f.len())
    };
    let best = text.lines().find(|l| l.starts_with("best value")).unwrap();
    let h = |d: usize| {
        Q::new(
            1.into(),
            BigInt::from(2) * num_traits::pow(BigInt::from(10), d),
        )
    };
    let pv = field(best, "best value");
    assert!(digits(best, "best value") >= 9, "{best}");
    assert!(within(&v_lo, &v_hi, &pv, &h(9)), "{best}");
    let lb = field(best, "lower bound");
    let ratio = field(best, "ratio");
    // ratio = value / lower bound: the printed ratio brackets the exact quotient
    let lbq = num("lower_bound");
    assert!(within(
        &(&v_lo / &lbq),
        &(&v_hi / &lbq),
        &ratio,
        &(h(9) + Q::new(1.into(), num_traits::pow(BigInt::from(10), 13)))
    ));
    assert!(within(&lbq, &lbq, &lb, &h(9)));
    let par = text
        .lines()
        .find(|l| l.starts_with("parity-column index"))
        .unwrap();
    assert!(within(&p_lo, &p_hi, &field(par, "= "), &h(9)), "{par}");
    // the header of the written file: 12 certified decimals
    let header = std::fs::read_to_string(&dir).unwrap();
    let hv = header.lines().nth(1).unwrap();
    assert!(digits(hv, "value") >= 12, "{hv}");
    assert!(within(&v_lo, &v_hi, &field(hv, "value"), &h(12)), "{hv}");
    // the smallest angle: the exact max cos² of the decimals, its arccos in f64
    let mut cmax = 0.0f64;
    for j in 0..n {
        for k in j + 1..n {
            let cc = dot(&x[j], &x[k]);
            let c2 = &cc * &cc / (&l[j] * &l[k]);
            cmax = cmax.max(num_traits::ToPrimitive::to_f64(&c2).unwrap());
        }
    }
    let theta = cmax.sqrt().acos().to_degrees();
    let sa = v["smallest_angle_deg"].as_f64().unwrap();
    assert!((sa - theta).abs() <= v["smallest_angle_deg_bound"].as_f64().unwrap() + 1e-12);
}

/// The α labels of exact minimisers and singular angles: each within its bound of the
/// exact angle and printed to the digits both ends of its enclosure share. 6S:
/// u = (5 ∓ √5)/10, α = 31.71747441146101° and 58.28252558853899°; the tetrahedral
/// u = 2/3, α = arctan √2 = 54.73561031724535°; a singular angle at u = 1/2 is 45°.
#[test]
fn minimiser_labels_are_certified() {
    let exact = [31.717474411461005, 58.282525588538995];
    let out = run(&["accuracy", "6S", "--json"]);
    assert_eq!(out.status.code(), Some(0));
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let mins = v["by_failures"][2]["minimizers"].as_array().unwrap();
    assert_eq!(mins.len(), 2);
    for (m, want) in mins.iter().zip(exact) {
        let a = m["alpha_deg"].as_f64().unwrap();
        let b = m["alpha_deg_bound"].as_f64().unwrap();
        assert!(b > 0.0 && b < 1e-12, "bound {b}");
        assert!((a - want).abs() <= b + 1e-14, "α {a} ± {b} against {want}");
    }
    let sing = &v["by_failures"][3]["singular"][0];
    assert_eq!(sing["u"], "1/2");
    let (a, b) = (
        sing["alpha_deg"].as_f64().unwrap(),
        sing["alpha_deg_bound"].as_f64().unwrap(),
    );
    assert!((a - 45.0).abs() <= b && b < 1e-12, "singular α {a} ± {b}");
    let text = String::from_utf8(run(&["accuracy", "6S"]).stdout).unwrap();
    assert!(
        text.contains("u = (5 - sqrt(5))/10 = 0.276393   α = 31.7175°")
            && text.contains("singular at  u = 1/2 (α = 45.0000°)"),
        "{text}"
    );
    let five: serde_json::Value =
        serde_json::from_slice(&run(&["accuracy", "5S", "--json"]).stdout).unwrap();
    let m = &five["by_failures"][0]["minimizers"][0];
    assert_eq!(m["u"], "2/3");
    let (a, b) = (
        m["alpha_deg"].as_f64().unwrap(),
        m["alpha_deg_bound"].as_f64().unwrap(),
    );
    assert!(
        (a - 54.735610317245345).abs() <= b + 1e-14 && b < 1e-12,
        "α {a} ± {b}"
    );
    for (u, deg) in [("1/2", 45.0), ("1/4", 30.0), ("3/4", 60.0)] {
        let q: Q = u.parse().unwrap();
        let e = redimu::analyses::minimize::alpha_deg_enclosure(
            &redimu::algebra::RealAlg::from_rational(&q),
        );
        assert!(
            e.lo <= deg && deg <= e.hi && e.hi - e.lo < 1e-12,
            "{u}: {e:?}"
        );
    }
}

/// The u64 in the environment variable `name`, or `default` when it is unset or not a number.
fn env_u64(name: &str, default: u64) -> u64 {
    std::env::var(name)
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(default)
}
