//! The float path (`redimu::numeric`): paper identities, invariants and properties.

use approx::{assert_abs_diff_eq, assert_relative_eq};
use quickcheck::{Gen, QuickCheck, TestResult};
use rand::{RngExt, SeedableRng};
use rand_pcg::Pcg64Mcg;
use redimu::numeric::*;

/// Seed of every property run; change it to explore, it is printed on failure.
const QC_SEED: u64 = 0x7A6_296;

fn six_s(s2: f64) -> Vec<[f64; 3]> {
    let s = s2.sqrt();
    let c = (1.0 - s2).sqrt();
    vec![
        [s, 0.0, c],
        [-s, 0.0, c],
        [c, s, 0.0],
        [c, -s, 0.0],
        [0.0, c, s],
        [0.0, c, -s],
    ]
}

fn six_s_opt() -> Vec<[f64; 3]> {
    six_s((5.0 - 5f64.sqrt()) / 10.0)
}

fn four_s_1(alpha: f64) -> Vec<[f64; 3]> {
    let (s, c) = alpha.sin_cos();
    let h = std::f64::consts::FRAC_1_SQRT_2;
    vec![
        [1.0, 0.0, 0.0],
        [0.0, 1.0, 0.0],
        [0.0, 0.0, 1.0],
        [h * s, h * s, c],
    ]
}

fn opts() -> LstsqOptions<'static> {
    LstsqOptions::default()
}

// ---------------------------------------------------------------- paper values

#[test]
fn six_s_appendix1_e_r() {
    let h = six_s_opt();
    let f0 = failures(&h, 0, &opts()).unwrap();
    assert_abs_diff_eq!(f0.e_r.unwrap().powi(2), 1.5, epsilon = 1e-12);
    let f1 = failures(&h, 1, &opts()).unwrap();
    assert_eq!(f1.sets.len(), 6);
    assert_abs_diff_eq!(f1.e_r.unwrap().powi(2), 2.0, epsilon = 1e-12);
    // eq (9): every single failure has E_T = √2
    for s in &f1.sets {
        assert_abs_diff_eq!(s.e_t.unwrap(), 2f64.sqrt(), epsilon = 1e-12);
    }
    // eq (4): E_x1 = E_x2 = E_x3 = √2/2 without failures
    let r = lstsq(&h, &opts()).unwrap();
    for e in r.e_x {
        assert_abs_diff_eq!(e, 0.5f64.sqrt(), epsilon = 1e-12);
    }
}

#[test]
fn six_s_tolerates_three_failures_at_the_optimum() {
    let all = failures_all(&six_s_opt(), &opts()).unwrap();
    let counts: Vec<usize> = all.iter().map(|f| f.sets.len()).collect();
    assert_eq!(counts, vec![1, 6, 15, 20]);
    for f in &all {
        assert!(f.singular.is_empty(), "m = {}: {:?}", f.m, f.singular);
        let (_, worst) = f.worst.clone().unwrap();
        assert!(worst >= f.e_r.unwrap());
    }
}

#[test]
fn four_s_1_e_t_is_constant() {
    for deg in [5.0, 20.0, 35.264, 54.7356, 70.0, 85.0_f64] {
        let r = lstsq(&four_s_1(deg.to_radians()), &opts()).unwrap();
        assert_abs_diff_eq!(r.e_t.powi(2), 2.5, epsilon = 1e-12);
        // Appendix 1 eqs (1)-(2)
        let (s, c) = deg.to_radians().sin_cos();
        assert_abs_diff_eq!(r.e_x[0], (3.0 + c * c).sqrt() / 2.0, epsilon = 1e-12);
        assert_abs_diff_eq!(r.e_x[2], ((1.0 + s * s) / 2.0).sqrt(), epsilon = 1e-12);
    }
}

#[test]
fn orthogonal_six_no1_singular_sets_reported() {
    let ax = [
        [1.0, 0.0, 0.0],
        [1.0, 0.0, 0.0],
        [0.0, 1.0, 0.0],
        [0.0, 1.0, 0.0],
        [0.0, 0.0, 1.0],
        [0.0, 0.0, 1.0],
    ];
    let f = failures(&ax, 2, &opts()).unwrap();
    let sing: Vec<Vec<usize>> = f.singular.iter().map(|s| s.failed.clone()).collect();
    assert_eq!(sing, vec![vec![0, 1], vec![2, 3], vec![4, 5]]);
    assert!(f.singular.iter().all(|s| s.rank == 2));
    // the 12 regular sets have one axis single, E_T² = 1 + 1/2 + 1/2 or 1 + 1 + 1/2
    let n_ok = f.sets.iter().filter(|s| s.e_t.is_some()).count();
    assert_eq!(n_ok, 12);
    let f3 = failures(&ax, 3, &opts()).unwrap();
    assert_eq!(f3.singular.len(), 12);
    assert_abs_diff_eq!(f3.e_r.unwrap().powi(2), 3.0, epsilon = 1e-12);
}

// ---------------------------------------------------------------- least squares

fn mh(r: &Lstsq, ax: &[[f64; 3]]) -> [[f64; 3]; 3] {
    let unit: Vec<[f64; 3]> = ax
        .iter()
        .map(|a| {
            let n = (a[0] * a[0] + a[1] * a[1] + a[2] * a[2]).sqrt();
            [a[0] / n, a[1] / n, a[2] / n]
        })
        .collect();
    let mut out = [[0.0; 3]; 3];
    for (row, mi) in out.iter_mut().zip(&r.m) {
        for (c, x) in row.iter_mut().enumerate() {
            *x = mi.iter().zip(&unit).map(|(m, u)| m * u[c]).sum();
        }
    }
    out
}

#[test]
fn m_is_a_left_inverse() {
    let sig = [1.0, 2.0, 0.5, 1.5, 3.0, 1.0];
    for ax in [six_s_opt(), six_s(0.3), four_s_1(0.4)] {
        let sigma = &sig[..ax.len()];
        for o in [
            opts(),
            LstsqOptions {
                sigma: Some(sigma),
                ..opts()
            },
        ] {
            let r = lstsq(&ax, &o).unwrap();
            let p = mh(&r, &ax);
            for (i, row) in p.iter().enumerate() {
                for (c, &x) in row.iter().enumerate() {
                    let want = if i == c { 1.0 } else { 0.0 };
                    assert_abs_diff_eq!(x, want, epsilon = 1e-13);
                }
            }
        }
    }
}

/// tr((Hᵀ W H)⁻¹), W = diag(1/σ²), by cofactors: the normal-equation value that the
/// SVD route must agree with.
fn trace_inv_normal(ax: &[[f64; 3]], sigma: &[f64]) -> f64 {
    let mut g = [[0.0; 3]; 3];
    for (a, s) in ax.iter().zip(sigma) {
        let n2 = a[0] * a[0] + a[1] * a[1] + a[2] * a[2];
        for i in 0..3 {
            for j in 0..3 {
                g[i][j] += a[i] * a[j] / n2 / (s * s);
            }
        }
    }
    let cof = |i: usize, j: usize| {
        let (r0, r1) = ((i + 1) % 3, (i + 2) % 3);
        let (c0, c1) = ((j + 1) % 3, (j + 2) % 3);
        g[r0][c0] * g[r1][c1] - g[r0][c1] * g[r1][c0]
    };
    let det = g[0][0] * cof(0, 0) + g[0][1] * cof(0, 1) + g[0][2] * cof(0, 2);
    (cof(0, 0) + cof(1, 1) + cof(2, 2)) / det
}

#[test]
fn weighted_e_t_matches_normal_equations() {
    let ax = six_s(0.37);
    let sigma = [1.0, 2.0, 0.5, 1.5, 3.0, 0.8];
    let r = lstsq(
        &ax,
        &LstsqOptions {
            sigma: Some(&sigma),
            ..opts()
        },
    )
    .unwrap();
    assert_relative_eq!(
        r.e_t.powi(2),
        trace_inv_normal(&ax, &sigma),
        max_relative = 1e-12
    );
    // scaling every σ by 3 scales E_T by 3
    let s3: Vec<f64> = sigma.iter().map(|s| 3.0 * s).collect();
    let r3 = lstsq(
        &ax,
        &LstsqOptions {
            sigma: Some(&s3),
            ..opts()
        },
    )
    .unwrap();
    assert_relative_eq!(r3.e_t, 3.0 * r.e_t, max_relative = 1e-13);
}

#[test]
fn rank_deficient_input_is_a_typed_error() {
    // three coplanar axes plus a repeat: rank 2
    let ax = [
        [1.0, 0.0, 0.0],
        [0.0, 1.0, 0.0],
        [1.0, 1.0, 0.0],
        [1.0, -1.0, 0.0],
    ];
    match lstsq(&ax, &opts()) {
        Err(NumericError::RankDeficient { rank, rel_tol, .. }) => {
            assert_eq!(rank, 2);
            assert_eq!(rel_tol, DEFAULT_RANK_RTOL);
        }
        other => panic!("expected RankDeficient, got {other:?}"),
    }
    let e = lstsq(&ax, &opts()).unwrap_err();
    assert!(e.to_string().contains("rank 2"), "{e}");
    assert!(matches!(
        lstsq(&ax[..2], &opts()),
        Err(NumericError::TooFewSensors { got: 2, need: 3 })
    ));
    assert!(matches!(
        lstsq(&[[0.0; 3], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]], &opts()),
        Err(NumericError::BadAxis { sensor: 0 })
    ));
    let bad = [1.0, -1.0, 1.0, 1.0];
    assert!(matches!(
        lstsq(
            &four_s_1(0.3),
            &LstsqOptions {
                sigma: Some(&bad),
                ..opts()
            }
        ),
        Err(NumericError::BadSigma { sensor: 1, .. })
    ));
}

// ---------------------------------------------------------------- combinations

#[test]
fn combinations_are_lexicographic_and_counted() {
    for n in 0..9usize {
        for m in 0..=n + 1 {
            let all: Vec<Vec<usize>> = Combinations::new(n, m).collect();
            assert_eq!(all.len() as u64, binomial(n as u64, m as u64).unwrap());
            assert!(all.windows(2).all(|w| w[0] < w[1]), "n={n} m={m}");
            assert!(all.iter().all(|c| c.windows(2).all(|p| p[0] < p[1])));
        }
    }
    assert_eq!(binomial(6, 2), Some(15));
}

// ---------------------------------------------------------------- parity

fn vh_and_vvt(v: &[Vec<f64>], ax: &[[f64; 3]]) {
    for (a, ra) in v.iter().enumerate() {
        let mut r = [0.0; 3];
        for (x, h) in ra.iter().zip(ax) {
            let n = (h[0] * h[0] + h[1] * h[1] + h[2] * h[2]).sqrt();
            for c in 0..3 {
                r[c] += x * h[c] / n;
            }
        }
        for x in r {
            assert_abs_diff_eq!(x, 0.0, epsilon = 1e-14);
        }
        for (b, rb) in v.iter().enumerate() {
            let d: f64 = ra.iter().zip(rb).map(|(x, y)| x * y).sum();
            assert_abs_diff_eq!(d, if a == b { 1.0 } else { 0.0 }, epsilon = 1e-14);
        }
    }
}

#[test]
fn parity_basis_is_orthonormal_and_annihilates_h() {
    for ax in [six_s_opt(), six_s(0.2), four_s_1(1.0)] {
        let p = parity_basis(&ax, DEFAULT_RANK_RTOL).unwrap();
        assert_eq!(p.rank, 3);
        assert_eq!(p.v.len(), ax.len() - 3);
        vh_and_vvt(&p.v, &ax);
    }
    // rank 2 array: parity space of dimension n − 2
    let flat = [
        [1.0, 0.0, 0.0],
        [0.0, 1.0, 0.0],
        [1.0, 1.0, 0.0],
        [1.0, 2.0, 0.0],
    ];
    let p = parity_basis(&flat, DEFAULT_RANK_RTOL).unwrap();
    assert_eq!((p.rank, p.v.len()), (2, 2));
    vh_and_vvt(&p.v, &flat);
}

#[test]
fn four_s_1_relation_is_the_parity_space() {
    // Appendix 2 eq (3): (ω_a + ω_b) sin α + √2 (ω_c cos α − ω_d) = 0
    for alpha in [0.3, 0.9553, 1.4_f64] {
        let ax = four_s_1(alpha);
        let (s, c) = alpha.sin_cos();
        let r = vec![s, s, 2f64.sqrt() * c, -(2f64.sqrt())];
        assert!(relation_residual(&ax, &r).unwrap() < 1e-15);
        let v = parity_basis(&ax, DEFAULT_RANK_RTOL).unwrap().v;
        let th = principal_angles(&[r], &v).unwrap();
        assert_abs_diff_eq!(th[0], 0.0, epsilon = 1e-14);
        // one relation: both columns of any pair are parallel, no isolation
        assert_abs_diff_eq!(
            column_separation(&v).unwrap().max_abs_cos,
            1.0,
            epsilon = 1e-14
        );
    }
}

#[test]
fn principal_angles_self_zero_complement_right() {
    let ax = six_s(0.41);
    let v = parity_basis(&ax, DEFAULT_RANK_RTOL).unwrap().v;
    let th = principal_angles(&v, &v).unwrap();
    assert_eq!(th.len(), 3);
    for t in th {
        assert_abs_diff_eq!(t, 0.0, epsilon = 1e-14);
    }
    // the column space of H (transposed rows) is the orthogonal complement
    let cols: Vec<Vec<f64>> = (0..3).map(|c| ax.iter().map(|a| a[c]).collect()).collect();
    let th = principal_angles(&v, &cols).unwrap();
    for t in th {
        assert_abs_diff_eq!(t, std::f64::consts::FRAC_PI_2, epsilon = 1e-14);
    }
    // a tiny rotation is measured accurately (sine branch)
    let e = 1e-9_f64;
    let a = [vec![1.0, 0.0, 0.0]];
    let b = [vec![e.cos(), e.sin(), 0.0]];
    assert_relative_eq!(principal_angles(&a, &b).unwrap()[0], e, max_relative = 1e-9);
    // a non-orthonormal basis of the same span (rows of V mixed) gives zero angles
    let mixed: Vec<Vec<f64>> = vec![
        v[0].iter().zip(&v[1]).map(|(x, y)| 2.0 * x + y).collect(),
        v[1].iter().zip(&v[2]).map(|(x, y)| x - 3.0 * y).collect(),
        v[2].clone(),
    ];
    for t in principal_angles(&mixed, &v).unwrap() {
        assert_abs_diff_eq!(t, 0.0, epsilon = 1e-13);
    }
}

#[test]
fn six_s_column_separation_is_one_over_root_five() {
    // at the optimum HᵀH = 2I, so VᵀV = I − HHᵀ/2 and |cos| = |a_j·a_k| = 1/√5
    let v = parity_basis(&six_s_opt(), DEFAULT_RANK_RTOL).unwrap().v;
    let cs = column_separation(&v).unwrap();
    assert_abs_diff_eq!(cs.max_abs_cos, 1.0 / 5f64.sqrt(), epsilon = 1e-13);
    assert!(cs.zero_columns.is_empty());
}

/// The 15 four-sensor relations of 6S computed from the SVD of each 4-row sub-array.
fn six_s_relations(ax: &[[f64; 3]]) -> Vec<Vec<f64>> {
    Combinations::new(6, 4)
        .map(|keep| {
            let sub: Vec<[f64; 3]> = keep.iter().map(|&j| ax[j]).collect();
            let v = parity_basis(&sub, DEFAULT_RANK_RTOL).unwrap().v;
            let mut r = vec![0.0; 6];
            for (t, &j) in keep.iter().enumerate() {
                r[j] = v[0][t];
            }
            r
        })
        .collect()
}

#[test]
fn six_s_four_sensor_relations_span_the_parity_space() {
    let ax = six_s_opt();
    let rel = six_s_relations(&ax);
    let v = parity_basis(&ax, DEFAULT_RANK_RTOL).unwrap().v;
    for r in &rel {
        assert!(relation_residual(&ax, r).unwrap() < 1e-14);
    }
    for t in principal_angles(&rel, &v).unwrap() {
        assert_abs_diff_eq!(t, 0.0, epsilon = 1e-13);
    }
}

// ---------------------------------------------------------------- simulation

#[test]
fn false_alarm_rate_within_its_interval() {
    let ax = six_s_opt();
    for (p_fa, seed) in [(0.01, 11u64), (0.05, 12)] {
        let mut cfg = SimConfig::new(&ax, seed);
        cfg.p_fa = p_fa;
        cfg.trials = 200_000;
        let r = simulate(&cfg).unwrap();
        assert_eq!(r.seed, seed);
        assert_eq!(r.dof, 3);
        let row = &r.rows[0];
        let (lo, hi) = row.false_alarm_ci.unwrap();
        let rate = row.false_alarm_rate.unwrap();
        assert!(
            lo <= p_fa && p_fa <= hi,
            "seed {seed}: P_fa {p_fa} not in [{lo}, {hi}] (rate {rate})"
        );
        // and the rate lies in the 99.9 % Wilson interval of the nominal P_fa itself
        let k = (p_fa * cfg.trials as f64).round() as u64;
        let (lo, hi) = wilson_interval(k, cfg.trials, 0.999).unwrap();
        assert!(
            lo <= rate && rate <= hi,
            "seed {seed}: rate {rate} not in [{lo}, {hi}]"
        );
    }
}

#[test]
fn chi2_threshold_is_the_quantile() {
    use statrs::distribution::{ChiSquared, ContinuousCDF};
    for dof in 1..6usize {
        for p in [0.9, 0.99, 0.999] {
            let x = chi2_quantile(dof, p).unwrap();
            let cdf = ChiSquared::new(dof as f64).unwrap().cdf(x);
            assert_abs_diff_eq!(cdf, p, epsilon = 1e-10);
        }
    }
    // dof 2: closed form −2 ln(1 − p)
    assert_relative_eq!(
        chi2_quantile(2, 0.999).unwrap(),
        -2.0 * 0.001f64.ln(),
        max_relative = 1e-9
    );
}

#[test]
fn simulation_isolates_large_faults_and_is_reproducible() {
    let ax = six_s_opt();
    let mut cfg = SimConfig::new(&ax, 2024);
    cfg.trials = 50_000;
    cfg.biases = vec![0.0, 3.0, 10.0];
    cfg.relations = Some(six_s_relations(&ax));
    let r = simulate(&cfg).unwrap();
    assert_eq!(r, simulate(&cfg).unwrap());
    for row in &r.rows[1..] {
        let iso = row.isolation.unwrap();
        let pat = row.pattern_isolation.unwrap();
        let missed = row.missed_detection_rate.unwrap();
        assert_abs_diff_eq!(
            missed + iso.correct + iso.wrong + iso.ambiguous,
            1.0,
            epsilon = 1e-12
        );
        assert_abs_diff_eq!(
            missed + pat.correct + pat.wrong + pat.ambiguous,
            1.0,
            epsilon = 1e-12
        );
    }
    let big = &r.rows[2];
    assert!(big.missed_detection_rate.unwrap() < 1e-3);
    assert!(big.isolation.unwrap().correct > 0.99, "{r}");
    assert!(big.pattern_isolation.unwrap().correct > 0.9, "{r}");
    // a GLT never does worse than chance on 4S, where columns are parallel
    let ax4 = four_s_1(0.9553);
    let mut c4 = SimConfig::new(&ax4, 5);
    c4.trials = 20_000;
    c4.biases = vec![20.0];
    let r4 = simulate(&c4).unwrap();
    assert!(r4.rows[0].missed_detection_rate.unwrap() < 0.05);
    let iso = r4.rows[0].isolation.unwrap();
    assert!(iso.correct < 0.5, "4S cannot isolate: {r4}");
    // two random faults: detection only
    let mut c2 = SimConfig::new(&ax, 9);
    c2.trials = 10_000;
    c2.biases = vec![10.0];
    c2.faults = FaultSpec::Random { k: 2 };
    let r2 = simulate(&c2).unwrap();
    assert!(r2.rows[0].isolation.is_none());
    assert!(r2.rows[0].detection_rate > 0.9, "{r2}");
    // a non-relation is refused
    let mut bad = SimConfig::new(&ax, 1);
    bad.relations = Some(vec![vec![1.0, 0.0, 0.0, 0.0, 0.0, 0.0]]);
    assert!(matches!(
        simulate(&bad),
        Err(NumericError::InvalidArgument(_))
    ));
}

// ---------------------------------------------------------------- properties

fn random_unit(rng: &mut Pcg64Mcg) -> [f64; 3] {
    loop {
        let v = [
            rng.random_range(-1.0..1.0),
            rng.random_range(-1.0..1.0),
            rng.random_range(-1.0..1.0),
        ];
        let n2: f64 = v.iter().map(|x| x * x).sum();
        if n2 > 1e-4 && n2 <= 1.0 {
            let n = n2.sqrt();
            return [v[0] / n, v[1] / n, v[2] / n];
        }
    }
}

/// A random rotation from a random unit quaternion.
pub(crate) fn random_rotation(rng: &mut Pcg64Mcg) -> [[f64; 3]; 3] {
    let u = random_unit(rng);
    let th: f64 = rng.random_range(0.0..std::f64::consts::TAU);
    let (s, c) = (th / 2.0).sin_cos();
    let (w, x, y, z) = (c, s * u[0], s * u[1], s * u[2]);
    [
        [
            1.0 - 2.0 * (y * y + z * z),
            2.0 * (x * y - w * z),
            2.0 * (x * z + w * y),
        ],
        [
            2.0 * (x * y + w * z),
            1.0 - 2.0 * (x * x + z * z),
            2.0 * (y * z - w * x),
        ],
        [
            2.0 * (x * z - w * y),
            2.0 * (y * z + w * x),
            1.0 - 2.0 * (x * x + y * y),
        ],
    ]
}

fn random_array(rng: &mut Pcg64Mcg) -> Vec<[f64; 3]> {
    let k = rng.random_range(3..=10usize);
    (0..k).map(|_| random_unit(rng)).collect()
}

fn qc() -> QuickCheck {
    QuickCheck::new()
        .rng(Gen::from_size_and_seed(100, QC_SEED))
        .tests(200)
}

fn prop_invariance(seed: u64) -> TestResult {
    let mut rng = Pcg64Mcg::seed_from_u64(seed);
    let ax = random_array(&mut rng);
    let Ok(base) = lstsq(&ax, &LstsqOptions::default()) else {
        return TestResult::discard();
    };
    if base.singular_values[2] < 1e-3 * base.singular_values[0] {
        return TestResult::discard();
    }
    let rot = random_rotation(&mut rng);
    let mut order: Vec<usize> = (0..ax.len()).collect();
    for i in (1..order.len()).rev() {
        order.swap(i, rng.random_range(0..=i));
    }
    let moved: Vec<[f64; 3]> = order
        .iter()
        .map(|&j| {
            let a = ax[j];
            let sign = if rng.random::<bool>() { -1.0 } else { 1.0 };
            let mut b = [0.0; 3];
            for (r, bi) in rot.iter().zip(b.iter_mut()) {
                *bi = sign * (r[0] * a[0] + r[1] * a[1] + r[2] * a[2]);
            }
            b
        })
        .collect();
    let e2 = match lstsq(&moved, &LstsqOptions::default()) {
        Ok(r) => r.e_t,
        Err(e) => return TestResult::error(format!("seed {seed}: {e}")),
    };
    let rel = (e2 - base.e_t).abs() / base.e_t;
    if rel < 1e-10 {
        TestResult::passed()
    } else {
        TestResult::error(format!(
            "seed {seed}: E_T {} became {e2} under rotation/permutation/sign flips",
            base.e_t
        ))
    }
}

#[test]
fn property_e_t_invariant_under_rotation_permutation_signs() {
    qc().quickcheck(prop_invariance as fn(u64) -> TestResult);
}

fn prop_pejsa(seed: u64) -> TestResult {
    let mut rng = Pcg64Mcg::seed_from_u64(seed);
    let ax = random_array(&mut rng);
    let k = ax.len() as f64;
    match lstsq(&ax, &LstsqOptions::default()) {
        Err(NumericError::RankDeficient { .. }) => TestResult::discard(),
        Err(e) => TestResult::error(format!("seed {seed}: {e}")),
        Ok(r) if r.e_t * r.e_t >= 9.0 / k * (1.0 - 1e-12) => TestResult::passed(),
        Ok(r) => TestResult::error(format!(
            "seed {seed}: E_T² = {} < 9/k = {}",
            r.e_t * r.e_t,
            9.0 / k
        )),
    }
}

#[test]
fn property_pejsa_bound() {
    qc().quickcheck(prop_pejsa as fn(u64) -> TestResult);
}

fn prop_failures_match_lstsq(seed: u64) -> TestResult {
    let mut rng = Pcg64Mcg::seed_from_u64(seed);
    let ax = random_array(&mut rng);
    if ax.len() < 4 {
        return TestResult::discard();
    }
    let f = match failures(&ax, 1, &LstsqOptions::default()) {
        Ok(f) => f,
        Err(e) => return TestResult::error(format!("seed {seed}: {e}")),
    };
    for s in &f.sets {
        let rest: Vec<[f64; 3]> = (0..ax.len())
            .filter(|j| !s.failed.contains(j))
            .map(|j| ax[j])
            .collect();
        let direct = lstsq(&rest, &LstsqOptions::default()).ok().map(|r| r.e_t);
        if direct != s.e_t {
            return TestResult::error(format!("seed {seed}: set {:?}", s.failed));
        }
    }
    TestResult::passed()
}

#[test]
fn property_failures_agree_with_lstsq_on_reduced_arrays() {
    qc().tests(50)
        .quickcheck(prop_failures_match_lstsq as fn(u64) -> TestResult);
}

/// Two (sensor, sign) terms of a relation.
type Terms = [(usize, f64); 2];

/// Appendix 2's fifteen 6S relations, as (cos α terms, sin α terms) of (sensor, sign).
fn paper_six_s_relations() -> Vec<Vec<f64>> {
    let u = (5.0 - 5f64.sqrt()) / 10.0;
    let (s, c) = (u.sqrt(), (1.0 - u).sqrt());
    #[rustfmt::skip]
    let table: [(Terms, Terms); 15] = [
        ([(0, 1.), (1, -1.)], [(2, -1.), (3, -1.)]), // v1
        ([(1, 1.), (2, 1.)], [(0, -1.), (4, -1.)]),  // v2
        ([(2, 1.), (0, -1.)], [(1, 1.), (5, -1.)]),  // v3
        ([(3, 1.), (0, -1.)], [(1, 1.), (4, 1.)]),   // v4
        ([(1, 1.), (3, 1.)], [(0, -1.), (5, 1.)]),   // v5
        ([(4, 1.), (5, -1.)], [(0, -1.), (1, -1.)]), // v6
        ([(3, 1.), (4, 1.)], [(0, -1.), (2, -1.)]),  // v7
        ([(5, 1.), (2, -1.)], [(0, 1.), (3, 1.)]),   // v8
        ([(0, 1.), (5, 1.)], [(2, -1.), (4, -1.)]),  // v9
        ([(4, 1.), (0, -1.)], [(3, 1.), (5, -1.)]),  // v10
        ([(4, 1.), (2, -1.)], [(3, 1.), (1, -1.)]),  // v11
        ([(5, 1.), (3, 1.)], [(1, 1.), (2, -1.)]),   // v12
        ([(1, 1.), (4, -1.)], [(2, 1.), (5, 1.)]),   // v13
        ([(1, 1.), (5, 1.)], [(3, 1.), (4, -1.)]),   // v14
        ([(3, 1.), (2, -1.)], [(4, 1.), (5, 1.)]),   // v15
    ];
    table
        .iter()
        .map(|(cos, sin)| {
            let mut r = vec![0.0; 6];
            for &(j, sg) in cos {
                r[j] += sg * c;
            }
            for &(j, sg) in sin {
                r[j] += sg * s;
            }
            r
        })
        .collect()
}

#[test]
fn paper_six_s_relations_hold_in_float_and_isolate() {
    let ax = six_s_opt();
    let rel = paper_six_s_relations();
    for (i, r) in rel.iter().enumerate() {
        let res = relation_residual(&ax, r).unwrap();
        assert!(res < 1e-15, "v{}: residual {res:e}", i + 1);
    }
    let v = parity_basis(&ax, DEFAULT_RANK_RTOL).unwrap().v;
    for t in principal_angles(&rel, &v).unwrap() {
        assert_abs_diff_eq!(t, 0.0, epsilon = 1e-13);
    }
    let mut cfg = SimConfig::new(&ax, 31);
    cfg.trials = 20_000;
    cfg.biases = vec![12.0];
    cfg.relations = Some(rel);
    let r = simulate(&cfg).unwrap();
    assert!(r.rows[0].pattern_isolation.unwrap().correct > 0.95, "{r}");
}

/// The 6S study table of docs/numeric.md:
/// `cargo test --release --test it numeric::print_six_s_study -- --ignored --nocapture`
#[test]
#[ignore = "prints the study table of docs/numeric.md"]
fn print_six_s_study() {
    let ax = six_s_opt();
    let mut cfg = SimConfig::new(&ax, 296);
    cfg.trials = 1_000_000;
    cfg.biases = vec![0.0, 2.0, 4.0, 6.0, 8.0];
    cfg.relations = Some(paper_six_s_relations());
    let r = simulate(&cfg).unwrap();
    print!("{r}");
    let (lo, hi) = r.rows[0].false_alarm_ci.unwrap();
    println!(
        "false-alarm rate {} in [{lo:.6}, {hi:.6}]",
        r.rows[0].detection_rate
    );
    for f in failures_all(&ax, &LstsqOptions::default()).unwrap() {
        let (w, e) = f.worst.unwrap();
        println!(
            "E_R(6,{}) = {:.15}  worst E_T = {e:.6} at {w:?}",
            f.m,
            f.e_r.unwrap()
        );
    }
}
