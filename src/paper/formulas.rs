//! The paper's closed-form statements: reliability (§4 p5, Table 1), failure-set counts
//! (§5, eq 37), the error measures (§6 p8, eqs (57)–(63), Table 3), Appendix 1 (p11),
//! and the numbers of the conclusions (§7 p11) and the abstract.
//!
//! All transcribed as printed; none is computed here.
//!
//! # Reliability (§4)
//!
//! With a constant failure rate λ = 1/t0 (eq 23), a sensor survives to time t with
//! probability R = e^(−t/t0) (eq 24). A series arrangement of n sensors has
//! P = Rⁿ (eq 25), a parallel one P = 1 − (1 − R)ⁿ (eq 26), and an array that survives
//! any m failures out of n (n > m) has, by eq (27),
//!
//! P_a = Rⁿ + C(n, n−1) Rⁿ⁻¹ (1−R) + … + C(n, n−m) Rⁿ⁻ᵐ (1−R)ᵐ,
//!
//! the sum over k = 0..=m of C(n, k) Rⁿ⁻ᵏ (1−R)ᵏ. Table 1 applies eqs (25)–(26) to the
//! orthogonal arrays and eq (27) to the skewed ones.
//!
//! # Error measures (§6)
//!
//! Each sensor error is e_j = ±1 deg/h (eq 56). E_x1, E_x2, E_x3 are the RSS of the
//! errors carried to each body axis by M (eqs 38–44), E_T their RSS (eqs 45–46), and
//! E_R(n, m) the RMS of E_T over the C(n, m) failure sets with m failed sensors (eqs
//! 47–55). E_S is E_R of the conventional 3S array (eq 57).

/// One row of Table 1.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct ReliabilityEntry {
    /// P1 … P7.
    pub name: &'static str,
    /// Number of sensors of the group of the table (4, 5 or 6).
    pub sensors: usize,
    /// The model column (romanised).
    pub printed_model: &'static str,
    /// The system ids the formula is stated for.
    pub systems: &'static [&'static str],
    /// The formula, a polynomial in `R`, as printed (factored).
    pub polynomial: &'static str,
}

/// Table 1 (§4.3, §4 p5): reliability of each redundant model.
pub const TABLE1: &[ReliabilityEntry] = &[
    ReliabilityEntry {
        name: "P1",
        sensors: 4,
        printed_model: "orthogonal",
        systems: &["O4"],
        polynomial: "R^3*(2-R)",
    },
    ReliabilityEntry {
        name: "P2",
        sensors: 4,
        printed_model: "4S No 1, 2, 3",
        systems: &["4S-1", "4S-2", "4S-3"],
        polynomial: "R^3*(4-3*R)",
    },
    ReliabilityEntry {
        name: "P3",
        sensors: 5,
        printed_model: "orthogonal",
        systems: &["O5"],
        polynomial: "R^3*(2-R)^2",
    },
    ReliabilityEntry {
        name: "P4",
        sensors: 5,
        printed_model: "5S",
        systems: &["5S"],
        polynomial: "R^3*(10-15*R+6*R^2)",
    },
    ReliabilityEntry {
        name: "P5",
        sensors: 6,
        printed_model: "orthogonal No 1",
        systems: &["O6-1"],
        polynomial: "R^3*(2-R)^3",
    },
    ReliabilityEntry {
        name: "P6",
        sensors: 6,
        printed_model: "orthogonal No 2",
        systems: &["O6-2"],
        polynomial: "R^3*(2-R^3)",
    },
    ReliabilityEntry {
        name: "P7",
        sensors: 6,
        printed_model: "6S",
        systems: &["6S"],
        polynomial: "R^3*(20-45*R+36*R^2-10*R^3)",
    },
];

/// A comparison column of Table 1: `greater` ≥ `lesser` (for R in [0, 1], R being a
/// probability by eq 24).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct ReliabilityComparison {
    /// The formula said to be at least as large.
    pub greater: &'static str,
    /// The formula it is compared with.
    pub lesser: &'static str,
}

/// The comparisons printed in Table 1.
pub const TABLE1_COMPARISONS: &[ReliabilityComparison] = &[
    ReliabilityComparison {
        greater: "P2",
        lesser: "P1",
    },
    ReliabilityComparison {
        greater: "P4",
        lesser: "P3",
    },
    ReliabilityComparison {
        greater: "P7",
        lesser: "P5",
    },
    ReliabilityComparison {
        greater: "P7",
        lesser: "P6",
    },
];

/// The "selected model" column of Table 1: for each sensor count, the skewed systems
/// retained for the rest of the paper.
pub const TABLE1_SELECTED: &[(usize, &[&str])] =
    &[(4, &["4S-1", "4S-2", "4S-3"]), (5, &["5S"]), (6, &["6S"])];

/// The number of failures each skewed system is said to survive (§4.3), used with
/// eq (27): 4S any one, 5S any two, 6S any three.
pub const EQ27_TOLERATED: &[(&str, usize, usize)] = &[
    ("4S-1", 4, 1),
    ("4S-2", 4, 1),
    ("4S-3", 4, 1),
    ("5S", 5, 2),
    ("6S", 6, 3),
];

/// Fig. 13 (§4.3): the paper plots the reliability of 3S, 4S, 5S and 6S against the
/// time of use t, with R = e^(−t/t0). The systems plotted, in the paper's order.
pub const FIG13_SYSTEMS: &[&str] = &["3S", "4S", "5S", "6S"];

/// A failure-set count stated in §5 and given by eq (37): C(n, m) = n!/(m!(n−m)!).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct FailureSetCount {
    /// The family (`4S`, `5S`, `6S`).
    pub family: &'static str,
    /// Number of sensors.
    pub n: usize,
    /// Number of failed sensors.
    pub m: usize,
    /// The count the text states.
    pub count: usize,
}

/// The counts stated in §5 just before eq (37).
pub const EQ37_COUNTS: &[FailureSetCount] = &[
    FailureSetCount {
        family: "4S",
        n: 4,
        m: 1,
        count: 4,
    },
    FailureSetCount {
        family: "5S",
        n: 5,
        m: 1,
        count: 5,
    },
    FailureSetCount {
        family: "5S",
        n: 5,
        m: 2,
        count: 10,
    },
    FailureSetCount {
        family: "6S",
        n: 6,
        m: 1,
        count: 6,
    },
    FailureSetCount {
        family: "6S",
        n: 6,
        m: 2,
        count: 15,
    },
    FailureSetCount {
        family: "6S",
        n: 6,
        m: 3,
        count: 20,
    },
];

/// The sensor error of eq (56): |e_j| = 1 deg/h for every sensor.
pub const EQ56_SENSOR_ERROR: &str = "1";

/// Eq (57) (§6 p8): E_S = (e1² + e2² + e3²)^(1/2) = √3, stored as its square E_S² = 3.
pub const EQ57_ES_SQUARED: &str = "3";

/// One of eqs (58)–(62): a closed form of E_R for one system.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct ErFormula {
    /// Equation number.
    pub equation: u32,
    /// The paper's name for it: q(4,1), q(4,2), q(4,3), q(5), q(6).
    pub q_name: &'static str,
    /// System id.
    pub system: &'static str,
    /// n of E_R(n, m).
    pub n: usize,
    /// m of E_R(n, m).
    pub m: usize,
    /// E_R² as printed inside the `{…}^(1/2)` (with any factor outside the bracket
    /// squared and written in front), in `s`, `c` or `u`.
    pub er_squared: &'static str,
    /// The printed formula, LaTeX.
    pub latex: &'static str,
}

/// Eqs (58)–(62) (§6 p8–10). Eq (62) is in u = sin²α (eq 63) with 1/(2√5) outside
/// the bracket, so its square is 1/20 times the bracket.
pub const ER_FORMULAS: &[ErFormula] = &[
    ErFormula {
        equation: 58,
        q_name: "q(4,1)",
        system: "4S-1",
        n: 4,
        m: 1,
        er_squared: "1/2*(3 + 4/s^2 + 1/c^2)",
        latex: r"q(4,1)=E_R(4,1)=\left\{\frac{1}{2}\left(3+\frac{4}{\sin^2\alpha}+\frac{1}{\cos^2\alpha}\right)\right\}^{\frac{1}{2}}",
    },
    ErFormula {
        equation: 59,
        q_name: "q(4,2)",
        system: "4S-2",
        n: 4,
        m: 0,
        er_squared: "(7 + 9*c^2)/(3*s^2*(1 + 3*c^2))",
        latex: r"q(4,2)=E_R(4,0)=\left\{\frac{7+9\cos^2\alpha}{3\sin^2\alpha(1+3\cos^2\alpha)}\right\}^{\frac{1}{2}}",
    },
    ErFormula {
        equation: 60,
        q_name: "q(4,3)",
        system: "4S-3",
        n: 4,
        m: 0,
        er_squared: "(4*c^2 + s^2)/(4*c^2*s^2)",
        latex: r"q(4,3)=E_R(4,0)=\left\{\frac{4\cos^2\alpha+\sin^2\alpha}{4\cos^2\alpha\sin^2\alpha}\right\}^{\frac{1}{2}}",
    },
    ErFormula {
        equation: 61,
        q_name: "q(5)",
        system: "5S",
        n: 5,
        m: 0,
        er_squared: "(4*c^2 + s^2)/(5*c^2*s^2)",
        latex: r"q(5)=E_R(5,0)=\left\{\frac{4\cos^2\alpha+\sin^2\alpha}{5\cos^2\alpha\sin^2\alpha}\right\}^{\frac{1}{2}}",
    },
    ErFormula {
        equation: 62,
        q_name: "q(6)",
        system: "6S",
        n: 6,
        m: 3,
        er_squared: "1/20*(3*(1 + u - u^2)/(u^2*(u - 1)^2) + 24*(1 - 3*u + 3*u^2)/((2*u - 1)^2*(u^2 - u + 1)))",
        latex: r"q(6)=E_R(6,3) = \frac{1}{2\sqrt{5}} \left\{ \frac{3(1+u-u^2)}{u^2(u-1)^2} + \frac{24(1-3u+3u^2)}{(2u-1)^2(u^2-u+1)} \right\}^{\frac{1}{2}}",
    },
];

/// Eq (63): the variable of eq (62).
pub const EQ63_U: &str = "s^2";

/// The E_R on which §6 picks α for each system, and the others the text says the same α
/// also minimises (§6 p8–10, from Figs. 14–18; restated in §7).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Selection {
    /// System id.
    pub system: &'static str,
    /// m of the E_R(n, m) that is minimised.
    pub criterion_m: usize,
    /// The other m whose E_R(n, m) the text says is minimised by the same α (or is
    /// constant in α, for 4S No1 m = 0).
    pub also_minimises: &'static [usize],
}

/// The selection statements of §6.
pub const SELECTIONS: &[Selection] = &[
    Selection {
        system: "4S-1",
        criterion_m: 1,
        also_minimises: &[0],
    },
    Selection {
        system: "4S-2",
        criterion_m: 0,
        also_minimises: &[1],
    },
    Selection {
        system: "4S-3",
        criterion_m: 0,
        also_minimises: &[1],
    },
    Selection {
        system: "5S",
        criterion_m: 0,
        also_minimises: &[1, 2],
    },
    Selection {
        system: "6S",
        criterion_m: 3,
        also_minimises: &[0, 1, 2],
    },
];

/// E_R curves the text and Appendix 1 say are constant in α: (system, m).
pub const CONSTANT_ER: &[(&str, usize)] = &[("4S-1", 0), ("6S", 0), ("6S", 1)];

/// One row of Table 3 (§6 p10): the optimal mounting angle.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct OptimalAngle {
    /// System id.
    pub system: &'static str,
    /// The q minimised (see [`ER_FORMULAS`]).
    pub q_name: &'static str,
    /// sin²α at the optimum, exact.
    pub u: &'static str,
    /// α in degrees, as printed.
    pub alpha_deg: &'static str,
}

/// Table 3.
pub const TABLE3: &[OptimalAngle] = &[
    OptimalAngle {
        system: "4S-1",
        q_name: "q(4,1)",
        u: "2/3",
        alpha_deg: "54.7356",
    },
    OptimalAngle {
        system: "4S-2",
        q_name: "q(4,2)",
        u: "8/9",
        alpha_deg: "70.5288",
    },
    OptimalAngle {
        system: "4S-3",
        q_name: "q(4,3)",
        u: "2/3",
        alpha_deg: "54.7356",
    },
    OptimalAngle {
        system: "5S",
        q_name: "q(5)",
        u: "2/3",
        alpha_deg: "54.7356",
    },
    OptimalAngle {
        system: "6S",
        q_name: "q(6)",
        u: "(5-sqrt(5))/10",
        alpha_deg: "31.7175",
    },
];

/// §6 p10: q(6) has two optima, sin²α = (5 ± √5)/10, which the text says are
/// complementary angles; the smaller α is taken.
pub const TABLE3_6S_BOTH_U: [&str; 2] = ["(5-sqrt(5))/10", "(5+sqrt(5))/10"];

/// §6 p10: at the optimum the axes are normal to the faces of a regular solid.
pub const OPTIMAL_SOLIDS: &[(&str, &str)] = &[
    ("4S-2", "regular tetrahedron"),
    ("4S-3", "regular octahedron"),
    ("6S", "regular dodecahedron"),
];

/// One value of Appendix 1 (p11–12), stored squared.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct App1Value {
    /// Equation number in Appendix 1.
    pub equation: u32,
    /// System id.
    pub system: &'static str,
    /// The quantity: `E_x1`, `E_x2`, `E_x3`, `E_T`, `E_R(4,0)`, `E_R(6,0)`, `E_R(6,1)`.
    pub quantity: &'static str,
    /// The failed sensor, for per-failure values.
    pub failed: Option<&'static str>,
    /// The printed value, LaTeX.
    pub printed: &'static str,
    /// Its square: the printed radical removed and the rest squared, e.g.
    /// √(3+cos²α)/2 → (3 + c²)/4.
    pub squared: &'static str,
}

const fn av(
    equation: u32,
    system: &'static str,
    quantity: &'static str,
    failed: Option<&'static str>,
    printed: &'static str,
    squared: &'static str,
) -> App1Value {
    App1Value {
        equation,
        system,
        quantity,
        failed,
        printed,
        squared,
    }
}

/// Appendix 1, eqs (1)–(5), (9), (10): the values not tied to one axis of eqs (6)–(8).
/// Eq (9) is stated for every failed sensor l = a … f; it is listed once per sensor.
pub const APP1_VALUES: &[App1Value] = &[
    av(
        1,
        "4S-1",
        "E_x1",
        None,
        r"\frac{\sqrt{3 + \cos^2 \alpha}}{2}",
        "(3 + c^2)/4",
    ),
    av(
        1,
        "4S-1",
        "E_x2",
        None,
        r"\frac{\sqrt{3 + \cos^2 \alpha}}{2}",
        "(3 + c^2)/4",
    ),
    av(
        2,
        "4S-1",
        "E_x3",
        None,
        r"\sqrt{\frac{1 + \sin^2 \alpha}{2}}",
        "(1 + s^2)/2",
    ),
    av(3, "4S-1", "E_R(4,0)", None, r"\sqrt{\frac{5}{2}}", "5/2"),
    av(4, "6S", "E_x1", None, r"\frac{\sqrt{2}}{2}", "1/2"),
    av(4, "6S", "E_x2", None, r"\frac{\sqrt{2}}{2}", "1/2"),
    av(4, "6S", "E_x3", None, r"\frac{\sqrt{2}}{2}", "1/2"),
    av(5, "6S", "E_R(6,0)", None, r"\sqrt{\frac{3}{2}}", "3/2"),
    av(9, "6S", "E_T", Some("a"), r"\sqrt{2}", "2"),
    av(9, "6S", "E_T", Some("b"), r"\sqrt{2}", "2"),
    av(9, "6S", "E_T", Some("c"), r"\sqrt{2}", "2"),
    av(9, "6S", "E_T", Some("d"), r"\sqrt{2}", "2"),
    av(9, "6S", "E_T", Some("e"), r"\sqrt{2}", "2"),
    av(9, "6S", "E_T", Some("f"), r"\sqrt{2}", "2"),
    av(10, "6S", "E_R(6,1)", None, r"\sqrt{2}", "2"),
];

/// One per-axis error of 6S after a single failure (Appendix 1, eqs (6)–(8)).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct App1AxisError {
    /// Equation number (6, 7 or 8).
    pub equation: u32,
    /// The failed sensor.
    pub failed: &'static str,
    /// The body axis, 1..=3.
    pub axis: u8,
    /// E_x{axis}(failed)², the square of the printed value.
    pub ex_squared: &'static str,
}

const fn ae(
    equation: u32,
    failed: &'static str,
    axis: u8,
    ex_squared: &'static str,
) -> App1AxisError {
    App1AxisError {
        equation,
        failed,
        axis,
        ex_squared,
    }
}

/// Appendix 1, eqs (6)–(8) for 6S: eq (6) √((1+sin²α)/2), eq (7) √(1/2),
/// eq (8) √((1+cos²α)/2), each for the six (failed sensor, axis) pairs the paper lists.
pub const APP1_6S_SINGLE_FAILURE: &[App1AxisError] = &[
    ae(6, "a", 1, "(1 + s^2)/2"),
    ae(6, "b", 1, "(1 + s^2)/2"),
    ae(6, "c", 2, "(1 + s^2)/2"),
    ae(6, "d", 2, "(1 + s^2)/2"),
    ae(6, "e", 3, "(1 + s^2)/2"),
    ae(6, "f", 3, "(1 + s^2)/2"),
    ae(7, "a", 2, "1/2"),
    ae(7, "b", 2, "1/2"),
    ae(7, "c", 3, "1/2"),
    ae(7, "d", 3, "1/2"),
    ae(7, "e", 1, "1/2"),
    ae(7, "f", 1, "1/2"),
    ae(8, "a", 3, "(1 + c^2)/2"),
    ae(8, "b", 3, "(1 + c^2)/2"),
    ae(8, "c", 1, "(1 + c^2)/2"),
    ae(8, "d", 1, "(1 + c^2)/2"),
    ae(8, "e", 2, "(1 + c^2)/2"),
    ae(8, "f", 2, "(1 + c^2)/2"),
];

/// An accuracy improvement stated in §7 (and the abstract).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Improvement {
    /// Number of sensors of the system.
    pub sensors: usize,
    /// The percentage by which E_R without failures is below E_S, as printed.
    pub percent: &'static str,
}

/// §7 p11: without failures, E_R is smaller than 3S's E_S by these percentages.
pub const IMPROVEMENTS: &[Improvement] = &[
    Improvement {
        sensors: 4,
        percent: "13.4",
    },
    Improvement {
        sensors: 5,
        percent: "22.5",
    },
    Improvement {
        sensors: 6,
        percent: "29.3",
    },
];

/// The claims of the English abstract, in our own words.
pub const ABSTRACT_CLAIMS: &[&str] = &[
    "Redundant, suitably oriented sensor arrays raise both the reliability and the accuracy of a strapdown inertial navigator.",
    "Arrays of four, five and six sensors are analysed for reliability and for accuracy.",
    "With the same number of sensors, a non-orthogonal array is more reliable than an orthogonal one, so only non-orthogonal arrays are analysed for accuracy.",
    "The accuracy criterion is an averaged measure of how much the sensor errors affect the body-axis outputs, and it is minimised for each array.",
    "The optimal orientation found does not change when one or more sensors fail and are removed.",
    "With all sensors working, accuracy improves by 13.4 %, 22.5 % and 29.3 % for the four-, five- and six-sensor arrays relative to the conventional three-sensor array.",
];

/// §7's further statement: at the optimum the three per-axis errors differ, so which
/// body axis is taken as roll, pitch or yaw has to be settled separately (e.g. by
/// trajectory simulation).
pub const CONCLUSION_AXES_DIFFER: &str =
    "At the optimum the per-axis errors E_x1, E_x2, E_x3 are not all equal, so the choice of roll, pitch and yaw axes matters.";

#[cfg(test)]
mod tests {
    use super::*;
    use crate::paper::systems;
    use crate::paper::test_support::{assert_expr, VARS_ALPHA, VARS_R};

    #[test]
    fn table1_is_well_formed() {
        assert_eq!(TABLE1.len(), 7);
        for (i, p) in TABLE1.iter().enumerate() {
            assert_eq!(p.name, format!("P{}", i + 1));
            assert_expr(p.polynomial, VARS_R);
            for s in p.systems {
                assert_eq!(systems::system(s).unwrap().sensors.len(), p.sensors);
            }
        }
        for c in TABLE1_COMPARISONS {
            let g = TABLE1.iter().find(|p| p.name == c.greater).unwrap();
            let l = TABLE1.iter().find(|p| p.name == c.lesser).unwrap();
            assert_eq!(g.sensors, l.sensors);
        }
        for (n, ids) in TABLE1_SELECTED {
            ids.iter()
                .for_each(|s| assert_eq!(systems::system(s).unwrap().sensors.len(), *n));
        }
        for (s, n, m) in EQ27_TOLERATED {
            assert_eq!(systems::system(s).unwrap().sensors.len(), *n);
            assert!(m < n);
        }
    }

    #[test]
    fn error_formulas_are_well_formed() {
        assert_expr(EQ57_ES_SQUARED, &[]);
        assert_expr(EQ56_SENSOR_ERROR, &[]);
        assert_expr(EQ63_U, VARS_ALPHA);
        let eqs: Vec<u32> = ER_FORMULAS.iter().map(|f| f.equation).collect();
        assert_eq!(eqs, [58, 59, 60, 61, 62]);
        for f in ER_FORMULAS {
            assert_expr(f.er_squared, VARS_ALPHA);
            let n = systems::system(f.system).unwrap().sensors.len();
            assert_eq!(n, f.n);
            assert!(f.m <= n - 3);
        }
        for t in TABLE3 {
            assert_expr(t.u, &[]);
            assert_expr(t.alpha_deg, &[]);
            assert!(ER_FORMULAS
                .iter()
                .any(|f| f.q_name == t.q_name && f.system == t.system));
        }
        TABLE3_6S_BOTH_U.iter().for_each(|u| assert_expr(u, &[]));
        for s in SELECTIONS {
            let n = systems::system(s.system).unwrap().sensors.len();
            assert!(s.criterion_m <= n - 3 && s.also_minimises.iter().all(|&m| m <= n - 3));
        }
    }

    #[test]
    fn appendix1_is_well_formed() {
        for v in APP1_VALUES {
            assert_expr(v.squared, VARS_ALPHA);
            assert!(v.printed.contains(r"\sqrt"));
        }
        assert_eq!(APP1_6S_SINGLE_FAILURE.len(), 18);
        // Each (failed sensor, axis) pair appears exactly once.
        for l in ["a", "b", "c", "d", "e", "f"] {
            for axis in 1..=3 {
                let k = APP1_6S_SINGLE_FAILURE
                    .iter()
                    .filter(|e| e.failed == l && e.axis == axis)
                    .count();
                assert_eq!(k, 1, "{l} x{axis}");
            }
        }
        APP1_6S_SINGLE_FAILURE
            .iter()
            .for_each(|e| assert_expr(e.ex_squared, VARS_ALPHA));
    }

    #[test]
    fn counts_and_conclusions() {
        for c in EQ37_COUNTS {
            assert!(c.m < c.n && c.count > 0);
        }
        let sizes: Vec<usize> = IMPROVEMENTS.iter().map(|i| i.sensors).collect();
        assert_eq!(sizes, [4, 5, 6]);
        IMPROVEMENTS
            .iter()
            .for_each(|i| assert_expr(i.percent, &[]));
        assert!(ABSTRACT_CLAIMS.iter().all(|c| !c.is_empty()));
        assert!(!CONCLUSION_AXES_DIFFER.is_empty());
    }
}
