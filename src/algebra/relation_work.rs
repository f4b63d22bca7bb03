//! The cost models of the parity-relation kinds of a claims file (`relation`,
//! `parity_span`, `moves`: `crate::claims::user::relations`), from sizes known before
//! the work: the charges of [`WorkMeter::check_relation`], [`WorkMeter::check_zeros`]
//! and [`WorkMeter::check_rank`]
//! (`docs/robustness.md`, "The set analyses", gives the measured points).
//!
//! [`WorkMeter::check_relation`]: super::budget::WorkMeter::check_relation
//! [`WorkMeter::check_zeros`]: super::budget::WorkMeter::check_zeros
//! [`WorkMeter::check_rank`]: super::budget::WorkMeter::check_rank

use super::alpha::Alpha;
use super::budget::{alpha_size, alpha_size_op_cost, largest_entry, poly_size, Size};
use super::field::Ring;
use super::matrix::Matrix;
use super::poly::Poly;
use super::tower::Surd;

/// The size of one component of a relation's residual vᵀH, bounded before it is
/// formed, with the depth of the tower it lives in.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ResidualSize {
    /// Sensors (the terms of each component).
    pub n: usize,
    /// Degree in u of its numerator or denominator, the larger.
    pub degree: u64,
    /// Bits of its largest rational coordinate.
    pub bits: u64,
    /// Depth of the tower.
    pub depth: usize,
}

/// [`ResidualSize`] of vᵀH for v over the α-field and H (n × 3): each component is
/// Σᵢ vᵢ hᵢⱼ over the product of the distinct denominators of the vᵢ (T = Σ of their
/// degrees, B_T = Σ of their bits), so its degree is at most T + d_v + d_H + 2 (s² = u,
/// c² = 1 − u raise a product's degree by up to 2) and its bits at most
/// B_T + b_v + b_H + log₂(4n(d + 1)), for numerators of degree d_v, d_H with b_v, b_H bits.
pub fn residual_size(v: &[Alpha<Surd>], h: &Matrix<Alpha<Surd>>) -> ResidualSize {
    let mut dens: Vec<&Poly<Surd>> = Vec::new();
    let (mut t, mut bt) = (0u64, 0u64);
    let (mut num, mut depth) = (Size::default(), 0usize);
    for x in v {
        depth = depth.max(alpha_size(x).1);
        for p in x.parts() {
            num = num.max(poly_size(p.numer()));
            let d = p.denom();
            if d.degree().unwrap_or(0) > 0 && !dens.contains(&d) {
                dens.push(d);
                let s = poly_size(d);
                t = t.saturating_add(s.degree as u64);
                bt = bt.saturating_add(s.bits);
            }
        }
    }
    let (hz, hl) = matrix_size(h);
    depth = depth.max(hl);
    let degree = t
        .saturating_add(num.degree as u64)
        .saturating_add(hz.degree as u64)
        .saturating_add(2);
    let log = ((4 * v.len().max(1)) as f64 * (degree as f64 + 1.0))
        .log2()
        .ceil() as u64;
    let bits = bt
        .saturating_add(num.bits)
        .saturating_add(hz.bits)
        .saturating_add(log);
    ResidualSize {
        n: v.len(),
        degree,
        bits,
        depth,
    }
}

/// The model of forming one relation's vᵀH, in work units: 3n products and sums in
/// the α-field at the residual's size ([`residual_size`]), [`alpha_size_op_cost`]
/// coordinate operations each, [`RESIDUAL_OPS_PER_UNIT`] a unit.
pub fn residual_model(r: &ResidualSize) -> f64 {
    let z = Size {
        bits: r.bits,
        degree: usize::try_from(r.degree).unwrap_or(usize::MAX),
    };
    6.0 * r.n as f64 * alpha_size_op_cost(z, r.depth) / RESIDUAL_OPS_PER_UNIT
}

/// The model of the common zeros of α-field elements (`algebra::alpha_zeros::common_zeros`:
/// the norm of each nonzero one, of degree D_N = 4(d + 1) with B = 4b + 8 bits for d, b
/// its size, their gcd and square-free part over a tower of degree D), in work units:
/// Σ D²·B²·D_N³ / [`ZEROS_DIVISOR`].
pub fn zeros_model(xs: &[Alpha<Surd>]) -> f64 {
    xs.iter()
        .filter(|x| !x.is_zero())
        .map(|x| {
            let (z, depth) = alpha_size(x);
            let dn = 4.0 * (z.degree as f64 + 1.0);
            let bn = 4.0 * z.bits as f64 + 8.0;
            let t = f64::from(1u32 << depth.min(16));
            t * t * bn * bn * dn * dn * dn / ZEROS_DIVISOR
        })
        .sum()
}

/// Coordinate operations of forming vᵀH per work unit ([`residual_model`]; the bound of
/// its size is generous, so the constant is large: measured in `docs/robustness.md`).
pub const RESIDUAL_OPS_PER_UNIT: f64 = 5e5;

/// Coordinate operations of a row reduction per work unit ([`rank_model`]; measured in
/// `docs/robustness.md`).
pub const RANK_OPS_PER_UNIT: f64 = 700.0;

/// Coordinate operations of a row reduction of H itself per work unit (rank H of a
/// `parity_dimension` claim, the null space of Hᵀ of the detection and isolation:
/// [`rank_model`]'s operations over this instead of [`RANK_OPS_PER_UNIT`]): H's entries
/// are polynomials, so its pivots grow far less than the model's ρ-fold sizes (fitted in
/// `docs/robustness.md`, "The row reductions of H": at or above the time on every row
/// measured, 1.8 units per ms or more on every row of 10 ms or more).
pub const H_RANK_OPS_PER_UNIT: f64 = 2.0e4;

/// The divisor of [`zeros_model`] (fitted in `docs/robustness.md`).
pub const ZEROS_DIVISOR: f64 = 4e7;

/// The model of the rank of a `rows` × `cols` matrix over the α-field by row reduction
/// (`algebra::linear::rank`), entries of size `z` over a tower of depth `depth`: about
/// rows · cols · ρ operations (ρ = min(rows, cols) pivots), the entries after k pivots
/// ratios of k × k minors, so of up to ρ times the degree and bits of one entry:
/// rows · cols · ρ · [`alpha_size_op_cost`] at (ρ·d, ρ·b) / [`RANK_OPS_PER_UNIT`].
pub fn rank_model(rows: usize, cols: usize, z: Size, depth: usize) -> f64 {
    row_reduction_ops(rows, cols, z, depth) / RANK_OPS_PER_UNIT
}

/// The coordinate operations of [`rank_model`]: rows · cols · ρ ·
/// [`alpha_size_op_cost`] at (ρ·d, ρ·b).
pub fn row_reduction_ops(rows: usize, cols: usize, z: Size, depth: usize) -> f64 {
    let rho = rows.min(cols);
    let grown = Size {
        bits: z.bits.saturating_mul(rho as u64),
        degree: z.degree.saturating_mul(rho),
    };
    (rows as f64) * (cols as f64) * (rho as f64) * alpha_size_op_cost(grown, depth)
}

/// The size and tower depth of the entries of a matrix over the α-field.
pub fn matrix_size(m: &Matrix<Alpha<Surd>>) -> (Size, usize) {
    largest_entry(m, alpha_size)
}
