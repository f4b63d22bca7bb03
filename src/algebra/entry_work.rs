//! The cost models of evaluating an array file's entries and the lengths of its axes
//! (`array::file`), from the sizes of the operands of each step, known before it runs:
//! the charges of [`WorkMeter::check_entry_ops`] (`docs/robustness.md`, "The entries of
//! a file", gives the measured points).
//!
//! Every count is in coordinate-word operations: a rational coordinate of b bits is
//! 1 + b/64 words, and a product of two rationals costs the product of their words
//! (with the gcd of its reduction, quadratic in the words like the product).
//!
//! [`WorkMeter::check_entry_ops`]: super::budget::WorkMeter::check_entry_ops

use super::alpha::AlphaOver;
use super::budget::{poly_depth, poly_size, ratfunc_size, surd_size, Size};
use super::poly::Poly;
use super::ratfunc::RatFunc;
use super::tower::Surd;

/// The shape of an operand for the models: its size (largest degree in u and bits of
/// its coefficients' rational coordinates), the depth of its tower, and how many of its
/// parts are nonzero (one for a tower number or a rational function, up to four for an
/// α-field element).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Shape {
    /// Degree and bits.
    pub size: Size,
    /// Square roots of its tower (its degree is D = 2^depth).
    pub depth: usize,
    /// Nonzero parts.
    pub parts: usize,
}

impl Shape {
    /// Of a tower number.
    pub fn of_surd(x: &Surd) -> Shape {
        Shape {
            size: surd_size(x),
            depth: x.depth(),
            parts: 1,
        }
    }
    /// Of a rational function over the tower.
    pub fn of_ratfunc(f: &RatFunc<Surd>) -> Shape {
        Shape {
            size: ratfunc_size(f),
            depth: poly_depth(f.numer()).max(poly_depth(f.denom())),
            parts: 1,
        }
    }
    /// Of an α-field element (parts rational functions of u).
    pub fn of_alpha(x: &AlphaOver<RatFunc<Surd>>) -> Shape {
        let mut s = Shape::default();
        for p in x.parts().iter().filter(|p| !p.numer().is_zero()) {
            let o = Shape::of_ratfunc(p);
            s.size = s.size.max(o.size);
            s.depth = s.depth.max(o.depth);
            s.parts += 1;
        }
        s
    }
    /// Of an α-ring element (parts polynomials in u): an entry of H.
    pub fn of_alpha_poly(x: &AlphaOver<Poly<Surd>>) -> Shape {
        let mut s = Shape::default();
        for p in x.parts().iter().filter(|p| !p.is_zero()) {
            s.size = s.size.max(poly_size(p));
            s.depth = s.depth.max(poly_depth(p));
            s.parts += 1;
        }
        s
    }
    fn words(self) -> f64 {
        1.0 + self.size.bits as f64 / 64.0
    }
    fn terms(self) -> f64 {
        self.parts as f64 * (self.size.degree as f64 + 1.0)
    }
}

fn tower_degree(depth: usize) -> f64 {
    f64::from(1u32 << depth.min(16))
}

/// One product x·y: every pair of terms (nonzero parts times coefficients in u), every
/// pair of rational coordinates at tower degree D, words by words:
/// p_x(d_x + 1)·p_y(d_y + 1)·D²·w_x·w_y.
pub fn product_ops(x: Shape, y: Shape) -> f64 {
    let d = tower_degree(x.depth.max(y.depth));
    x.terms() * y.terms() * d * d * x.words() * y.words()
}

/// One sum x ± y: every term of both, D coordinates each, reduced over the product of
/// their denominators: (p_x(d_x + 1) + p_y(d_y + 1))·D·w_x·w_y.
pub fn sum_ops(x: Shape, y: Shape) -> f64 {
    let d = tower_degree(x.depth.max(y.depth));
    (x.terms() + y.terms()) * d * x.words() * y.words()
}

/// One inverse of a tower number x of b-bit coordinates at tower degree D = 2^L (and of a
/// constant divisor): 1/(a + b√d) = (a − b√d)/(a² − b²d) down the L levels, each level a
/// few products of numbers of about 2b bits: (L + 1)·D²·(1 + 2b/64)².
pub fn inverse_ops(x: Shape) -> f64 {
    let d = tower_degree(x.depth);
    let w = 1.0 + 2.0 * x.size.bits as f64 / 64.0;
    (x.depth as f64 + 1.0) * d * d * w * w
}

/// One quotient x/y: the inverse of y's coefficients ([`inverse_ops`]) and the product,
/// and when y depends on u, the gcd that reduces the fraction, about d_x + d_y remainder
/// steps each of that product's size: inverse + (1 + d_x + d_y)·[`product_ops`].
pub fn quotient_ops(x: Shape, y: Shape) -> f64 {
    let steps = if y.size.degree == 0 {
        1.0
    } else {
        1.0 + x.size.degree as f64 + y.size.degree as f64
    };
    inverse_ops(y) + steps * product_ops(x, y)
}

/// How much less the pairwise sum of [`quotient_sum_ops`] costs than [`sum_ops`] of the
/// sum of its summands' bits: its fractions share factors and reduce (fitted on the grid
/// of `docs/robustness.md`, "The outer products of the sweep", where sums of 56 to 924
/// quotients took 15 to 78 times less than the unscaled model).
pub const QUOTIENT_SUM_SHARE: f64 = 8.0;

/// Σᵢ trᵢ/detᵢ over tower numbers, `terms` the shapes (trᵢ, detᵢ): each quotient the
/// inverse of detᵢ ([`inverse_ops`]) and the product of trᵢ by it ([`product_ops`]), the
/// inverse of D·b bits (the norm down the L levels multiplies the D conjugates), so the
/// quotient has b_tr + D·b_det bits; then the pairwise sum of the quotients, level by level, each
/// [`sum_ops`] over the two summands and giving the sum of their bits (over the product
/// of their denominators), over [`QUOTIENT_SUM_SHARE`].
pub fn quotient_sum_ops(terms: &[(Shape, Shape)]) -> f64 {
    let mut ops = 0.0;
    let mut level: Vec<Shape> = Vec::with_capacity(terms.len());
    for &(tr, det) in terms {
        let d = tower_degree(det.depth) as u64;
        let inv = Shape {
            size: Size {
                bits: det.size.bits.saturating_mul(d),
                ..det.size
            },
            ..det
        };
        ops += inverse_ops(det) + product_ops(tr, inv);
        level.push(Shape {
            size: Size {
                bits: tr.size.bits.saturating_add(inv.size.bits),
                ..tr.size
            },
            depth: tr.depth.max(det.depth),
            ..tr
        });
    }
    while level.len() > 1 {
        let next: Vec<Shape> = level
            .chunks(2)
            .map(|p| match p {
                [a, b] => {
                    ops += sum_ops(*a, *b) / QUOTIENT_SUM_SHARE;
                    Shape {
                        size: Size {
                            bits: a.size.bits.saturating_add(b.size.bits),
                            ..a.size
                        },
                        depth: a.depth.max(b.depth),
                        ..*a
                    }
                }
                _ => p[0],
            })
            .collect();
        level = next;
    }
    ops
}

/// x^k by k − 1 products, each at most x^(k−1)·x: (k − 1)·[`product_ops`] of the
/// estimated power ([`Size::pow`]) by x.
pub fn power_ops(x: Shape, k: u64) -> f64 {
    if k < 2 {
        return 0.0;
    }
    let big = Shape {
        size: x.size.pow(k - 1),
        ..x
    };
    (k - 1) as f64 * product_ops(big, x)
}

/// The squared length h·h of one axis of entries `row`: three squares and two sums.
pub fn squared_length_ops(row: &[Shape]) -> f64 {
    let sq: f64 = row.iter().map(|&x| product_ops(x, x)).sum();
    let sq_shape = |x: Shape| Shape {
        size: Size {
            bits: x.size.bits.saturating_mul(2).saturating_add(2),
            degree: x.size.degree.saturating_mul(2).saturating_add(2),
        },
        ..x
    };
    let sums: f64 = row
        .iter()
        .skip(1)
        .map(|&x| sum_ops(sq_shape(x), sq_shape(x)))
        .sum();
    sq + sums
}

/// A fixed axis scaled by its entry of largest magnitude (`SensorArray::scaled_rows_f64`):
/// three exact comparisons (each a sign down the tower, as an inverse) and the inverse of
/// the largest, then three products by it.
pub fn scaled_row_ops(row: &[Shape]) -> f64 {
    let big = row.iter().copied().fold(Shape::default(), |m, x| Shape {
        size: m.size.max(x.size),
        depth: m.depth.max(x.depth),
        parts: m.parts.max(x.parts),
    });
    let inv = Shape {
        size: Size {
            bits: big.size.bits.saturating_mul(tower_degree(big.depth) as u64),
            ..big.size
        },
        ..big
    };
    4.0 * inverse_ops(big) + row.iter().map(|&x| product_ops(x, inv)).sum::<f64>()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::algebra::budget::{WorkMeter, ENTRY_OPS_PER_UNIT};
    use crate::algebra::expr::parse_alpha_with;
    use crate::algebra::Tower;

    #[test]
    fn an_expression_is_refused_at_the_operation_past_the_budget() {
        let text = "1 + (c^2 - s^2)*(2*s*c)";
        let mut m = WorkMeter::default();
        m.check_entry_ops(10_000.0 * ENTRY_OPS_PER_UNIT, String::new)
            .expect("at the budget");
        let e = parse_alpha_with(text, &mut Tower::new(), Some(&mut m))
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("evaluating the expression") && e.contains("work budget"),
            "{e}"
        );
        // Within the budget, the same text is evaluated and charged.
        let mut m = WorkMeter::default();
        assert!(parse_alpha_with(text, &mut Tower::new(), Some(&mut m)).is_ok());
        assert!(m.set_work_units() > 0.0);
    }

    #[test]
    fn products_grow_with_terms_words_and_tower() {
        let x = |bits, degree, depth, parts| Shape {
            size: Size { bits, degree },
            depth,
            parts,
        };
        // 1·1·1·1: one rational product of one word each (b = 0 counts one word).
        assert_eq!(product_ops(x(0, 0, 0, 1), x(0, 0, 0, 1)), 1.0);
        // Degree 32, two parts, 128 bits: (2·33)²·3² terms by words.
        assert_eq!(
            product_ops(x(128, 32, 0, 2), x(128, 32, 0, 2)),
            66.0 * 66.0 * 9.0
        );
        // Depth 4: D² = 256 pairs of coordinates.
        assert_eq!(product_ops(x(64, 0, 4, 1), x(64, 0, 4, 1)), 256.0 * 4.0);
        // An inverse at depth 2 of 64-bit coordinates: 3·16·(1 + 2)².
        assert_eq!(inverse_ops(x(64, 0, 2, 1)), 3.0 * 16.0 * 9.0);
        assert_eq!(power_ops(x(64, 1, 0, 1), 1), 0.0);
        assert!(power_ops(x(64, 1, 0, 1), 3) > 2.0 * product_ops(x(64, 1, 0, 1), x(64, 1, 0, 1)));
    }
}
