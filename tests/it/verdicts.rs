//! Issue 6: the full verdict set of the ledger, as a regression test. Each
//! line is (id, expected verdict, why that verdict is right); the test fails
//! when any verdict changes.

use redimu::claims::ledger::CLAIMS;
use redimu::claims::registry::verify;
use std::collections::HashMap;

const H: &str = "holds";
const F: &str = "fails";
const C: &str = "conditional";

/// (id, verdict, reason).
const EXPECTED: &[(&str, &str, &str)] = &[
    // §3
    ("geom.table2.4S-1", H, "Table 2's 4S No1 column is entry for entry the axes a, b, c = x1, x2, x3 and d of eqs (1)–(2)"),
    ("geom.table2.4S-2", H, "every entry of the 4S No2 column equals the axis solved from eqs (3)–(7)"),
    ("geom.table2.4S-3", H, "the 4S No3 column is the array of eqs (9)–(11) and its dot products are the equal ones of eq (8)"),
    ("geom.table2.5S", H, "the 5S column is the array of eqs (13)–(19) with β = 72°, and eq (12)'s dot products agree"),
    ("geom.table2.6S", H, "the 6S column is the array of eqs (20)–(22)"),
    ("geom.unit", H, "each of the 47 axes has |h|² = s² + c² = 1 (or a constant 1) identically"),
    ("geom.tolerance.4S-1", H, "no 3-sensor subset of 4S No1 has a determinant vanishing for 0 < u < 1"),
    ("geom.tolerance.4S-2", H, "the four triples of 4S No2 have determinants without roots in (0, 1)"),
    ("geom.tolerance.4S-3", H, "the four triples of 4S No3 have determinants without roots in (0, 1)"),
    ("geom.tolerance.5S", H, "all 16 subsets of at least three 5S sensors keep rank 3 for every α"),
    ("geom.tolerance.6S", C, "at u = 1/2 (α = 45°) the triples left after losing ace, adf, bcf or bde are coplanar; the paper states no such exception"),
    ("geom.tolerance.orth", C, "3S, O4, O5, O6-1 as described; O6-2 tolerates exactly §3.4.2's failures only if its IMUs are never combined (geometrically losing a and e still spans)"),
    // §4
    ("rel.eq27", H, "eq (27) is the binomial tail Σ_{k≤m} C(n,k) R^(n−k)(1−R)^k, equal to the enumeration of failure sets for all n ≤ 8"),
    ("rel.table1.P1", H, "O4 doubles one axis (a, b) and has c, d single: R(2−R)·R² = R³(2−R)"),
    ("rel.table1.P2", H, "each 4S tolerates any single failure: R⁴ + 4R³(1−R) = R³(4−3R)"),
    ("rel.table1.P3", H, "O5 = one single axis and two doubled axes: R·(R(2−R))² = R³(2−R)²"),
    ("rel.table1.P4", H, "5S tolerates any two failures: the 3-of-5 polynomial is R³(10−15R+6R²)"),
    ("rel.table1.P5", H, "O6-1 is three doubled axes: (R(2−R))³"),
    ("rel.table1.P6", H, "two separate IMUs in parallel: 1 − (1−R³)² = R³(2−R³), the paper's own model of O6-2"),
    ("rel.table1.P7", C, "3-of-6 gives P7, but at α = 45° four triples are singular and the reliability is lower"),
    ("rel.table1.cmp", H, "P2−P1 = 2R³(1−R), P4−P3 = R³(1−R)(6−5R), and P7−P5, P7−P6 have no sign change on [0, 1] (exact root isolation)"),
    ("rel.abstract", H, "every skewed P exceeds the orthogonal P with as many sensors on 0 < R < 1"),
    ("rel.fig13", H, "R = e^(−t/t0) ∈ (0, 1) for t > 0, and there P7 ≥ P4 ≥ P2 ≥ R³ exactly"),
    // §5
    ("tm.left-inverse", H, "adj(G)·G = det(G)·I, so M = adj(G)Hᵀ/det G satisfies MH = I for all 140 spanning failure sets"),
    ("tm.eq37", H, "C(4,1) = 4; C(5,1) = 5, C(5,2) = 10; C(6,1) = 6, C(6,2) = 15, C(6,3) = 20"),
    // §6
    ("err.eq57", H, "3S has H = I, so tr (HᵀH)⁻¹ = 3 and E_S = √3"),
    ("err.eq58", H, "E_R(4,1)² = (4 − 3u²)/(2u(1−u)) = (3 + 4/s² + 1/c²)/2"),
    ("err.eq59", H, "E_R(4,0)² of 4S No2 = (16 − 9u)/(3u(4 − 3u)) = (7 + 9c²)/(3s²(1 + 3c²))"),
    ("err.eq60", H, "E_R(4,0)² of 4S No3 = (4 − 3u)/(4u(1−u)) = (4c² + s²)/(4c²s²)"),
    ("err.eq61", H, "E_R(5,0)² = (4 − 3u)/(5u(1−u)) = (4c² + s²)/(5c²s²)"),
    ("err.eq62", H, "the mean of the 20 E_T² of 6S reduces to the same rational function of u as eq (62)"),
    ("err.table3.4S-1", H, "(4 − 3u²)/(2u(1−u)) has derivative numerator ∝ 3u² − 8u + 4 = (3u − 2)(u − 2): only u = 2/3 in (0, 1)"),
    ("err.table3.4S-2", H, "(16 − 9u)/(3u(4−3u)) is minimal at u = 8/9 (the other critical point 8/3 is outside (0, 1))"),
    ("err.table3.4S-3", H, "(4 − 3u)/(4u(1−u)) is minimal at u = 2/3 (the other root 2 is outside)"),
    ("err.table3.5S", H, "(4 − 3u)/(5u(1−u)) is the 4S No3 function times 4/5: the same minimiser u = 2/3"),
    ("err.table3.6S", H, "u = (5−√5)/10 is one of the two global minimisers of E_R(6,3)²"),
    ("err.table3.6S-two", H, "E_R(6,3)² is symmetric under u ↦ 1 − u; its global minimisers are (5 ± √5)/10, summing to 1"),
    ("err.table3.solids", H, "at the optima the pairwise cosines are −1/3 (tetrahedron), ±1/3 (cube diagonals = octahedron face normals), ±1/√5 (dodecahedron)"),
    ("err.three-left", H, "three unit axes give E_T² ≥ 3 with equality only for an orthogonal triad; the exact infima are all > 3"),
    ("err.below-es", H, "min E_R(n,0)² = 5/2, 9/4, 9/4, 9/5, 3/2 for the five systems, all < 3"),
    ("err.fail-sets-differ", C, "true for most (system, m), but for 4S No3, 5S and 6S with one failure all failure sets give the same E_T"),
    ("err.select.4S-1", H, "E_R(4,0)² = 5/2 is constant, so u = 2/3 minimises both"),
    ("err.select.4S-2", H, "E_R(4,1)² = (27u² − 90u + 64)/(12u(1−u)) is also minimal at u = 8/9"),
    ("err.select.4S-3", H, "E_R(4,1)² = 2·E_R(4,0)², so the minimiser is shared"),
    ("err.select.5S", F, "E_R(5,2)² = (14−10u)/(5u(1−u)) has its minimum at u = (7−√14)/5, not 2/3"),
    ("err.select.6S", H, "E_R(6,0), E_R(6,1) are constant and E_R(6,2)² has the same two minimisers (5 ± √5)/10"),
    // §7
    ("concl.improvement.4S", C, "1 − √(3/4) = 13.4 % for 4S No2 and No3, but 4S No1 gives 1 − √(5/6) = 8.7 %; the paper does not say which 4S"),
    ("concl.improvement.5S", H, "1 − √(9/5)/√3 = 1 − √(3/5) = 22.5 %"),
    ("concl.improvement.6S", H, "1 − √(3/2)/√3 = 1 − √(1/2) = 29.3 %"),
    ("concl.alpha-independent", F, "5S with two failures is optimal at α = 53.83°, not at the 54.74° of no failure"),
    ("concl.axes-differ", F, "at every optimum without failures HᵀH = (n/3)I, so E_x1 = E_x2 = E_x3; even the one unequal case, 5S with two failures (21/10, 21/10, 12/5), has two equal"),
    ("app1.eq1-2", H, "for 4S No1, E_x1² = E_x2² = (3 + c²)/4 and E_x3² = (1 + s²)/2 identically"),
    ("app1.eq3", H, "E_x1² + E_x2² + E_x3² = (3 + c²)/2 + (1 + s²)/2 = 5/2"),
    ("app1.eq4-5", H, "6S has HᵀH = 2I for every α, so each E_xi² = 1/2 and E_R(6,0)² = 3/2"),
    ("app1.eq6-8", H, "the 18 per-axis errors of 6S with one failure equal eqs (6)–(8) as functions of α"),
    ("app1.eq9-10", H, "removing a unit axis h from the tight frame 2I leaves eigenvalues 1, 2, 2: tr (2I − hhᵀ)⁻¹ = 1 + 1/2 + 1/2 = 2 for every l"),
    // Appendix 2
    ("app2.eq3", H, "eq (1)'s 4×3 matrix has a one-dimensional left null space spanned by eq (3)'s coefficients"),
    ("app2.rel.4S-1", H, "the relation's coefficient vector r has rᵀH = 0 identically in α"),
    ("app2.rel.4S-2", H, "rᵀH = 0 identically in α"),
    ("app2.rel.4S-3", H, "rᵀH = 0 identically in α"),
    ("app2.any-alpha", H, "every 4S and 5S relation annihilates H for all α"),
    ("app2.5S-beta", H, "the 5S relations annihilate H for every α exactly when β = 72° in (0°, 180°)"),
    ("app2.6S-alpha", C, "12 of the 15 6S relations need sin²α = (5−√5)/10, but v1, v6 and v15 hold for every α"),
    ("app2.span", H, "the relations have rank n − 3 = 1, 2, 3 for 4S, 5S, 6S"),
    ("app2.fdi.4S", H, "one relation, every column nonzero (detected) and all columns parallel (not isolated)"),
    ("app2.fdi.5S", H, "the five columns of V are pairwise independent (isolated), and after one failure the remaining relation detects but cannot isolate"),
    ("app2.fdi.6S", C, "simultaneous double faults are isolated except on an exact line of bias values for 45 pairs of 2-sets; a third failure is detected only"),
    ("app2.rel.5S.v1", H, "rᵀH = 0 identically in α (β = 72°)"),
    ("app2.rel.5S.v2", H, "rᵀH = 0 identically in α (β = 72°)"),
    ("app2.rel.5S.v3", H, "rᵀH = 0 identically in α (β = 72°)"),
    ("app2.rel.5S.v4", H, "rᵀH = 0 identically in α (β = 72°)"),
    ("app2.rel.5S.v5", H, "rᵀH = 0 identically in α (β = 72°)"),
    ("app2.rel.6S.v1", H, "rᵀH = 0 for every α"),
    ("app2.rel.6S.v2", H, "rᵀH = 0 at the stated sin²α = (5−√5)/10"),
    ("app2.rel.6S.v3", H, "rᵀH = 0 at the stated sin²α = (5−√5)/10"),
    ("app2.rel.6S.v4", H, "rᵀH = 0 at the stated sin²α = (5−√5)/10"),
    ("app2.rel.6S.v5", H, "rᵀH = 0 at the stated sin²α = (5−√5)/10"),
    ("app2.rel.6S.v6", H, "rᵀH = 0 for every α"),
    ("app2.rel.6S.v7", H, "rᵀH = 0 at the stated sin²α = (5−√5)/10"),
    ("app2.rel.6S.v8", H, "rᵀH = 0 at the stated sin²α = (5−√5)/10"),
    ("app2.rel.6S.v9", H, "rᵀH = 0 at the stated sin²α = (5−√5)/10"),
    ("app2.rel.6S.v10", H, "rᵀH = 0 at the stated sin²α = (5−√5)/10"),
    ("app2.rel.6S.v11", H, "rᵀH = 0 at the stated sin²α = (5−√5)/10"),
    ("app2.rel.6S.v12", H, "rᵀH = 0 at the stated sin²α = (5−√5)/10"),
    ("app2.rel.6S.v13", H, "rᵀH = 0 at the stated sin²α = (5−√5)/10"),
    ("app2.rel.6S.v14", H, "rᵀH = 0 at the stated sin²α = (5−√5)/10"),
    ("app2.rel.6S.v15", H, "rᵀH = 0 for every α"),
];

/// Verdicts under review: (id, current verdict, proposed verdict, why).
/// Either is accepted; anything else fails the test.
const DISPUTED: &[(&str, &str, &str, &str)] = &[];

#[test]
fn the_verdict_of_every_claim() {
    let results = verify(None).expect("verify runs");
    let got: HashMap<String, String> = results
        .iter()
        .map(|r| {
            let j = r.to_json();
            (
                j["id"].as_str().unwrap().to_string(),
                j["verdict"].as_str().unwrap().to_string(),
            )
        })
        .collect();
    let mut listed: Vec<&str> = EXPECTED.iter().map(|e| e.0).collect();
    listed.extend(DISPUTED.iter().map(|d| d.0));
    let mut ids: Vec<&str> = CLAIMS.iter().map(|c| c.id).collect();
    listed.sort();
    ids.sort();
    assert_eq!(listed, ids, "the table lists every claim id once");
    let mut changed = Vec::new();
    for (id, want, why) in EXPECTED {
        assert!(!why.is_empty());
        if got[*id] != *want {
            changed.push(format!("{id}: expected {want} ({why}), got {}", got[*id]));
        }
    }
    for (id, current, proposed, _) in DISPUTED {
        if got[*id] != *current && got[*id] != *proposed {
            changed.push(format!(
                "{id}: expected {current} or {proposed}, got {}",
                got[*id]
            ));
        }
    }
    assert!(
        changed.is_empty(),
        "verdicts changed:\n{}",
        changed.join("\n")
    );
}
