//! Exact detection and isolation of fixed arrays past n = 10 (issue #12, item 6):
//! the rank route (`analyses::fdi_ranks`, ranks of sets of rows of H from the
//! exact sweep) against the parity-matrix route (`analyses::fdi`, null spaces
//! of columns of V = ker Hᵀ) wherever both run, and against rules a reviewer can
//! follow on two known arrays.

use crate::algebra::gen::{check, ensure, Draws};
use redimu::algebra::budget::WorkMeter;
use redimu::algebra::{linear, AlphaPoly, Matrix, Poly, Ring, Surd, Tower};
use redimu::analyses::analyze::{analyze, Options};
use redimu::analyses::exact_sweep::ExactSweep;
use redimu::analyses::fdi::{fdi, Ability, FdiSummary};
use redimu::analyses::fdi_ranks::fdi_by_ranks;
use redimu::array::file::read;
use redimu::array::SensorArray;
use std::path::PathBuf;

fn data(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("tests/data")
        .join(name)
}

fn array_of(rows: &[[i64; 3]]) -> SensorArray {
    let h = Matrix::from_rows(
        rows.iter()
            .map(|r| {
                r.iter()
                    .map(|&x| AlphaPoly::scalar(Poly::constant(Surd::int(x))))
                    .collect()
            })
            .collect(),
    );
    SensorArray {
        name: "drawn".into(),
        sensors: (0..rows.len()).map(|i| format!("s{i}")).collect(),
        h,
        tower: Tower::new(),
    }
}

fn h_of(arr: &SensorArray) -> Matrix<Surd> {
    arr.h.map(|x| x.parts()[0].coeff(0))
}

/// The parity-matrix route, as `analyze` ran it up to n = 10.
fn by_parity_matrix(arr: &SensorArray, kmax: usize) -> Vec<FdiSummary> {
    let v = linear::nullspace(&h_of(arr).transpose());
    fdi(&v, arr.n(), kmax)
        .iter()
        .map(FdiSummary::from)
        .collect()
}

/// The exact sweep of a fixed array, on a meter that never refuses.
fn sweep(arr: &SensorArray) -> ExactSweep {
    ExactSweep::new_metered(arr, None, &mut WorkMeter::unlimited())
        .unwrap()
        .unwrap()
}

fn by_ranks(arr: &SensorArray, kmax: usize) -> Option<Vec<FdiSummary>> {
    fdi_by_ranks(&sweep(arr), kmax)
}

/// Seeded: 4 … 8 axes drawn from a small pool of integer directions, so that
/// parallel axes, coplanar sets and rank-deficient arrays are common; every
/// k ≤ min(n − 3, 3). Where H has rank 3 the two routes must agree; where it
/// has not, the rank route declines.
#[test]
fn ranks_decide_as_the_parity_matrix_does() {
    use std::sync::atomic::{AtomicUsize, Ordering};
    // Cases where some k is not `yes`: the property must meet them.
    static FAILING: AtomicUsize = AtomicUsize::new(0);
    check("fdi ranks = parity matrix", 60, 40, |d: &mut Draws| {
        let n = 4 + d.below(5) as usize;
        let rows: Vec<[i64; 3]> = (0..n)
            .map(|_| match [d.small(2), d.small(2), d.small(1)] {
                // a zero row (as past the recipe's end): the first axis
                [0, 0, 0] => [1, 0, 0],
                r => r,
            })
            .collect();
        let arr = array_of(&rows);
        let kmax = (n - 3).min(3);
        let full_rank = linear::rank(&h_of(&arr)) == 3;
        match by_ranks(&arr, kmax) {
            None => ensure(!full_rank, || format!("{rows:?}: declined at rank 3")),
            Some(mine) => {
                ensure(full_rank, || format!("{rows:?}: decided at rank < 3"))?;
                let theirs = by_parity_matrix(&arr, kmax);
                if mine
                    .iter()
                    .any(|r| r.detected != Ability::Yes || r.isolated != Ability::Yes)
                {
                    FAILING.fetch_add(1, Ordering::Relaxed);
                }
                ensure(mine == theirs, || {
                    format!("{rows:?}: ranks {mine:?}, parity matrix {theirs:?}")
                })
            }
        }
    });
    assert!(
        FAILING.load(Ordering::Relaxed) > 0,
        "no case with a failing k"
    );
}

/// `tests/data/plane9_tri3.toml` (n = 12): nine axes in a plane and a, b, c off
/// it. Detected for k ≤ 2 because any ten of the axes contain one off the plane
/// and so span; not isolated for k = 2, by the witness of the file's comment,
/// checked here exactly with V: V·(E_{ab}(t + 1, 1) − E_{ac}(t, −1)) = 0 for
/// every t, a two-parameter family, i.e. almost every fault on {a, b}.
#[test]
fn a_plane_of_nine_and_three_is_not_isolated_for_two_failures() {
    let arr = read(&data("plane9_tri3.toml")).unwrap();
    let e = arr.exact.as_ref().unwrap();
    let rep = analyze(&arr, &Options::default()).unwrap();
    let fdi = rep.parity.unwrap().fdi;
    let expect = [
        (1, Ability::Yes, Ability::Yes),
        (2, Ability::Yes, Ability::No),
    ];
    assert_eq!(fdi.len(), expect.len());
    for (r, (k, det, iso)) in fdi.iter().zip(expect) {
        assert_eq!((r.k, r.detected, r.isolated), (k, det, iso));
    }
    // The witness, with V from the parity-matrix route.
    let v = linear::nullspace(&h_of(&e.array).transpose());
    let [a, b, c] = ["a", "b", "c"].map(|s| e.array.index(s).unwrap());
    for t in [-3i64, 0, 1, 7] {
        let mut diff = vec![Surd::zero(); e.array.n()];
        diff[a] = Surd::int(t + 1) - &Surd::int(t);
        diff[b] = Surd::int(1);
        diff[c] = Surd::int(1); // −(−1)
        for row in &v {
            let p = row
                .iter()
                .zip(&diff)
                .fold(Surd::zero(), |s, (x, y)| s + &(x.clone() * y));
            assert!(p.is_zero(), "t = {t}: parity vectors differ");
        }
    }
    // And the old route at n = 12 says the same.
    assert_eq!(by_parity_matrix(&e.array, 2), fdi);
}

/// `tests/data/ico_dodeca16.toml` (n = 16, over Q(√5)): every 12 of the axes
/// span (the exact sweep finds no singular set for m ≤ 4), so a fault on at
/// most four sensors that V does not see would be Hx with x orthogonal to
/// twelve spanning axes, x = 0: one and two failures are detected and
/// isolated. The parity-matrix route (7140 null spaces of 13 × 4 matrices over
/// Q(√5) for k = 2) says the same.
#[test]
fn sixteen_exact_axes_are_detected_and_isolated_for_two_failures() {
    let arr = read(&data("ico_dodeca16.toml")).unwrap();
    let e = arr.exact.as_ref().unwrap();
    let sw = sweep(&e.array);
    for m in 0..=4 {
        sw.for_each(m, &mut |failed, g| {
            assert_eq!(sw.rank(g), 3, "{failed:?}");
            Ok::<(), ()>(())
        })
        .unwrap();
    }
    let rep = analyze(&arr, &Options::default()).unwrap();
    let p = rep.parity.unwrap();
    assert_eq!(p.fdi_method, "exact, k ≤ 2");
    for r in &p.fdi {
        assert_eq!(
            (r.detected, r.isolated),
            (Ability::Yes, Ability::Yes),
            "k = {}",
            r.k
        );
    }
    assert_eq!(p.fdi.len(), 2);
    assert_eq!(by_parity_matrix(&e.array, 2), p.fdi);
    // rank H = 3 is what the rank route rests on.
    assert_eq!(linear::rank(&h_of(&e.array)), 3);
}
