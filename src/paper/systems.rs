//! The ten sensor systems of §3 ("modelling of the redundant sensor systems",
//! §3 p2 in the table of contents), transcribed as data.
//!
//! Two families:
//!
//! * the **skewed** (non-orthogonal) arrays `4S-1`, `4S-2`, `4S-3`, `5S`, `6S`, whose
//!   axes the paper fixes by the dot-product equations (1)–(22) in terms of the
//!   mounting angle α (and, for 5S, the constant β = 72°);
//! * the **orthogonal** arrays `3S`, `O4`, `O5`, `O6-1`, `O6-2`, whose sensors all lie
//!   on the body axes x1, x2, x3 and which the paper describes only in words and in
//!   Figs. 1, 2, 6, 8, 9.
//!
//! A defining equation is recorded as [`DotComponent`]s: the entry
//! `(equation, sensor, axis, expr)` says i_sensor · i_x{axis} = expr. Only the
//! components the equations actually give are listed; the rest (for instance the x2
//! component of sensor a in 4S No2 or in 5S) are left for the toolkit to derive from
//! unit length. Expressions use the project's syntax with `s` = sin α, `c` = cos α and,
//! for 5S, `cb`, `sb` = cos β, sin β and `ch`, `sh` = cos(β/2), sin(β/2).
//!
//! These are transcriptions, not results: whether Table 2 agrees with them, or whether
//! the pairwise constraints (8) and (12) hold, is for the toolkit to decide.

/// Whether a system's axes are skewed (given by the §3 equations) or orthogonal.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Family {
    /// Non-orthogonal: axes on cones/planes at the mounting angle α.
    Skewed,
    /// All sensors on the body axes x1, x2, x3.
    Orthogonal,
}

/// Which failure sets a system survives, as the paper describes it, in a form a
/// program can test a failure set against.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FailureTolerance {
    /// Any set of at most this many failed sensors is tolerated (the skewed arrays,
    /// §3.2.2–§3.4.3 and §4.3).
    AnyUpTo(usize),
    /// The sensors are grouped by the body axis they share; the system survives as
    /// long as every group keeps at least one working sensor (3S, O4, O5, O6-1).
    /// Groups are listed in axis order x1, x2, x3.
    SharedAxes(&'static [&'static [&'static str]]),
    /// The sensors form complete units (conventional IMUs); the system survives as
    /// long as at least one unit has no failed sensor (O6-2, §3.4.2).
    WholeUnits(&'static [&'static [&'static str]]),
}

/// One of the paper's ten systems.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct SystemInfo {
    /// The project's name for it (`claims.md`): `3S`, `4S-1`, …, `O6-2`.
    pub id: &'static str,
    /// The name used in the paper (romanised).
    pub paper_name: &'static str,
    /// Sensor names in the paper's order.
    pub sensors: &'static [&'static str],
    /// The subsection of §3 that defines it, with the page of §3 in the table of contents.
    pub section: &'static str,
    /// The figure that shows it.
    pub figure: u32,
    /// Skewed or orthogonal.
    pub family: Family,
    /// The failures the paper says it tolerates, machine-readable.
    pub tolerance: FailureTolerance,
    /// The paper's description of the tolerated failures, in our own words.
    pub tolerance_text: &'static str,
}

/// The ten systems, in the order of §3.
pub const SYSTEMS: &[SystemInfo] = &[
    SystemInfo {
        id: "3S",
        paper_name: "three-sensor system (3S)",
        sensors: &["a", "b", "c"],
        section: "§3.1 (§3 p2)",
        figure: 1,
        family: Family::Orthogonal,
        tolerance: FailureTolerance::SharedAxes(&[&["a"], &["b"], &["c"]]),
        tolerance_text: "The conventional IMU: one sensor on each body axis; any single \
                         failure makes the system unusable (§1).",
    },
    SystemInfo {
        id: "O4",
        paper_name: "orthogonal four-sensor system",
        sensors: &["a", "b", "c", "d"],
        section: "§3.2.1 (§3 p2)",
        figure: 2,
        family: Family::Orthogonal,
        tolerance: FailureTolerance::SharedAxes(&[&["a", "b"], &["c"], &["d"]]),
        tolerance_text: "Two sensors share one body axis and the other two axes carry one \
                         sensor each; one of the doubled pair may fail and the other stands in for it.",
    },
    SystemInfo {
        id: "4S-1",
        paper_name: "non-orthogonal four-sensor system No1 (4S No1)",
        sensors: &["a", "b", "c", "d"],
        section: "§3.2.2 (§3 p2)",
        figure: 3,
        family: Family::Skewed,
        tolerance: FailureTolerance::AnyUpTo(1),
        tolerance_text: "Any one sensor may fail: the other three still resolve all three \
                         body axes.",
    },
    SystemInfo {
        id: "4S-2",
        paper_name: "non-orthogonal four-sensor system No2 (4S No2)",
        sensors: &["a", "b", "c", "d"],
        section: "§3.2.3 (§3 p2)",
        figure: 4,
        family: Family::Skewed,
        tolerance: FailureTolerance::AnyUpTo(1),
        tolerance_text: "Like 4S No1, any single failure is tolerated.",
    },
    SystemInfo {
        id: "4S-3",
        paper_name: "non-orthogonal four-sensor system No3 (4S No3)",
        sensors: &["a", "b", "c", "d"],
        section: "§3.2.4 (§3 p2)",
        figure: 5,
        family: Family::Skewed,
        tolerance: FailureTolerance::AnyUpTo(1),
        tolerance_text: "Any single failure is tolerated (stated for all 4S systems in §4.3).",
    },
    SystemInfo {
        id: "O5",
        paper_name: "orthogonal five-sensor system",
        sensors: &["a", "b", "c", "d", "e"],
        section: "§3.3.1 (§3 p2)",
        figure: 6,
        family: Family::Orthogonal,
        tolerance: FailureTolerance::SharedAxes(&[&["a", "b"], &["c", "d"], &["e"]]),
        tolerance_text: "Two body axes carry two sensors each; one failure on each doubled \
                         axis is allowed, but losing the single sensor of the third axis ends the system.",
    },
    SystemInfo {
        id: "5S",
        paper_name: "non-orthogonal five-sensor system (5S)",
        sensors: &["a", "b", "c", "d", "e"],
        section: "§3.3.2 (§3 p2)",
        figure: 7,
        family: Family::Skewed,
        tolerance: FailureTolerance::AnyUpTo(2),
        tolerance_text: "Five sensors on one cone about x3; any two may fail (§4.3).",
    },
    SystemInfo {
        id: "O6-1",
        paper_name: "orthogonal six-sensor system No1",
        sensors: &["a", "b", "c", "d", "e", "f"],
        section: "§3.4.1 (§3 p2)",
        figure: 8,
        family: Family::Orthogonal,
        tolerance: FailureTolerance::SharedAxes(&[&["a", "b"], &["c", "d"], &["e", "f"]]),
        tolerance_text: "Every body axis carries two sensors; one failure per axis is allowed.",
    },
    SystemInfo {
        id: "O6-2",
        paper_name: "orthogonal six-sensor system No2",
        sensors: &["a", "b", "c", "d", "e", "f"],
        section: "§3.4.2 (§3 p2)",
        figure: 9,
        family: Family::Orthogonal,
        tolerance: FailureTolerance::WholeUnits(&[&["a", "b", "c"], &["d", "e", "f"]]),
        tolerance_text: "Two complete conventional IMUs: failures confined to one IMU (even \
                         all three of its sensors) are harmless, but failures in both IMUs \
                         make the system unusable.",
    },
    SystemInfo {
        id: "6S",
        paper_name: "non-orthogonal six-sensor system (6S)",
        sensors: &["a", "b", "c", "d", "e", "f"],
        section: "§3.4.3 (§3 p2)",
        figure: 10,
        family: Family::Skewed,
        tolerance: FailureTolerance::AnyUpTo(3),
        tolerance_text: "Two sensors in each coordinate plane; any three may fail.",
    },
];

/// Looks a system up by its id.
pub fn system(id: &str) -> Option<&'static SystemInfo> {
    SYSTEMS.iter().find(|s| s.id == id)
}

/// One component given by a defining equation: i_sensor · i_x{axis} = expr.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct DotComponent {
    /// The equation number in §3.
    pub equation: u32,
    /// The sensor (`a`..`f`).
    pub sensor: &'static str,
    /// The body axis, 1..=3.
    pub axis: u8,
    /// The value of the dot product, as printed.
    pub expr: &'static str,
}

const fn dc(equation: u32, sensor: &'static str, axis: u8, expr: &'static str) -> DotComponent {
    DotComponent {
        equation,
        sensor,
        axis,
        expr,
    }
}

/// An axis stated in the prose rather than by a numbered equation.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct StatedAxis {
    /// The sensor.
    pub sensor: &'static str,
    /// Its unit vector (x1, x2, x3 components).
    pub axis: [&'static str; 3],
}

/// A pairwise constraint: the paper says the dot products of all these sensor pairs
/// are equal.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct EqualDots {
    /// Its equation number.
    pub equation: u32,
    /// The pairs (i, j) whose i_i · i_j the paper equates.
    pub pairs: &'static [(&'static str, &'static str)],
}

/// The definition of a skewed system by §3's equations.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct SkewedDefinition {
    /// System id.
    pub system: &'static str,
    /// The numbered equations that give its axes, component by component.
    pub equations: &'static [DotComponent],
    /// Axes stated only in words (4S No1: "a, b, c on the three orthogonal axes";
    /// following Table 2 and `claims.md`, a → x1, b → x2, c → x3).
    pub prose_axes: &'static [StatedAxis],
    /// The pairwise equal-dot-product constraint, where the paper states one.
    pub equal_dots: Option<EqualDots>,
}

/// Eqs (1)–(2), §3.2.2: 4S No1, sensor d at angle α from x3, its projection on the
/// x1–x2 plane along the diagonal.
pub const DEF_4S_1: SkewedDefinition = SkewedDefinition {
    system: "4S-1",
    equations: &[
        dc(1, "d", 3, "c"),
        dc(2, "d", 1, "sqrt(2)/2*s"),
        dc(2, "d", 2, "sqrt(2)/2*s"),
    ],
    prose_axes: &[
        StatedAxis {
            sensor: "a",
            axis: ["1", "0", "0"],
        },
        StatedAxis {
            sensor: "b",
            axis: ["0", "1", "0"],
        },
        StatedAxis {
            sensor: "c",
            axis: ["0", "0", "1"],
        },
    ],
    equal_dots: None,
};

/// Eqs (3)–(7), §3.2.3: 4S No2, a, b, c on a cone of half-angle α about x3, d along −x3.
/// Eq (4) is the vector equation i_d = −i_x3, hence three entries.
pub const DEF_4S_2: SkewedDefinition = SkewedDefinition {
    system: "4S-2",
    equations: &[
        dc(3, "a", 3, "c"),
        dc(3, "b", 3, "c"),
        dc(3, "c", 3, "c"),
        dc(4, "d", 1, "0"),
        dc(4, "d", 2, "0"),
        dc(4, "d", 3, "-1"),
        dc(5, "a", 1, "-s"),
        dc(6, "b", 1, "1/2*s"),
        dc(6, "c", 1, "1/2*s"),
        dc(7, "b", 2, "-sqrt(3)/2*s"),
        dc(7, "c", 2, "sqrt(3)/2*s"),
    ],
    prose_axes: &[],
    equal_dots: None,
};

/// Eqs (8)–(11), §3.2.4: 4S No3, four sensors on a cone about x3, in pairs symmetric
/// about x3, with the neighbour constraint (8).
pub const DEF_4S_3: SkewedDefinition = SkewedDefinition {
    system: "4S-3",
    equations: &[
        dc(9, "a", 3, "c"),
        dc(9, "b", 3, "c"),
        dc(9, "c", 3, "c"),
        dc(9, "d", 3, "c"),
        dc(10, "a", 1, "sqrt(2)/2*s"),
        dc(10, "a", 2, "sqrt(2)/2*s"),
        dc(10, "b", 2, "sqrt(2)/2*s"),
        dc(10, "d", 1, "sqrt(2)/2*s"),
        dc(11, "b", 1, "-sqrt(2)/2*s"),
        dc(11, "c", 1, "-sqrt(2)/2*s"),
        dc(11, "c", 2, "-sqrt(2)/2*s"),
        dc(11, "d", 2, "-sqrt(2)/2*s"),
    ],
    prose_axes: &[],
    equal_dots: Some(EqualDots {
        equation: 8,
        pairs: &[("a", "b"), ("b", "c"), ("c", "d"), ("d", "a")],
    }),
};

/// Eqs (12)–(19), §3.3.2: 5S, five sensors along generators of a cone about x3, with
/// the neighbour constraint (12) and β = 72° (eq 19, see [`BETA_72`]).
pub const DEF_5S: SkewedDefinition = SkewedDefinition {
    system: "5S",
    equations: &[
        dc(13, "a", 3, "c"),
        dc(13, "b", 3, "c"),
        dc(13, "c", 3, "c"),
        dc(13, "d", 3, "c"),
        dc(13, "e", 3, "c"),
        dc(14, "a", 1, "s"),
        dc(15, "b", 1, "s*cb"),
        dc(15, "e", 1, "s*cb"),
        dc(16, "b", 2, "s*sb"),
        dc(16, "e", 2, "-s*sb"),
        dc(17, "c", 1, "-s*ch"),
        dc(17, "d", 1, "-s*ch"),
        dc(18, "c", 2, "s*sh"),
        dc(18, "d", 2, "-s*sh"),
    ],
    prose_axes: &[],
    equal_dots: Some(EqualDots {
        equation: 12,
        pairs: &[("a", "b"), ("b", "c"), ("c", "d"), ("d", "e"), ("e", "a")],
    }),
};

/// Eqs (20)–(22), §3.4.3: 6S, two sensors in each coordinate plane (a, b in x1Ox3 at α
/// from x3; c, d in x1Ox2 at α from x1; e, f in x2Ox3 at α from x2).
pub const DEF_6S: SkewedDefinition = SkewedDefinition {
    system: "6S",
    equations: &[
        dc(20, "a", 3, "c"),
        dc(20, "b", 3, "c"),
        dc(20, "c", 1, "c"),
        dc(20, "d", 1, "c"),
        dc(20, "e", 2, "c"),
        dc(20, "f", 2, "c"),
        dc(21, "a", 1, "s"),
        dc(21, "c", 2, "s"),
        dc(21, "e", 3, "s"),
        dc(22, "b", 1, "-s"),
        dc(22, "d", 2, "-s"),
        dc(22, "f", 3, "-s"),
    ],
    prose_axes: &[],
    equal_dots: None,
};

/// The five skewed definitions, in the order of §3.
pub const SKEWED: &[SkewedDefinition] = &[DEF_4S_1, DEF_4S_2, DEF_4S_3, DEF_5S, DEF_6S];

/// Exact values of the 5S constants at β = 72° (eq 19: β = 2π/5 rad).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct BetaValues {
    /// β in degrees, as printed.
    pub degrees: &'static str,
    /// β as a multiple of π, as printed (2π/5).
    pub over_pi: &'static str,
    /// cos β = cos 72°.
    pub cb: &'static str,
    /// sin β = sin 72°.
    pub sb: &'static str,
    /// cos(β/2) = cos 36°.
    pub ch: &'static str,
    /// sin(β/2) = sin 36°.
    pub sh: &'static str,
}

/// β = 72° of eq (19) (§3.3.2, §3 p2; also the note under Table 2 and §2's list of
/// symbols), with the exact trigonometric values the 5S expressions need.
pub const BETA_72: BetaValues = BetaValues {
    degrees: "72",
    over_pi: "2/5",
    cb: "(sqrt(5)-1)/4",
    sb: "sqrt((5+sqrt(5))/8)",
    ch: "(1+sqrt(5))/4",
    sh: "sqrt((5-sqrt(5))/8)",
};

/// The axes of an orthogonal system (Figs. 1, 2, 6, 8, 9). The paper does not name
/// which body axis is doubled; we put the doubled sensors first (x1, then x2), in the
/// sensor order of [`SYSTEMS`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct OrthogonalAxes {
    /// System id.
    pub system: &'static str,
    /// Sensor and unit vector.
    pub axes: &'static [StatedAxis],
}

const X1: [&str; 3] = ["1", "0", "0"];
const X2: [&str; 3] = ["0", "1", "0"];
const X3: [&str; 3] = ["0", "0", "1"];

const fn sa(sensor: &'static str, axis: [&'static str; 3]) -> StatedAxis {
    StatedAxis { sensor, axis }
}

/// The five orthogonal systems: 3S (§3.1), O4 (§3.2.1), O5 (§3.3.1), O6-1 (§3.4.1),
/// O6-2 (§3.4.2; a, b, c form the first IMU and d, e, f the second).
pub const ORTHOGONAL: &[OrthogonalAxes] = &[
    OrthogonalAxes {
        system: "3S",
        axes: &[sa("a", X1), sa("b", X2), sa("c", X3)],
    },
    OrthogonalAxes {
        system: "O4",
        axes: &[sa("a", X1), sa("b", X1), sa("c", X2), sa("d", X3)],
    },
    OrthogonalAxes {
        system: "O5",
        axes: &[
            sa("a", X1),
            sa("b", X1),
            sa("c", X2),
            sa("d", X2),
            sa("e", X3),
        ],
    },
    OrthogonalAxes {
        system: "O6-1",
        axes: &[
            sa("a", X1),
            sa("b", X1),
            sa("c", X2),
            sa("d", X2),
            sa("e", X3),
            sa("f", X3),
        ],
    },
    OrthogonalAxes {
        system: "O6-2",
        axes: &[
            sa("a", X1),
            sa("b", X2),
            sa("c", X3),
            sa("d", X1),
            sa("e", X2),
            sa("f", X3),
        ],
    },
];

/// Where the paper states one component of an axis.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Source {
    /// A numbered defining equation of §3.
    Equation(u32),
    /// The prose of the system's subsection (4S No1's a, b, c).
    Prose,
    /// The system's figure (the orthogonal systems).
    Figure,
}

/// One component the paper states: i_sensor · i_x{axis + 1} = `expr`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct StatedComponent {
    /// The sensor.
    pub sensor: &'static str,
    /// The body axis, 0-based (x1 → 0).
    pub axis: usize,
    /// The value as printed.
    pub expr: &'static str,
    /// Where it is stated.
    pub source: Source,
}

/// Every component the paper states for system `id` (prose or figure axes
/// first, then the numbered equations in order); `None` for an unknown id.
/// The one walk over [`SKEWED`] and [`ORTHOGONAL`] that both the build of H
/// and the checker's roots use.
pub fn stated_components(id: &str) -> Option<Vec<StatedComponent>> {
    let whole = |axes: &'static [StatedAxis], source: Source| {
        axes.iter().flat_map(move |a| {
            a.axis
                .iter()
                .enumerate()
                .map(move |(axis, expr)| StatedComponent {
                    sensor: a.sensor,
                    axis,
                    expr,
                    source,
                })
        })
    };
    if let Some(def) = SKEWED.iter().find(|d| d.system == id) {
        let mut out: Vec<StatedComponent> = whole(def.prose_axes, Source::Prose).collect();
        out.extend(def.equations.iter().map(|d| StatedComponent {
            sensor: d.sensor,
            axis: d.axis as usize - 1,
            expr: d.expr,
            source: Source::Equation(d.equation),
        }));
        return Some(out);
    }
    let orth = ORTHOGONAL.iter().find(|o| o.system == id)?;
    Some(whole(orth.axes, Source::Figure).collect())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::paper::test_support::{assert_expr, VARS_5S, VARS_ALPHA};

    #[test]
    fn ten_systems_with_unique_ids() {
        assert_eq!(SYSTEMS.len(), 10);
        for (i, s) in SYSTEMS.iter().enumerate() {
            assert!(SYSTEMS[..i].iter().all(|t| t.id != s.id), "{}", s.id);
            let expected = ["a", "b", "c", "d", "e", "f"];
            assert_eq!(s.sensors, &expected[..s.sensors.len()], "{}", s.id);
            assert!(system(s.id).is_some());
        }
    }

    #[test]
    fn tolerance_groups_cover_the_sensors() {
        for s in SYSTEMS {
            match s.tolerance {
                FailureTolerance::AnyUpTo(k) => {
                    assert_eq!(s.family, Family::Skewed);
                    assert_eq!(k, s.sensors.len() - 3, "{}", s.id);
                }
                FailureTolerance::SharedAxes(g) | FailureTolerance::WholeUnits(g) => {
                    assert_eq!(s.family, Family::Orthogonal);
                    let mut all: Vec<&str> = g.iter().flat_map(|x| x.iter().copied()).collect();
                    all.sort_unstable();
                    assert_eq!(all, s.sensors, "{}", s.id);
                }
            }
        }
    }

    #[test]
    fn definitions_are_well_formed() {
        assert_eq!(SKEWED.len(), 5);
        for d in SKEWED {
            let sys = system(d.system).unwrap();
            assert_eq!(sys.family, Family::Skewed);
            let vars = if d.system == "5S" {
                VARS_5S
            } else {
                VARS_ALPHA
            };
            for e in d.equations {
                assert!((1..=22).contains(&e.equation), "{:?}", e);
                assert!((1..=3).contains(&e.axis), "{:?}", e);
                assert!(sys.sensors.contains(&e.sensor), "{:?}", e);
                assert_expr(e.expr, vars);
            }
            // No component listed twice.
            for (i, e) in d.equations.iter().enumerate() {
                assert!(d.equations[..i]
                    .iter()
                    .all(|f| (f.sensor, f.axis) != (e.sensor, e.axis)));
            }
            for p in d.prose_axes {
                assert!(sys.sensors.contains(&p.sensor));
                p.axis.iter().for_each(|x| assert_expr(x, &[]));
            }
            if let Some(eq) = d.equal_dots {
                for (i, j) in eq.pairs {
                    assert!(sys.sensors.contains(i) && sys.sensors.contains(j));
                }
            }
        }
    }

    #[test]
    fn shared_axis_groups_agree_with_the_axes() {
        for o in ORTHOGONAL {
            let axis_of = |n: &str| o.axes.iter().find(|a| a.sensor == n).unwrap().axis;
            match system(o.system).unwrap().tolerance {
                FailureTolerance::SharedAxes(groups) => {
                    for (k, g) in groups.iter().enumerate() {
                        for n in *g {
                            assert_eq!(axis_of(n), [X1, X2, X3][k], "{} {n}", o.system);
                        }
                    }
                }
                FailureTolerance::WholeUnits(units) => {
                    for u in units {
                        let axes: Vec<_> = u.iter().map(|n| axis_of(n)).collect();
                        assert_eq!(axes, [X1, X2, X3], "{}", o.system);
                    }
                }
                FailureTolerance::AnyUpTo(_) => panic!("{} is orthogonal", o.system),
            }
        }
    }

    #[test]
    fn beta_and_orthogonal_axes_are_expressions() {
        for e in [
            BETA_72.degrees,
            BETA_72.over_pi,
            BETA_72.cb,
            BETA_72.sb,
            BETA_72.ch,
            BETA_72.sh,
        ] {
            assert_expr(e, &[]);
        }
        assert_eq!(ORTHOGONAL.len(), 5);
        for o in ORTHOGONAL {
            let sys = system(o.system).unwrap();
            assert_eq!(sys.family, Family::Orthogonal);
            let names: Vec<&str> = o.axes.iter().map(|a| a.sensor).collect();
            assert_eq!(names, sys.sensors);
            for a in o.axes {
                a.axis.iter().for_each(|x| assert_expr(x, &[]));
            }
        }
    }
}
