//! The claim ledger: every statement of TM-296 that the toolkit decides, with its
//! stable id, in the order of `claims.ids`.
//!
//! This is a register of what is claimed, not of what is true: no verdict is stored
//! here. Each [`ClaimInfo`] names the claim, the section of the ledger it belongs to,
//! restates it in one sentence, and points at the paper (section, page from the table
//! of contents, equation, table or figure).

/// One claim of the paper.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct ClaimInfo {
    /// The stable id, e.g. `err.eq58`.
    pub id: &'static str,
    /// The heading of the ledger it is listed under, e.g. `§3 Geometry of the arrays`.
    pub section: &'static str,
    /// The claim in one sentence.
    pub statement: &'static str,
    /// Where the paper makes it, e.g. `§6 p8–10, eq (58)`.
    pub paper_ref: &'static str,
}

/// The ledger's section headings, in order.
pub const SECTIONS: &[&str] = &[S3, S4, S5, S6, S7, A1, A2];

const S3: &str = "§3 Geometry of the arrays";
const S4: &str = "§4 Reliability";
const S5: &str = "§5 Transformation matrices";
const S6: &str = "§6 Error analysis and the optimal angle";
const S7: &str = "§7 Conclusions and abstract";
const A1: &str = "Appendix 1";
const A2: &str = "Appendix 2: parity relations and failure detection";

/// A verdict the toolkit may reach on a claim.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct VerdictInfo {
    /// The verdict as printed: `holds`, `fails`, `conditional`.
    pub name: &'static str,
    /// What it means.
    pub meaning: &'static str,
}

/// The three verdicts.
pub const VERDICT_VOCABULARY: &[VerdictInfo] = &[
    VerdictInfo {
        name: "holds",
        meaning: "The statement is exactly true under the conditions the paper itself gives.",
    },
    VerdictInfo {
        name: "fails",
        meaning: "The statement is false; the evidence carries the exact counter-result, such as a counterexample, the correct value or the true minimiser.",
    },
    VerdictInfo {
        name: "conditional",
        meaning: "The statement is true only under an extra condition the paper does not state; the evidence spells that condition out exactly, e.g. the set of angles to exclude.",
    },
];

/// What "detected" means for a set of k failures. A fault is an unknown bias added to
/// the outputs of the failed sensors.
pub const DETECTED_DEFINITION: &str = "A set of k failed sensors is detected when every fault on it whose biases are all nonzero changes the parity vector.";

/// What "isolated" means for failures of size k.
pub const ISOLATED_DEFINITION: &str = "Failures of size k are isolated when no fault on one set of k sensors (all biases nonzero) produces the same parity vector as such a fault on a different set of k sensors.";

/// When detection or isolation fails only on an exact lower-dimensional set of fault
/// values, the verdict is `conditional` and that set is named.
pub const EXCEPTIONAL_SET_RULE: &str = "If detection or isolation holds except on an exact lower-dimensional set of fault values, the verdict is conditional and the evidence names that set.";

const fn claim(
    id: &'static str,
    section: &'static str,
    statement: &'static str,
    paper_ref: &'static str,
) -> ClaimInfo {
    ClaimInfo {
        id,
        section,
        statement,
        paper_ref,
    }
}

/// Every claim, in the order of `claims.ids`.
pub const CLAIMS: &[ClaimInfo] = &[
    claim(
        "geom.table2.4S-1",
        S3,
        "Table 2's 4S No1 column is the array defined by eqs (1)–(2), with a, b, c along x1, x2, x3.",
        "§3.2.2 p2, eqs (1)–(2); §5 p7, Table 2",
    ),
    claim(
        "geom.table2.4S-2",
        S3,
        "Table 2's 4S No2 column is the array defined by eqs (3)–(7).",
        "§3.2.3 p2, eqs (3)–(7); §5 p7, Table 2",
    ),
    claim(
        "geom.table2.4S-3",
        S3,
        "Table 2's 4S No3 column is the array defined by eqs (9)–(11), and that array satisfies the equal-neighbour condition of eq (8).",
        "§3.2.4 p2, eqs (8)–(11); §5 p7, Table 2",
    ),
    claim(
        "geom.table2.5S",
        S3,
        "Table 2's 5S column is the array defined by eqs (13)–(19), and that array satisfies the equal-neighbour condition of eq (12).",
        "§3.3.2 p2, eqs (12)–(19); §5 p7, Table 2",
    ),
    claim(
        "geom.table2.6S",
        S3,
        "Table 2's 6S column is the array defined by eqs (20)–(22).",
        "§3.4.3 p2, eqs (20)–(22); §5 p7, Table 2",
    ),
    claim(
        "geom.unit",
        S3,
        "Each sensor axis of each system has unit length whatever α is.",
        "§3 p2, eqs (1)–(22); §5 p7, Table 2",
    ),
    claim(
        "geom.tolerance.4S-1",
        S3,
        "After any single failure, 4S No1 still determines all three body axes.",
        "§3.2.2 p2",
    ),
    claim(
        "geom.tolerance.4S-2",
        S3,
        "After any single failure, 4S No2 still determines all three body axes.",
        "§3.2.3 p2",
    ),
    claim(
        "geom.tolerance.4S-3",
        S3,
        "After any single failure, 4S No3 still determines all three body axes.",
        "§3.2.4 p2; §4.3 p5",
    ),
    claim(
        "geom.tolerance.5S",
        S3,
        "After any two failures, 5S still determines all three body axes.",
        "§3.3.2 p2; §4.3 p5",
    ),
    claim(
        "geom.tolerance.6S",
        S3,
        "After any three failures, 6S still determines all three body axes.",
        "§3.4.3 p2",
    ),
    claim(
        "geom.tolerance.orth",
        S3,
        "The failure sets the orthogonal systems O4, O5, O6-1 and O6-2 survive are exactly those their descriptions allow.",
        "§3.2.1, §3.3.1, §3.4.1, §3.4.2 p2",
    ),
    claim(
        "rel.eq27",
        S4,
        "Eq (27) gives the probability that no more than m of n independent sensors of reliability R have failed.",
        "§4.2 p5, eq (27)",
    ),
    claim(
        "rel.table1.P1",
        S4,
        "The reliability of O4 is P1 = R³(2−R).",
        "§4.3 p5, Table 1",
    ),
    claim(
        "rel.table1.P2",
        S4,
        "The reliability of each of 4S No1, No2 and No3 is P2 = R³(4−3R).",
        "§4.3 p5, Table 1",
    ),
    claim(
        "rel.table1.P3",
        S4,
        "The reliability of O5 is P3 = R³(2−R)².",
        "§4.3 p5, Table 1",
    ),
    claim(
        "rel.table1.P4",
        S4,
        "The reliability of 5S is P4 = R³(10−15R+6R²).",
        "§4.3 p5, Table 1",
    ),
    claim(
        "rel.table1.P5",
        S4,
        "The reliability of O6-1 is P5 = R³(2−R)³.",
        "§4.3 p5, Table 1",
    ),
    claim(
        "rel.table1.P6",
        S4,
        "The reliability of O6-2 is P6 = R³(2−R³).",
        "§4.3 p5, Table 1",
    ),
    claim(
        "rel.table1.P7",
        S4,
        "The reliability of 6S is P7 = R³(20−45R+36R²−10R³).",
        "§4.3 p5, Table 1",
    ),
    claim(
        "rel.table1.cmp",
        S4,
        "On the whole interval 0 ≤ R ≤ 1, P2 ≥ P1, P4 ≥ P3, P7 ≥ P5 and P7 ≥ P6.",
        "§4.3 p5, Table 1",
    ),
    claim(
        "rel.abstract",
        S4,
        "For equal sensor counts, the non-orthogonal arrays are more reliable than the orthogonal ones.",
        "Abstract; §4.3 p5",
    ),
    claim(
        "rel.fig13",
        S4,
        "With R = e^(−t/t0), the reliabilities are ordered 6S ≥ 5S ≥ 4S ≥ 3S at every time t > 0.",
        "§4.1 p5, eqs (23)–(24); §4.3, Fig. 13",
    ),
    claim(
        "tm.left-inverse",
        S5,
        "M = (HᵀH)⁻¹Hᵀ is a left inverse of H for every system and for every reduced H of a tolerated failure set.",
        "§5 p6–8, eqs (28)–(36)",
    ),
    claim(
        "tm.eq37",
        S5,
        "The numbers of failure sets are the binomial coefficients C(n,m): 4 for 4S, 5 and 10 for 5S, 6, 15 and 20 for 6S.",
        "§5 p8, eq (37)",
    ),
    claim(
        "err.eq57",
        S6,
        "The conventional 3S array has E_S = √3.",
        "§6 p8–9, eq (57)",
    ),
    claim(
        "err.eq58",
        S6,
        "Eq (58) is the E_R(4,1) of 4S No1.",
        "§6 p8–10, eq (58)",
    ),
    claim(
        "err.eq59",
        S6,
        "Eq (59) is the E_R(4,0) of 4S No2.",
        "§6 p8–10, eq (59)",
    ),
    claim(
        "err.eq60",
        S6,
        "Eq (60) is the E_R(4,0) of 4S No3.",
        "§6 p8–10, eq (60)",
    ),
    claim(
        "err.eq61",
        S6,
        "Eq (61) is the E_R(5,0) of 5S.",
        "§6 p8–10, eq (61)",
    ),
    claim(
        "err.eq62",
        S6,
        "Eq (62), with u = sin²α of eq (63), is the E_R(6,3) of 6S.",
        "§6 p8–10, eqs (62)–(63)",
    ),
    claim(
        "err.table3.4S-1",
        S6,
        "q(4,1) is minimised at sin²α = 2/3, i.e. α = 54.7356°.",
        "§6 p10, Table 3",
    ),
    claim(
        "err.table3.4S-2",
        S6,
        "q(4,2) is minimised at sin²α = 8/9, i.e. α = 70.5288°.",
        "§6 p10, Table 3",
    ),
    claim(
        "err.table3.4S-3",
        S6,
        "q(4,3) is minimised at sin²α = 2/3, i.e. α = 54.7356°.",
        "§6 p10, Table 3",
    ),
    claim(
        "err.table3.5S",
        S6,
        "q(5) is minimised at sin²α = 2/3, i.e. α = 54.7356°.",
        "§6 p10, Table 3",
    ),
    claim(
        "err.table3.6S",
        S6,
        "q(6) is minimised at sin²α = (5−√5)/10, i.e. α = 31.7175°.",
        "§6 p10, Table 3",
    ),
    claim(
        "err.table3.6S-two",
        S6,
        "On 0° < α < 90°, q(6) has exactly two minimisers, sin²α = (5±√5)/10, and the two angles add up to 90°.",
        "§6 p10",
    ),
    claim(
        "err.table3.solids",
        S6,
        "At their optimal angles the axes of 4S No2, 4S No3 and 6S are normal to the faces of a regular tetrahedron, octahedron and dodecahedron respectively.",
        "§6 p10, Table 3",
    ),
    claim(
        "err.three-left",
        S6,
        "Whenever only three sensors remain (m = 1 for 4S, 2 for 5S, 3 for 6S), E_R exceeds E_S at every α.",
        "§6 p9–10, Figs. 14–18",
    ),
    claim(
        "err.below-es",
        S6,
        "With no failures, every redundant system has some α at which E_R is below E_S.",
        "§6 p9, Figs. 14–18",
    ),
    claim(
        "err.fail-sets-differ",
        S6,
        "Failure sets of the same size can give different E_T, which is why the paper averages them into E_R.",
        "§6 p9",
    ),
    claim(
        "err.select.4S-1",
        S6,
        "For 4S No1, E_R(4,0) is independent of α, so minimising E_R(4,1) minimises both.",
        "§6 p10, Fig. 14",
    ),
    claim(
        "err.select.4S-2",
        S6,
        "For 4S No2, the α minimising E_R(4,0) minimises E_R(4,1) as well.",
        "§6 p10, Fig. 15",
    ),
    claim(
        "err.select.4S-3",
        S6,
        "For 4S No3, the α minimising E_R(4,0) minimises E_R(4,1) as well.",
        "§6 p10, Fig. 16",
    ),
    claim(
        "err.select.5S",
        S6,
        "For 5S, the α minimising E_R(5,0) minimises E_R(5,1) and E_R(5,2) as well.",
        "§6 p10, Fig. 17",
    ),
    claim(
        "err.select.6S",
        S6,
        "For 6S, the α minimising E_R(6,3) minimises E_R(6,0), E_R(6,1) and E_R(6,2) as well.",
        "§6 p10, Fig. 18",
    ),
    claim(
        "concl.improvement.4S",
        S7,
        "With no failures and at its optimal α, the four-sensor system's E_R is 13.4 % smaller than E_S.",
        "§7 p11; Abstract",
    ),
    claim(
        "concl.improvement.5S",
        S7,
        "With no failures and at its optimal α, the E_R of 5S is 22.5 % smaller than E_S.",
        "§7 p11; Abstract",
    ),
    claim(
        "concl.improvement.6S",
        S7,
        "With no failures and at its optimal α, the E_R of 6S is 29.3 % smaller than E_S.",
        "§7 p11; Abstract",
    ),
    claim(
        "concl.alpha-independent",
        S7,
        "For each system the optimal α is the same whether no sensor, or any allowed number of sensors, has failed.",
        "§7 p11; Abstract",
    ),
    claim(
        "concl.axes-differ",
        S7,
        "At the optimal α the per-axis errors E_x1, E_x2, E_x3 each differ from the others (§7: 「それぞれ異なっている」), so which body axis is taken as roll, pitch or yaw must be chosen.",
        "§7 p11",
    ),
    claim(
        "app1.eq1-2",
        A1,
        "For 4S No1 with no failures, E_x1 = E_x2 = √(3+cos²α)/2 and E_x3 = √((1+sin²α)/2).",
        "Appendix 1 p11, eqs (1)–(2)",
    ),
    claim(
        "app1.eq3",
        A1,
        "For 4S No1, E_R(4,0) equals √(5/2) at every α.",
        "Appendix 1 p11, eq (3)",
    ),
    claim(
        "app1.eq4-5",
        A1,
        "For 6S with no failures, each per-axis error is √2/2 and E_R(6,0) = √(3/2).",
        "Appendix 1 p11, eqs (4)–(5)",
    ),
    claim(
        "app1.eq6-8",
        A1,
        "For 6S after one failure, the per-axis errors are as listed in eqs (6)–(8).",
        "Appendix 1 p11–12, eqs (6)–(8)",
    ),
    claim(
        "app1.eq9-10",
        A1,
        "For 6S, every single failure gives E_T = √2, so E_R(6,1) = √2.",
        "Appendix 1 p12, eqs (9)–(10)",
    ),
    claim(
        "app2.eq3",
        A2,
        "Eliminating the body rates from the 4S No1 model of eq (1) yields the relation of eq (3).",
        "Appendix 2 p12, eqs (1)–(3)",
    ),
    claim(
        "app2.rel.4S-1",
        A2,
        "The tabulated 4S No1 relation is zero for every error-free set of outputs.",
        "Appendix 2 p12–13, table",
    ),
    claim(
        "app2.rel.4S-2",
        A2,
        "The tabulated 4S No2 relation is zero for every error-free set of outputs.",
        "Appendix 2 p12–13, table",
    ),
    claim(
        "app2.rel.4S-3",
        A2,
        "The tabulated 4S No3 relation is zero for every error-free set of outputs.",
        "Appendix 2 p12–13, table",
    ),
    claim(
        "app2.any-alpha",
        A2,
        "The 4S and 5S relations are valid at every α, not only the optimal one.",
        "Appendix 2 p13",
    ),
    claim(
        "app2.5S-beta",
        A2,
        "The 5S relations are valid only with β = 72°.",
        "Appendix 2 p13",
    ),
    claim(
        "app2.6S-alpha",
        A2,
        "The 6S relations are valid only at the optimal angle sin²α = (5−√5)/10.",
        "Appendix 2 p13",
    ),
    claim(
        "app2.span",
        A2,
        "For each system the tabulated relations span the whole parity space, of dimension n−3.",
        "Appendix 2 p12–13, table",
    ),
    claim(
        "app2.fdi.4S",
        A2,
        "In a 4S system one failure can be detected but not attributed to a sensor.",
        "Appendix 2 p12",
    ),
    claim(
        "app2.fdi.5S",
        A2,
        "In 5S a first failure is detected and isolated (a failure of a moves exactly v1–v4), and a second one is then detected but not isolated.",
        "Appendix 2 p13",
    ),
    claim(
        "app2.fdi.6S",
        A2,
        "In 6S the first two failures are detected and isolated, and a third is detected only.",
        "Appendix 2 p13",
    ),
    claim(
        "app2.rel.5S.v1",
        A2,
        "The 5S relation v1 is zero for every error-free set of outputs.",
        "Appendix 2 p12–13, table",
    ),
    claim(
        "app2.rel.5S.v2",
        A2,
        "The 5S relation v2 is zero for every error-free set of outputs.",
        "Appendix 2 p12–13, table",
    ),
    claim(
        "app2.rel.5S.v3",
        A2,
        "The 5S relation v3 is zero for every error-free set of outputs.",
        "Appendix 2 p12–13, table",
    ),
    claim(
        "app2.rel.5S.v4",
        A2,
        "The 5S relation v4 is zero for every error-free set of outputs.",
        "Appendix 2 p12–13, table",
    ),
    claim(
        "app2.rel.5S.v5",
        A2,
        "The 5S relation v5 is zero for every error-free set of outputs.",
        "Appendix 2 p12–13, table",
    ),
    claim(
        "app2.rel.6S.v1",
        A2,
        "The 6S relation v1 is zero for every error-free set of outputs (at the angle the appendix requires).",
        "Appendix 2 p12–13, table",
    ),
    claim(
        "app2.rel.6S.v2",
        A2,
        "The 6S relation v2 is zero for every error-free set of outputs (at the angle the appendix requires).",
        "Appendix 2 p12–13, table",
    ),
    claim(
        "app2.rel.6S.v3",
        A2,
        "The 6S relation v3 is zero for every error-free set of outputs (at the angle the appendix requires).",
        "Appendix 2 p12–13, table",
    ),
    claim(
        "app2.rel.6S.v4",
        A2,
        "The 6S relation v4 is zero for every error-free set of outputs (at the angle the appendix requires).",
        "Appendix 2 p12–13, table",
    ),
    claim(
        "app2.rel.6S.v5",
        A2,
        "The 6S relation v5 is zero for every error-free set of outputs (at the angle the appendix requires).",
        "Appendix 2 p12–13, table",
    ),
    claim(
        "app2.rel.6S.v6",
        A2,
        "The 6S relation v6 is zero for every error-free set of outputs (at the angle the appendix requires).",
        "Appendix 2 p12–13, table",
    ),
    claim(
        "app2.rel.6S.v7",
        A2,
        "The 6S relation v7 is zero for every error-free set of outputs (at the angle the appendix requires).",
        "Appendix 2 p12–13, table",
    ),
    claim(
        "app2.rel.6S.v8",
        A2,
        "The 6S relation v8 is zero for every error-free set of outputs (at the angle the appendix requires).",
        "Appendix 2 p12–13, table",
    ),
    claim(
        "app2.rel.6S.v9",
        A2,
        "The 6S relation v9 is zero for every error-free set of outputs (at the angle the appendix requires).",
        "Appendix 2 p12–13, table",
    ),
    claim(
        "app2.rel.6S.v10",
        A2,
        "The 6S relation v10 is zero for every error-free set of outputs (at the angle the appendix requires).",
        "Appendix 2 p12–13, table",
    ),
    claim(
        "app2.rel.6S.v11",
        A2,
        "The 6S relation v11 is zero for every error-free set of outputs (at the angle the appendix requires).",
        "Appendix 2 p12–13, table",
    ),
    claim(
        "app2.rel.6S.v12",
        A2,
        "The 6S relation v12 is zero for every error-free set of outputs (at the angle the appendix requires).",
        "Appendix 2 p12–13, table",
    ),
    claim(
        "app2.rel.6S.v13",
        A2,
        "The 6S relation v13 is zero for every error-free set of outputs (at the angle the appendix requires).",
        "Appendix 2 p12–13, table",
    ),
    claim(
        "app2.rel.6S.v14",
        A2,
        "The 6S relation v14 is zero for every error-free set of outputs (at the angle the appendix requires).",
        "Appendix 2 p12–13, table",
    ),
    claim(
        "app2.rel.6S.v15",
        A2,
        "The 6S relation v15 is zero for every error-free set of outputs (at the angle the appendix requires).",
        "Appendix 2 p12–13, table",
    ),
];

/// Looks a claim up by id.
pub fn claim_info(id: &str) -> Option<&'static ClaimInfo> {
    CLAIMS.iter().find(|c| c.id == id)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn exactly_87_unique_nonempty_ids() {
        assert_eq!(CLAIMS.len(), 87);
        for (i, c) in CLAIMS.iter().enumerate() {
            assert!(!c.id.is_empty() && !c.statement.is_empty() && !c.paper_ref.is_empty());
            assert!(!c.id.contains(char::is_whitespace), "{}", c.id);
            assert!(
                CLAIMS[..i].iter().all(|d| d.id != c.id),
                "duplicate {}",
                c.id
            );
            assert!(SECTIONS.contains(&c.section), "{}", c.id);
            assert!(claim_info(c.id).is_some());
        }
    }

    #[test]
    fn sections_follow_the_ledger_order() {
        let mut last = 0;
        for c in CLAIMS {
            let k = SECTIONS.iter().position(|s| *s == c.section).unwrap();
            assert!(k >= last, "{} out of section order", c.id);
            last = k;
        }
    }

    #[test]
    fn id_prefixes_match_sections() {
        for c in CLAIMS {
            let want = match c.id.split('.').next().unwrap() {
                "geom" => S3,
                "rel" => S4,
                "tm" => S5,
                "err" => S6,
                "concl" => S7,
                "app1" => A1,
                "app2" => A2,
                other => panic!("unknown prefix {other}"),
            };
            assert_eq!(c.section, want, "{}", c.id);
        }
    }

    #[test]
    fn vocabulary() {
        let names: Vec<&str> = VERDICT_VOCABULARY.iter().map(|v| v.name).collect();
        assert_eq!(names, ["holds", "fails", "conditional"]);
        assert!(VERDICT_VOCABULARY.iter().all(|v| !v.meaning.is_empty()));
        assert!(!DETECTED_DEFINITION.is_empty() && !ISOLATED_DEFINITION.is_empty());
        assert!(!EXCEPTIONAL_SET_RULE.is_empty());
    }
}
