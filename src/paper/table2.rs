//! Table 2 (§5 "transformation matrices", p7; §5 starts p6 in the table of contents):
//! the elements H_ij of the matrix H of eq (28), (i_a i_b i_c …)ᵀ = H (i_x1 i_x2 i_x3)ᵀ,
//! one column of the table per skewed system.
//!
//! Row i of H is the axis of the i-th sensor (a, b, c, …) in body coordinates, so
//! H_i1, H_i2, H_i3 are its x1, x2, x3 components. The paper says the table follows
//! from eqs (1)–(22); whether it does is for the toolkit to decide, so the entries here
//! are as printed, not as derived. Blank cells are absent: 4S columns have four rows,
//! 5S five, 6S six. The 5S column carries the table's note β = 72° (see
//! [`crate::paper::systems::BETA_72`]).
//!
//! From H the paper forms M = (HᵀH)⁻¹Hᵀ (eqs (29)–(30)) and, for a failure set, the
//! same with the failed sensors' rows deleted (eqs (31)–(36)).

/// One column of Table 2.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Table2Column {
    /// System id (`4S-1`, …, `6S`).
    pub system: &'static str,
    /// The column heading (romanised).
    pub heading: &'static str,
    /// Rows H_i1, H_i2, H_i3 for i = 1, 2, …, as printed.
    pub rows: &'static [[&'static str; 3]],
    /// A footnote printed in the column, if any.
    pub note: Option<&'static str>,
}

/// 4S No1: a, b, c on x1, x2, x3; d as eqs (1)–(2).
pub const TABLE2_4S_1: Table2Column = Table2Column {
    system: "4S-1",
    heading: "4S No 1",
    rows: &[
        ["1", "0", "0"],
        ["0", "1", "0"],
        ["0", "0", "1"],
        ["sqrt(2)/2*s", "sqrt(2)/2*s", "c"],
    ],
    note: None,
};

/// 4S No2.
pub const TABLE2_4S_2: Table2Column = Table2Column {
    system: "4S-2",
    heading: "4S No 2",
    rows: &[
        ["-s", "0", "c"],
        ["1/2*s", "-sqrt(3)/2*s", "c"],
        ["1/2*s", "sqrt(3)/2*s", "c"],
        ["0", "0", "-1"],
    ],
    note: None,
};

/// 4S No3.
pub const TABLE2_4S_3: Table2Column = Table2Column {
    system: "4S-3",
    heading: "4S No 3",
    rows: &[
        ["sqrt(2)/2*s", "sqrt(2)/2*s", "c"],
        ["-sqrt(2)/2*s", "sqrt(2)/2*s", "c"],
        ["-sqrt(2)/2*s", "-sqrt(2)/2*s", "c"],
        ["sqrt(2)/2*s", "-sqrt(2)/2*s", "c"],
    ],
    note: None,
};

/// 5S, in cb, sb = cos β, sin β and ch, sh = cos(β/2), sin(β/2); note: β = 72°.
pub const TABLE2_5S: Table2Column = Table2Column {
    system: "5S",
    heading: "5S",
    rows: &[
        ["s", "0", "c"],
        ["s*cb", "s*sb", "c"],
        ["-s*ch", "s*sh", "c"],
        ["-s*ch", "-s*sh", "c"],
        ["s*cb", "-s*sb", "c"],
    ],
    note: Some("beta = 72 deg"),
};

/// 6S.
pub const TABLE2_6S: Table2Column = Table2Column {
    system: "6S",
    heading: "6S",
    rows: &[
        ["s", "0", "c"],
        ["-s", "0", "c"],
        ["c", "s", "0"],
        ["c", "-s", "0"],
        ["0", "c", "s"],
        ["0", "c", "-s"],
    ],
    note: None,
};

/// Table 2, column by column, in the printed order.
pub const TABLE2: &[Table2Column] = &[TABLE2_4S_1, TABLE2_4S_2, TABLE2_4S_3, TABLE2_5S, TABLE2_6S];

/// The column of a system, if Table 2 has one.
pub fn column(system: &str) -> Option<&'static Table2Column> {
    TABLE2.iter().find(|c| c.system == system)
}

/// Eqs (31), (33)–(36) (§5 p6–8): the examples of reduced matrices, as the row numbers
/// of H (1-based) that the paper keeps for a failure set. Transcribed as printed.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct ReducedExample {
    /// Equation number.
    pub equation: u32,
    /// The system family the paper is discussing.
    pub system: &'static str,
    /// The failed sensors.
    pub failed: &'static [&'static str],
    /// The rows of H printed in the reduced matrix.
    pub printed_rows: &'static [usize],
}

/// The reduced-matrix examples of §5. Eq (33) is printed in the 5S paragraph for the
/// failure of a and c, with rows 2, 4 and 6 (5S has only five rows).
pub const REDUCED_EXAMPLES: &[ReducedExample] = &[
    ReducedExample {
        equation: 31,
        system: "4S",
        failed: &["a"],
        printed_rows: &[2, 3, 4],
    },
    ReducedExample {
        equation: 33,
        system: "5S",
        failed: &["a", "c"],
        printed_rows: &[2, 4, 6],
    },
    ReducedExample {
        equation: 34,
        system: "6S",
        failed: &["a"],
        printed_rows: &[2, 3, 4, 5, 6],
    },
    ReducedExample {
        equation: 35,
        system: "6S",
        failed: &["a", "b"],
        printed_rows: &[3, 4, 5, 6],
    },
    ReducedExample {
        equation: 36,
        system: "6S",
        failed: &["a", "b", "c"],
        printed_rows: &[4, 5, 6],
    },
];

#[cfg(test)]
mod tests {
    use super::*;
    use crate::paper::systems;
    use crate::paper::test_support::{assert_expr, VARS_5S, VARS_ALPHA};

    #[test]
    fn shape() {
        let expected = [("4S-1", 4), ("4S-2", 4), ("4S-3", 4), ("5S", 5), ("6S", 6)];
        assert_eq!(TABLE2.len(), expected.len());
        for (col, (id, n)) in TABLE2.iter().zip(expected) {
            assert_eq!(col.system, id);
            assert_eq!(col.rows.len(), n, "{id}");
            assert_eq!(systems::system(id).unwrap().sensors.len(), n);
            assert!(column(id).is_some());
        }
    }

    #[test]
    fn entries_are_expressions() {
        for col in TABLE2 {
            let vars = if col.system == "5S" {
                VARS_5S
            } else {
                VARS_ALPHA
            };
            for row in col.rows {
                assert_eq!(row.len(), 3);
                row.iter().for_each(|e| assert_expr(e, vars));
            }
        }
    }

    #[test]
    fn reduced_examples_name_real_sensors() {
        for r in REDUCED_EXAMPLES {
            let n = match r.system {
                "4S" => 4,
                "5S" => 5,
                _ => 6,
            };
            assert!(r.failed.len() + r.printed_rows.len() == n);
            assert!(r.printed_rows.iter().all(|&i| i >= 1));
        }
    }
}
