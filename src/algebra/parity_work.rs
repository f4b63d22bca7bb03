//! The cost model of the parity-column index of a fixed array (`claims::user::search`,
//! an `optimal` claim with objective `parity`): P = I − H G⁻¹ Hᵀ over the tower and
//! max P_ij²/(P_ii P_jj) over the pairs of columns, charged by
//! [`WorkMeter::check_parity_index`] before it is formed (`docs/robustness.md`, "The
//! parity-column index").
//!
//! Counted in coordinate-word products: a product of numbers of b_x and b_y bits costs
//! T·(1 + (b_x + b_y)/128) ([`product_words`], linear in the words as the Gram models:
//! on the grid of `docs/robustness.md` squared words spread the time per charge 4.7
//! times and grew with the bits, linear words 3.9 times), T the tower's factor
//! ([`tower_factor`]: √D for sparse rows, D²/2 for dense ones); an inverse of a b-bit
//! number (and an exact sign) (L + 1)·T·(1 + 4b/128), L the depth of the tower.
//!
//! [`WorkMeter::check_parity_index`]: super::budget::WorkMeter::check_parity_index

use super::alpha::AlphaPoly;
use super::budget::{
    alpha_poly_matrix_size, product_words, rows_common_bits, rows_density, tower_factor,
};
use super::tower::Surd;
use super::Matrix;

/// Coordinate-word products of the parity-column index of the fixed n × 3 matrix `h`
/// ([`parity_index_model`] at its rows' bits over one denominator, its depth and density).
pub fn parity_index_ops(h: &Matrix<AlphaPoly<Surd>>) -> (f64, u64, usize) {
    let (z, depth) = alpha_poly_matrix_size(h);
    let all: Vec<usize> = (0..h.rows()).collect();
    let bits = z.bits.max(rows_common_bits(h, &all));
    let t = tower_factor(depth, rows_density(h, &all));
    (parity_index_model(h.rows(), bits, depth, t), bits, depth)
}

/// The model, for n rows of b bits over one denominator at tower depth L and factor T:
/// G = HᵀH (9n products of b by b bits) with Gram entries of g = 2b + ⌈log₂ n⌉ + 1 bits,
/// adj G and det G (18 products of g by g, 3 of g by 2g), G⁻¹ (9 products of 2g by 3g
/// and the inverse of det G) with entries of k = 5g bits, H G⁻¹ (9n products of b by k),
/// H G⁻¹ Hᵀ (3n² products of m = b + k by b) and P = I − H G⁻¹ Hᵀ (n² sums of q = m + b
/// bits, priced as products), then for each of the n²/2 pairs of columns P_ij², P_ii P_jj
/// and the quotient (three products of q by q, one of 2q by 2q, an inverse of 2q bits)
/// and the comparison with the largest so far (the sign of a 4q-bit number).
pub fn parity_index_model(n: usize, b: u64, depth: usize, t: f64) -> f64 {
    let p = |x: f64, y: f64| t * product_words(x as u64, y as u64);
    let inv = |x: f64| (depth as f64 + 1.0) * p(2.0 * x, 2.0 * x);
    let nf = n as f64;
    let b = b as f64;
    let g = 2.0 * b + nf.max(1.0).log2().ceil() + 1.0;
    let k = 5.0 * g;
    let m = b + k;
    let q = m + b;
    let gram = 9.0 * nf * p(b, b) + 18.0 * p(g, g) + 3.0 * p(g, 2.0 * g);
    let inverse = 9.0 * p(2.0 * g, 3.0 * g) + inv(3.0 * g);
    let projector = 9.0 * nf * p(b, k) + 3.0 * nf * nf * p(m, b) + nf * nf * p(q, q);
    let pairs = nf * (nf - 1.0) / 2.0;
    let cosines = pairs * (3.0 * p(q, q) + p(2.0 * q, 2.0 * q) + inv(2.0 * q) + inv(4.0 * q));
    gram + inverse + projector + cosines
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_model_grows_with_rows_bits_and_tower() {
        let base = parity_index_model(6, 64, 0, 1.0);
        assert!(base > 0.0);
        assert!(parity_index_model(12, 64, 0, 1.0) > 3.0 * base);
        assert!(parity_index_model(6, 640, 0, 1.0) > 5.0 * base);
        assert!(parity_index_model(6, 64, 2, 8.0) > 8.0 * base);
    }
}
