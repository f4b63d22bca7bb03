//! Appendix 2 (p12–13): the basic relations for failure detection.
//!
//! With error-free outputs ω_a, ω_b, … of the sensors and ω_x1, ω_x2, ω_x3 the body
//! rates, (ω_a ω_b …)ᵀ = H (ω_x1 ω_x2 ω_x3)ᵀ. Eliminating the body rates leaves linear
//! relations among the outputs that vanish when no sensor has failed (and are only
//! approximately zero with sensor errors, hence the paper's "≈ 0"). The appendix derives
//! one for 4S No1 (eqs (1)–(3)) and tabulates relations for every skewed system.
//!
//! Each relation is stored twice: as printed (LaTeX) and as its coefficient vector, one
//! expression per sensor in the order a, b, c, …, so that the relation is
//! Σ coefficient_i · ω_i. Transcribed as printed, signs included; whether a relation
//! really vanishes is for the toolkit to decide.

/// Appendix 2, eq (1): the 4S No1 measurement model (ω_a ω_b ω_c ω_d)ᵀ = H (ω_x1 ω_x2
/// ω_x3)ᵀ, rows as printed.
pub const EQ1_MODEL_4S_1: [[&str; 3]; 4] = [
    ["1", "0", "0"],
    ["0", "1", "0"],
    ["0", "0", "1"],
    ["sqrt(2)/2*s", "sqrt(2)/2*s", "c"],
];

/// One parity relation.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct ParityRelation {
    /// System id.
    pub system: &'static str,
    /// Its name in the paper: `v`, or `v1` … `v15`.
    pub name: &'static str,
    /// The relation as printed (without the trailing "≈ 0").
    pub latex: &'static str,
    /// The coefficient of ω_a, ω_b, … in that order.
    pub coefficients: &'static [&'static str],
}

const fn rel(
    system: &'static str,
    name: &'static str,
    latex: &'static str,
    coefficients: &'static [&'static str],
) -> ParityRelation {
    ParityRelation {
        system,
        name,
        latex,
        coefficients,
    }
}

/// Appendix 2, eqs (2)–(3): the relation of 4S No1 obtained by eliminating the body rates
/// from eq (1), (ω_a + ω_b) sin α + √2 (ω_c cos α − ω_d) = 0 (eq 2), used as
/// v ≈ 0 (eq 3). It is also the first row of the appendix table.
pub const EQ3_4S_1: ParityRelation = rel(
    "4S-1",
    "v",
    r"v = (\omega_a + \omega_b) \sin \alpha + \sqrt{2} (\omega_c \cos \alpha - \omega_d)",
    &["s", "s", "sqrt(2)*c", "-sqrt(2)"],
);

/// The appendix table ("basic relations for failure detection of each redundant
/// system"), in the printed order: 4S No1, No2, No3 (one relation each), 5S v1–v5,
/// 6S v1–v15. The 5S relations have the numeric coefficients 2 and √5 + 1 (which is
/// 1/cos 72°); the 4S and 6S ones are in s, c.
pub const RELATIONS: &[ParityRelation] = &[
    EQ3_4S_1,
    rel(
        "4S-2",
        "v",
        r"v = \omega_a + \omega_b + \omega_c + 3\omega_d \cos \alpha",
        &["1", "1", "1", "3*c"],
    ),
    rel(
        "4S-3",
        "v",
        r"v = \omega_a - \omega_b + \omega_c - \omega_d",
        &["1", "-1", "1", "-1"],
    ),
    // 5S
    rel(
        "5S",
        "v1",
        r"v_1 = 2(\omega_a - \omega_d) - (\sqrt{5} + 1)(\omega_b - \omega_c)",
        &["2", "-(sqrt(5)+1)", "sqrt(5)+1", "-2", "0"],
    ),
    rel(
        "5S",
        "v2",
        r"v_2 = 2(\omega_a - \omega_c) + (\sqrt{5} + 1)(\omega_d - \omega_e)",
        &["2", "0", "-2", "sqrt(5)+1", "-(sqrt(5)+1)"],
    ),
    rel(
        "5S",
        "v3",
        r"v_3 = 2(\omega_b - \omega_d) - (\sqrt{5} + 1)(\omega_a - \omega_e)",
        &["-(sqrt(5)+1)", "2", "0", "-2", "sqrt(5)+1"],
    ),
    rel(
        "5S",
        "v4",
        r"v_4 = 2(\omega_c - \omega_e) + (\sqrt{5} + 1)(\omega_a - \omega_b)",
        &["sqrt(5)+1", "-(sqrt(5)+1)", "2", "0", "-2"],
    ),
    rel(
        "5S",
        "v5",
        r"v_5 = 2(\omega_b - \omega_e) - (\sqrt{5} + 1)(\omega_c - \omega_d)",
        &["0", "2", "-(sqrt(5)+1)", "sqrt(5)+1", "-2"],
    ),
    // 6S
    rel(
        "6S",
        "v1",
        r"v_1 = (\omega_a - \omega_b) \cos \alpha - (\omega_c + \omega_d) \sin \alpha",
        &["c", "-c", "-s", "-s", "0", "0"],
    ),
    rel(
        "6S",
        "v2",
        r"v_2 = (\omega_b + \omega_c) \cos \alpha - (\omega_a + \omega_e) \sin \alpha",
        &["-s", "c", "c", "0", "-s", "0"],
    ),
    rel(
        "6S",
        "v3",
        r"v_3 = (\omega_c - \omega_a) \cos \alpha + (\omega_b - \omega_f) \sin \alpha",
        &["-c", "s", "c", "0", "0", "-s"],
    ),
    rel(
        "6S",
        "v4",
        r"v_4 = (\omega_d - \omega_a) \cos \alpha + (\omega_b + \omega_e) \sin \alpha",
        &["-c", "s", "0", "c", "s", "0"],
    ),
    rel(
        "6S",
        "v5",
        r"v_5 = (\omega_b + \omega_d) \cos \alpha - (\omega_a - \omega_f) \sin \alpha",
        &["-s", "c", "0", "c", "0", "s"],
    ),
    rel(
        "6S",
        "v6",
        r"v_6 = (\omega_e - \omega_f) \cos \alpha - (\omega_a + \omega_b) \sin \alpha",
        &["-s", "-s", "0", "0", "c", "-c"],
    ),
    rel(
        "6S",
        "v7",
        r"v_7 = (\omega_d + \omega_e) \cos \alpha - (\omega_a + \omega_c) \sin \alpha",
        &["-s", "0", "-s", "c", "c", "0"],
    ),
    rel(
        "6S",
        "v8",
        r"v_8 = (\omega_f - \omega_c) \cos \alpha + (\omega_a + \omega_d) \sin \alpha",
        &["s", "0", "-c", "s", "0", "c"],
    ),
    rel(
        "6S",
        "v9",
        r"v_9 = (\omega_a + \omega_f) \cos \alpha - (\omega_c + \omega_e) \sin \alpha",
        &["c", "0", "-s", "0", "-s", "c"],
    ),
    rel(
        "6S",
        "v10",
        r"v_{10} = (\omega_e - \omega_a) \cos \alpha + (\omega_d - \omega_f) \sin \alpha",
        &["-c", "0", "0", "s", "c", "-s"],
    ),
    rel(
        "6S",
        "v11",
        r"v_{11} = (\omega_e - \omega_c) \cos \alpha + (\omega_d - \omega_b) \sin \alpha",
        &["0", "-s", "-c", "s", "c", "0"],
    ),
    rel(
        "6S",
        "v12",
        r"v_{12} = (\omega_f + \omega_d) \cos \alpha + (\omega_b - \omega_c) \sin \alpha",
        &["0", "s", "-s", "c", "0", "c"],
    ),
    rel(
        "6S",
        "v13",
        r"v_{13} = (\omega_b - \omega_e) \cos \alpha + (\omega_c + \omega_f) \sin \alpha",
        &["0", "c", "s", "0", "-c", "s"],
    ),
    rel(
        "6S",
        "v14",
        r"v_{14} = (\omega_b + \omega_f) \cos \alpha + (\omega_d - \omega_e) \sin \alpha",
        &["0", "c", "0", "s", "-s", "c"],
    ),
    rel(
        "6S",
        "v15",
        r"v_{15} = (\omega_d - \omega_c) \cos \alpha + (\omega_e + \omega_f) \sin \alpha",
        &["0", "0", "-c", "c", "s", "s"],
    ),
];

/// The relations of one system, in the printed order.
pub fn relations(system: &str) -> impl Iterator<Item = &'static ParityRelation> + '_ {
    RELATIONS.iter().filter(move |r| r.system == system)
}

/// The conditions under which the appendix says a system's relations are valid.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct RelationCondition {
    /// System id.
    pub system: &'static str,
    /// True when the text says α may be anything (not necessarily optimal).
    pub any_alpha: bool,
    /// The sin²α the relations are restricted to, if any.
    pub required_u: Option<&'static str>,
    /// The β (degrees) the relations are restricted to, if any.
    pub required_beta_deg: Option<&'static str>,
}

/// Appendix 2 p12–13: for 4S and 5S α is arbitrary; for 5S β is restricted to 72°
/// (2π/5); for 6S α is restricted to the optimum sin²α = (5 − √5)/10.
pub const RELATION_CONDITIONS: &[RelationCondition] = &[
    RelationCondition {
        system: "4S-1",
        any_alpha: true,
        required_u: None,
        required_beta_deg: None,
    },
    RelationCondition {
        system: "4S-2",
        any_alpha: true,
        required_u: None,
        required_beta_deg: None,
    },
    RelationCondition {
        system: "4S-3",
        any_alpha: true,
        required_u: None,
        required_beta_deg: None,
    },
    RelationCondition {
        system: "5S",
        any_alpha: true,
        required_u: None,
        required_beta_deg: Some("72"),
    },
    RelationCondition {
        system: "6S",
        any_alpha: false,
        required_u: Some("(5-sqrt(5))/10"),
        required_beta_deg: None,
    },
];

/// What the appendix says can be done about the k-th failure.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FdiAbility {
    /// The failure is noticed and the failed sensor identified.
    DetectedAndIsolated,
    /// The failure is noticed, but which sensor failed cannot be told.
    DetectedOnly,
}

/// A failure-detection statement of Appendix 2.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct FdiStatement {
    /// System family id (`4S` covers 4S No1, No2, No3).
    pub system: &'static str,
    /// The systems it applies to.
    pub systems: &'static [&'static str],
    /// The number k of failures present (the k-th failure, earlier ones removed).
    pub failures: usize,
    /// What the paper says about it.
    pub ability: FdiAbility,
}

/// Appendix 2 p12–13: in 4S a failure makes the relation nonzero but the failed sensor
/// cannot be identified; in 5S the first failure is detected and isolated, a second
/// only detected; in 6S the first and second are detected and isolated, a third only
/// detected ("the same as 4S").
pub const FDI_STATEMENTS: &[FdiStatement] = &[
    FdiStatement {
        system: "4S",
        systems: &["4S-1", "4S-2", "4S-3"],
        failures: 1,
        ability: FdiAbility::DetectedOnly,
    },
    FdiStatement {
        system: "5S",
        systems: &["5S"],
        failures: 1,
        ability: FdiAbility::DetectedAndIsolated,
    },
    FdiStatement {
        system: "5S",
        systems: &["5S"],
        failures: 2,
        ability: FdiAbility::DetectedOnly,
    },
    FdiStatement {
        system: "6S",
        systems: &["6S"],
        failures: 1,
        ability: FdiAbility::DetectedAndIsolated,
    },
    FdiStatement {
        system: "6S",
        systems: &["6S"],
        failures: 2,
        ability: FdiAbility::DetectedAndIsolated,
    },
    FdiStatement {
        system: "6S",
        systems: &["6S"],
        failures: 3,
        ability: FdiAbility::DetectedOnly,
    },
];

/// The paper's example of isolation: the failed sensor and the relations it moves.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct MovedRelations {
    /// System id.
    pub system: &'static str,
    /// The failed sensor.
    pub failed: &'static str,
    /// The relations whose value departs from zero, as the paper lists them.
    pub moves: &'static [&'static str],
}

/// Appendix 2 p13: in 5S a failure of sensor a moves exactly the four relations that
/// contain ω_a, v1, v2, v3, v4, which identifies a.
pub const EXAMPLE_5S_A: MovedRelations = MovedRelations {
    system: "5S",
    failed: "a",
    moves: &["v1", "v2", "v3", "v4"],
};

#[cfg(test)]
mod tests {
    use super::*;
    use crate::paper::systems;
    use crate::paper::test_support::{assert_expr, VARS_ALPHA};

    #[test]
    fn relation_counts_and_names() {
        let counts = [("4S-1", 1), ("4S-2", 1), ("4S-3", 1), ("5S", 5), ("6S", 15)];
        for (sys, k) in counts {
            let names: Vec<&str> = relations(sys).map(|r| r.name).collect();
            assert_eq!(names.len(), k, "{sys}");
            if k == 1 {
                assert_eq!(names, ["v"]);
            } else {
                for (i, n) in names.iter().enumerate() {
                    assert_eq!(*n, format!("v{}", i + 1));
                }
            }
        }
        assert_eq!(RELATIONS.len(), 23);
    }

    #[test]
    fn coefficient_vectors_match_the_systems() {
        for r in RELATIONS {
            let n = systems::system(r.system).unwrap().sensors.len();
            assert_eq!(r.coefficients.len(), n, "{} {}", r.system, r.name);
            r.coefficients
                .iter()
                .for_each(|e| assert_expr(e, VARS_ALPHA));
            assert!(r.coefficients.iter().any(|e| *e != "0"));
            assert!(r.latex.starts_with('v'));
        }
        EQ1_MODEL_4S_1
            .iter()
            .flatten()
            .for_each(|e| assert_expr(e, VARS_ALPHA));
    }

    #[test]
    fn every_sensor_in_the_latex_has_a_coefficient() {
        // A cross-check of the transcription: ω_x appears in the printed relation
        // exactly when its coefficient is nonzero.
        let names = ["a", "b", "c", "d", "e", "f"];
        for r in RELATIONS {
            for (i, coeff) in r.coefficients.iter().enumerate() {
                let printed = r.latex.contains(&format!(r"\omega_{}", names[i]));
                assert_eq!(
                    printed,
                    *coeff != "0",
                    "{} {} sensor {}",
                    r.system,
                    r.name,
                    names[i]
                );
            }
        }
    }

    #[test]
    fn statements_are_well_formed() {
        assert_eq!(RELATION_CONDITIONS.len(), 5);
        for c in RELATION_CONDITIONS {
            assert!(systems::system(c.system).is_some());
            assert_eq!(c.any_alpha, c.required_u.is_none());
            if let Some(u) = c.required_u {
                assert_expr(u, &[]);
            }
        }
        for f in FDI_STATEMENTS {
            for s in f.systems {
                assert!(f.failures <= systems::system(s).unwrap().sensors.len() - 3);
            }
        }
        assert!(EXAMPLE_5S_A
            .moves
            .iter()
            .all(|m| relations("5S").any(|r| r.name == *m)));
    }
}
