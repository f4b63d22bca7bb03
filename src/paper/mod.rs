//! The paper, as data.
//!
//! NAL TM-296 (H. Shingu and M. Otsuki, National Aerospace Laboratory, Tokyo, March
//! 1976), *Study of configuration of strapdown inertial navigation redundant sensor
//! system*, proposes skewed arrays of four, five and six single-axis gyros for a
//! strapdown inertial navigator. It compares their reliability with orthogonal arrays
//! of the same size (§4, Table 1), gives the transformation matrices from sensor axes to
//! body axes (§5, Table 2), chooses the mounting angle α by minimising an RMS error
//! measure E_R averaged over the failure sets (§6, eqs (58)–(62), Table 3), analyses two
//! cases where E_R is constant (Appendix 1) and lists parity relations for failure
//! detection (Appendix 2).
//!
//! Everything in this module is a **transcription**, not a result: the paper's
//! definitions, tables and formulas written as Rust constants, exactly as printed
//! (including any errors), so that the rest of the toolkit can check them against its
//! own derivations. Nothing here is computed, and nothing here reads the paper at run
//! time. Prose is paraphrased, never quoted.
//!
//! Expressions are strings in the project's exact syntax: integers, decimals, `+ - * /`,
//! `^` with an integer exponent, parentheses and `sqrt(...)`; variables `s` = sin α,
//! `c` = cos α, `u` = sin²α, `R` = single-sensor reliability, and for 5S `cb`, `sb`
//! = cos β, sin β and `ch`, `sh` = cos(β/2), sin(β/2). Where the paper writes
//! `{…}^{1/2}` around a bracket we store the square, and the field name says so.
//!
//! Pages are those of the table of contents: §1 p1, §2 p2, §3 p2, §4 p5, §5 p6, §6 p8,
//! §7 p11, Appendix 1 p11, Appendix 2 p12.
//!
//! * [`systems`]: the ten systems and their defining equations (1)–(22) (§3);
//! * [`table2`]: Table 2, the H matrices (§5);
//! * [`formulas`]: Table 1 (§4), eq (27), eqs (57)–(63), Table 3 (§6), Appendix 1, the
//!   conclusions and abstract;
//! * [`parity`]: Appendix 2, the parity relations and the detection statements.

pub mod formulas;
pub mod parity;
pub mod systems;
pub mod table2;

/// Shared checks for the tests of the submodules.
#[cfg(test)]
pub(crate) mod test_support {
    /// Variables allowed in α-dependent expressions.
    pub const VARS_ALPHA: &[&str] = &["s", "c", "u"];
    /// Variables allowed in 5S expressions.
    pub const VARS_5S: &[&str] = &["s", "c", "u", "cb", "sb", "ch", "sh"];
    /// Variables allowed in reliability polynomials.
    pub const VARS_R: &[&str] = &["R"];

    /// Panics unless `e` is a non-empty, well-formed expression of the project's
    /// syntax using only the variables `vars`: balanced parentheses, only the allowed
    /// characters, `sqrt` always followed by `(`, `^` always followed by an integer.
    pub fn assert_expr(e: &str, vars: &[&str]) {
        assert!(!e.trim().is_empty(), "empty expression");
        let b = e.as_bytes();
        let mut depth: i32 = 0;
        let mut i = 0;
        let mut operands = 0;
        while i < b.len() {
            let ch = b[i];
            match ch {
                b' ' => i += 1,
                b'(' => {
                    depth += 1;
                    i += 1;
                }
                b')' => {
                    depth -= 1;
                    assert!(depth >= 0, "unbalanced ')' in {e:?}");
                    i += 1;
                }
                b'+' | b'-' | b'*' | b'/' => i += 1,
                b'^' => {
                    i += 1;
                    let start = i;
                    while i < b.len() && b[i].is_ascii_digit() {
                        i += 1;
                    }
                    assert!(i > start, "'^' without an integer exponent in {e:?}");
                }
                b'0'..=b'9' | b'.' => {
                    let start = i;
                    while i < b.len() && (b[i].is_ascii_digit() || b[i] == b'.') {
                        i += 1;
                    }
                    let num = &e[start..i];
                    assert!(
                        num.matches('.').count() <= 1
                            && !num.starts_with('.')
                            && !num.ends_with('.'),
                        "bad number {num:?} in {e:?}"
                    );
                    operands += 1;
                }
                b'a'..=b'z' | b'A'..=b'Z' => {
                    let start = i;
                    while i < b.len() && b[i].is_ascii_alphabetic() {
                        i += 1;
                    }
                    let word = &e[start..i];
                    if word == "sqrt" {
                        assert!(i < b.len() && b[i] == b'(', "sqrt without '(' in {e:?}");
                    } else {
                        assert!(
                            vars.contains(&word),
                            "variable {word:?} not allowed in {e:?}"
                        );
                        operands += 1;
                    }
                }
                _ => panic!("character {:?} not allowed in {e:?}", ch as char),
            }
        }
        assert_eq!(depth, 0, "unbalanced '(' in {e:?}");
        assert!(operands > 0, "no operand in {e:?}");
        // No two binary operators in a row (a unary minus may follow '(' or start).
        let squeezed: String = e.chars().filter(|c| *c != ' ').collect();
        for pat in [
            "+*", "-*", "**", "/*", "*/", "+/", "-/", "//", "++", "--", "()",
        ] {
            assert!(!squeezed.contains(pat), "{pat:?} in {e:?}");
        }
        assert!(
            !squeezed.ends_with(['+', '-', '*', '/', '^']),
            "dangling operator in {e:?}"
        );
    }

    #[test]
    fn the_checker_rejects_bad_input() {
        assert_expr("1/2*(3 + 4/s^2 + 1/c^2)", VARS_ALPHA);
        assert_expr("-(sqrt(5)+1)", &[]);
        for bad in ["", "(s", "s)", "x", "s^", "sqrt 2", "s**2", "3 %", "s^2.5"] {
            assert!(
                std::panic::catch_unwind(|| assert_expr(bad, VARS_ALPHA)).is_err(),
                "{bad:?} accepted"
            );
        }
    }
}
