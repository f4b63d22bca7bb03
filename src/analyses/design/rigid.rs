//! Rigid design: an array of k three-axis units (`[[triad]]`s), each turned as a rigid
//! body, searched for the rotations that minimise an [`Objective`], against the
//! free-axis optimum of the same n = 3k.
//!
//! Parametrisation ([`Triads`]): the objectives are invariant under one rotation of the
//! whole array, so triad 1 is kept on the frame axes e₁, e₂, e₃ and triad t ≥ 2 is
//! turned by the rotation of a quaternion q = (w, v) ∈ ℝ⁴ ∖ {0} (any scale):
//!
//! R(q) p = ((w² − |v|²) p + 2 (v·p) v + 2w (v × p)) / |q|²,
//!
//! its axes R(q) e₁, R(q) e₂, R(q) e₃. With b(q) = |q|² R(q) p and g = ∂f/∂a the chain
//! rule gives ∂(g·b)/∂w = 2w (g·p) + 2 g·(v × p),
//! ∂(g·b)/∂v = −2 (g·p) v + 2 (v·g) p + 2 (v·p) g + 2w (p × g), and
//! ∂f/∂q = ∇_q(g·b)/|q|² − 2 (g·b) q/|q|⁴. The search is the multi-start L-BFGS of
//! [`super::search::search_in`]; random starts are uniform unit quaternions (rejection
//! from the cube [−1, 1]⁴).

use super::failure_table::FailureTable;
use super::objective::Objective;
use super::report::{lower_bound, run_with_parts, DesignReport, Request};
use super::search::{search_in, SearchOptions, SearchResult, Space};
use crate::algebra::sym3::{cross, dot};
use crate::array::file::UserArray;
use crate::error::{Error, Result};
use rand::RngExt;
use rand_pcg::Pcg64Mcg;

/// R(q) p for a quaternion q = (w, v₁, v₂, v₃) of any nonzero length.
pub fn rotate(q: &[f64], p: &[f64; 3]) -> [f64; 3] {
    let (w, v) = (q[0], [q[1], q[2], q[3]]);
    let n2 = w * w + dot(&v, &v);
    let vp = dot(&v, p);
    let vxp = cross(&v, p);
    let s = w * w - dot(&v, &v);
    std::array::from_fn(|c| (s * p[c] + 2.0 * vp * v[c] + 2.0 * w * vxp[c]) / n2)
}

/// ∂(g·R(q)p)/∂q (the module doc's formula).
fn rotate_pull_back(q: &[f64], p: &[f64; 3], g: &[f64; 3]) -> [f64; 4] {
    let (w, v) = (q[0], [q[1], q[2], q[3]]);
    let n2 = w * w + dot(&v, &v);
    let gp = dot(g, p);
    let vg = dot(&v, g);
    let vp = dot(&v, p);
    let vxp = cross(&v, p);
    let pxg = cross(p, g);
    let gb = (w * w - dot(&v, &v)) * gp + 2.0 * vp * vg + 2.0 * w * dot(g, &vxp);
    let dw = 2.0 * w * gp + 2.0 * dot(g, &vxp);
    let dv: [f64; 3] = std::array::from_fn(|c| {
        -2.0 * gp * v[c] + 2.0 * vg * p[c] + 2.0 * vp * g[c] + 2.0 * w * pxg[c]
    });
    let d = [dw, dv[0], dv[1], dv[2]];
    std::array::from_fn(|c| d[c] / n2 - 2.0 * gb * q[c] / (n2 * n2))
}

const FRAME: [[f64; 3]; 3] = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];

/// k rigid triads: x holds the quaternions of triads 2 … k (4 entries each); the axes
/// are triad by triad, x, y, z.
pub struct Triads {
    /// k.
    pub k: usize,
}

impl Space for Triads {
    fn axes(&self, x: &[f64]) -> Option<Vec<[f64; 3]>> {
        if x.len() != 4 * (self.k - 1) || !x.iter().all(|v| v.is_finite()) {
            return None;
        }
        let mut out = FRAME.to_vec();
        for q in x.chunks_exact(4) {
            if q.iter().map(|v| v * v).sum::<f64>() <= 1e-300 {
                return None;
            }
            out.extend(FRAME.iter().map(|e| rotate(q, e)));
        }
        Some(out)
    }
    fn pull_back(&self, x: &[f64], _unit: &[[f64; 3]], grad_axes: &[[f64; 3]], f: f64) -> Vec<f64> {
        let mut g = vec![0.0; x.len()];
        for (t, q) in x.chunks_exact(4).enumerate() {
            for (i, e) in FRAME.iter().enumerate() {
                let d = rotate_pull_back(q, e, &grad_axes[3 * (t + 1) + i]);
                for c in 0..4 {
                    g[4 * t + c] += d[c] / f;
                }
            }
        }
        g
    }
    fn random(&self, rng: &mut Pcg64Mcg) -> Vec<f64> {
        (1..self.k)
            .flat_map(|_| loop {
                let q: [f64; 4] = std::array::from_fn(|_| rng.random_range(-1.0..1.0));
                let r2: f64 = q.iter().map(|v| v * v).sum();
                if r2 > 1e-6 && r2 <= 1.0 {
                    let r = r2.sqrt();
                    break q.map(|v| v / r);
                }
            })
            .collect()
    }
    fn normalise(&self, x: &[f64]) -> Option<Vec<f64>> {
        let mut out = Vec::with_capacity(x.len());
        for q in x.chunks_exact(4) {
            let r = q.iter().map(|v| v * v).sum::<f64>().sqrt();
            if !(r.is_finite() && r > 0.0) {
                return None;
            }
            // q and −q are one rotation: keep w ≥ 0.
            let s = if q[0] < 0.0 { -r } else { r };
            out.extend(q.iter().map(|v| v / s));
        }
        Some(out)
    }
}

/// The unit quaternion (w ≥ 0) of a rotation matrix `r` (Shepperd's method: the
/// largest of 1 + tr, 1 + 2rᵢᵢ − tr is the pivot).
pub fn quaternion_of(r: &[[f64; 3]; 3]) -> [f64; 4] {
    let tr = r[0][0] + r[1][1] + r[2][2];
    let cand = [
        1.0 + tr,
        1.0 + 2.0 * r[0][0] - tr,
        1.0 + 2.0 * r[1][1] - tr,
        1.0 + 2.0 * r[2][2] - tr,
    ];
    let i = (0..4).fold(0, |b, k| if cand[k] > cand[b] { k } else { b });
    let s = cand[i].max(0.0).sqrt() * 2.0; // 4 × the pivot component
    let q = match i {
        0 => [
            s / 4.0,
            (r[2][1] - r[1][2]) / s,
            (r[0][2] - r[2][0]) / s,
            (r[1][0] - r[0][1]) / s,
        ],
        1 => [
            (r[2][1] - r[1][2]) / s,
            s / 4.0,
            (r[0][1] + r[1][0]) / s,
            (r[0][2] + r[2][0]) / s,
        ],
        2 => [
            (r[0][2] - r[2][0]) / s,
            (r[0][1] + r[1][0]) / s,
            s / 4.0,
            (r[1][2] + r[2][1]) / s,
        ],
        _ => [
            (r[1][0] - r[0][1]) / s,
            (r[0][2] + r[2][0]) / s,
            (r[1][2] + r[2][1]) / s,
            s / 4.0,
        ],
    };
    if q[0] < 0.0 {
        q.map(|v| -v)
    } else {
        q
    }
}

/// One triad of the result.
#[derive(Clone, Debug, PartialEq)]
pub struct RigidTriad {
    /// The triad's name prefix in the file.
    pub name: String,
    /// Its failure group, if any.
    pub group: Option<String>,
    /// Its failure rate λ (of its first sensor), exactly.
    pub rate: crate::algebra::Q,
    /// Its unit quaternion (w ≥ 0; triad 1: the identity).
    pub quaternion: [f64; 4],
    /// Its axes x, y, z (the rows of its rotation in an array file).
    pub axes: [[f64; 3]; 3],
}

/// The rigid search and the free search of the same n.
#[derive(Clone, Debug, PartialEq)]
pub struct RigidReport {
    /// The array file's name.
    pub name: String,
    /// The objective.
    pub objective: Objective,
    /// The options of both searches.
    pub options: SearchOptions,
    /// The rigid search (its axes triad by triad).
    pub result: SearchResult,
    /// The triads as found.
    pub triads: Vec<RigidTriad>,
    /// The objective's lower bound for n.
    pub lower_bound: f64,
    /// The objective at the file's own orientations.
    pub file_value: Option<f64>,
    /// max over triads of |aᵢ·aⱼ − δᵢⱼ| of the axes as reported.
    pub orthonormality: f64,
    /// E_R over m failed parts at the result, m = 0 …, by the part-failure analysis
    /// ([`crate::analyses::part_failures`]); `None` where a set is singular.
    pub part_rows: Vec<(usize, Option<(f64, f64)>)>,
    /// The search over free axes with the same objective and parts.
    pub free: DesignReport,
    /// The printed figures certified at the axes as written (15 decimals).
    pub certified: super::certified::Certified,
}

impl RigidReport {
    /// rigid / free (≥ 1 when the free search reached its optimum).
    pub fn ratio_to_free(&self) -> f64 {
        self.result.value / self.free.result.value
    }
}

/// Checks that `arr` is made of `[[triad]]`s only (at least two), of one σ and not a
/// family, and returns their sensors.
fn triads_of(arr: &UserArray) -> Result<Vec<[usize; 3]>> {
    let bad = |why: String| Err(Error::Usage(format!("--rigid: '{}' {why}", arr.name)));
    if arr.triads.len() < 2 {
        return bad(format!(
            "has {} [[triad]]: a rigid search turns two or more triads",
            arr.triads.len()
        ));
    }
    let mut seen = vec![false; arr.n()];
    for (_, s) in &arr.triads {
        for &j in s {
            seen[j] = true;
        }
    }
    if let Some(j) = seen.iter().position(|s| !s) {
        return bad(format!(
            "has sensor '{}' outside any [[triad]]: every sensor must belong to a triad",
            arr.sensors[j]
        ));
    }
    if arr.parametric {
        return bad("depends on α: a rigid search takes fixed triads".into());
    }
    if arr.sigma_f64.iter().any(|&x| x != arr.sigma_f64[0]) {
        return bad("gives different sigma: the search assumes sensors of equal noise".into());
    }
    Ok(arr.triads.iter().map(|(_, s)| *s).collect())
}

/// The start point of the file's orientations: triad t turned into the frame of triad 1
/// (an axis reversed where a triad is left-handed, which changes no line).
fn file_point(unit: &[[f64; 3]], triads: &[[usize; 3]]) -> Vec<f64> {
    let m = triads[0].map(|j| unit[j]);
    let mut x = Vec::new();
    for t in &triads[1..] {
        let mut c: [[f64; 3]; 3] = [[0.0; 3]; 3];
        for (i, &j) in t.iter().enumerate() {
            for r in 0..3 {
                c[r][i] = dot(&m[r], &unit[j]);
            }
        }
        let det = dot(&c[0], &cross(&c[1], &c[2]));
        if det < 0.0 {
            for row in c.iter_mut() {
                row[2] = -row[2];
            }
        }
        x.extend(quaternion_of(&c));
    }
    x
}

/// Runs the rigid search on the triads of `arr`, then the free search of the same n
/// (from the file's axes and `options.starts` random starts), and checks the result:
/// its value is not below the lower bound, and each `parts(m)` term agrees with the
/// part-failure analysis to a relative 10⁻⁹ (exit 1 otherwise).
pub fn run(
    arr: &UserArray,
    objective: &Objective,
    options: &SearchOptions,
    progress: &mut dyn FnMut(usize, usize),
) -> Result<RigidReport> {
    let triads = triads_of(arr)?;
    let n = arr.n();
    let parts: Vec<Vec<usize>> = arr.parts().into_iter().map(|p| p.sensors).collect();
    // Sensors in the order of the search's axes (triad by triad, x, y, z).
    let order: Vec<usize> = triads.iter().flatten().copied().collect();
    let mut position = vec![0; n];
    for (i, &j) in order.iter().enumerate() {
        position[j] = i;
    }
    let search_parts: Vec<Vec<usize>> = parts
        .iter()
        .map(|p| p.iter().map(|&j| position[j]).collect())
        .collect();
    let table: FailureTable = objective.table(n, &search_parts).map_err(Error::Usage)?;
    let unit = arr.unit_axes_at(0.0);
    let file_axes: Vec<[f64; 3]> = order.iter().map(|&j| unit[j]).collect();
    let space = Triads { k: triads.len() };
    let start = file_point(&unit, &triads);
    let mut result =
        search_in(&space, objective, &table, &[start], options, progress).map_err(Error::Usage)?;
    // A start kept unchanged is not normalised by the search: w ≥ 0, unit length.
    if let Some(x) = space.normalise(&result.point) {
        result.point = x;
    }
    let bound = lower_bound(objective, &table);
    let found = &result.axes;
    let mut orthonormality: f64 = 0.0;
    for t in found.chunks_exact(3) {
        for i in 0..3 {
            for j in 0..3 {
                let e = dot(&t[i], &t[j]) - (i == j) as u8 as f64;
                orthonormality = orthonormality.max(e.abs());
            }
        }
    }
    let triads_out = arr
        .triads
        .iter()
        .enumerate()
        .map(|(t, (name, s))| RigidTriad {
            name: name.clone(),
            group: arr.groups[s[0]].clone(),
            rate: arr.failure_rates[s[0]].clone(),
            quaternion: if t == 0 {
                [1.0, 0.0, 0.0, 0.0]
            } else {
                let q = &result.point[4 * (t - 1)..4 * t];
                [q[0], q[1], q[2], q[3]]
            },
            axes: [found[3 * t], found[3 * t + 1], found[3 * t + 2]],
        })
        .collect();
    // The result as a float array in the file's sensor order, through the part analysis.
    let mut at_result = arr.clone();
    let mut axes_file_order = vec![[0.0; 3]; n];
    for (i, &j) in order.iter().enumerate() {
        axes_file_order[j] = found[i];
    }
    at_result.exact = None;
    at_result.unit_axes = Some(axes_file_order.clone());
    let part_rows: Vec<(usize, Option<(f64, f64)>)> =
        match crate::analyses::part_failures::analyze_parts(
            &at_result,
            &axes_file_order,
            None,
            &mut crate::algebra::budget::WorkMeter::default(),
        )? {
            Ok(r) => r.rows.iter().map(|row| (row.m, row.er)).collect(),
            Err(_) => Vec::new(),
        };
    for (_, t) in &objective.terms {
        if let super::objective::Term::Parts(m) = t {
            let ours =
                super::objective::er_over(found, table.part_sets(*m).into_iter().flatten(), None);
            let theirs = part_rows
                .iter()
                .find(|(k, _)| k == m)
                .and_then(|r| r.1.map(|x| x.0));
            match (ours, theirs) {
                (Some(a), Some(b)) if (a - b).abs() <= 1e-9 * b.abs().max(1.0) => {}
                (a, b) => {
                    return Err(Error::Inconsistency(format!(
                        "E_R over {m} failed parts of the rigid optimum: {a:?} by the search's \
                         table, {b:?} by the part-failure analysis"
                    )))
                }
            }
        }
    }
    let req = Request {
        objective: objective.clone(),
        n,
        given: vec![(arr.name.clone(), file_axes.clone())],
        options: *options,
    };
    let free = run_with_parts(&req, &search_parts, &mut |_, _| {})?;
    let written = super::certified::fixed_decimals(found, 15)
        .ok_or_else(|| Error::Inconsistency("a found axis is not finite".into()))?;
    let certified = super::certified::certify(objective, &table, &written, bound);
    super::report::check_not_below_bound("the rigid optimum", objective, result.value, &certified)?;
    Ok(RigidReport {
        certified,
        name: arr.name.clone(),
        objective: objective.clone(),
        options: *options,
        file_value: objective.evaluate(&table, &file_axes),
        result,
        triads: triads_out,
        lower_bound: bound,
        orthonormality,
        part_rows,
        free,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The chain rule through the quaternion against central differences.
    #[test]
    fn quaternion_gradient_matches_central_differences() {
        let q = [0.3, -0.7, 0.4, 1.1];
        let p = [0.2, -0.5, 0.9];
        let g = [0.7, 0.1, -0.4];
        let d = rotate_pull_back(&q, &p, &g);
        let h = 1e-6;
        for c in 0..4 {
            let (mut qp, mut qm) = (q, q);
            qp[c] += h;
            qm[c] -= h;
            let fd = (dot(&g, &rotate(&qp, &p)) - dot(&g, &rotate(&qm, &p))) / (2.0 * h);
            assert!((fd - d[c]).abs() < 1e-8, "component {c}: {} vs {fd}", d[c]);
        }
    }

    /// The whole chain, objective → axes → quaternions, against central differences
    /// of ln f in x.
    #[test]
    fn rigid_gradient_matches_central_differences() {
        use rand::SeedableRng;
        let space = Triads { k: 4 };
        let parts: Vec<Vec<usize>> = (0..4).map(|t| vec![3 * t, 3 * t + 1, 3 * t + 2]).collect();
        let o = Objective::parse("er(2) + 0.5*parity + parts(1)").unwrap();
        let table = o.table(12, &parts).unwrap();
        let x = space.random(&mut Pcg64Mcg::seed_from_u64(3));
        let ln = |x: &[f64], p: f64| {
            let u = space.axes(x).unwrap();
            o.value_grad(&table, &u, p, None).unwrap().ln()
        };
        let u = space.axes(&x).unwrap();
        let mut ga = vec![[0.0; 3]; 12];
        let f = o.value_grad(&table, &u, 20.0, Some(&mut ga)).unwrap();
        let g = space.pull_back(&x, &u, &ga, f);
        let h = 1e-6;
        for c in 0..x.len() {
            let (mut xp, mut xm) = (x.clone(), x.clone());
            xp[c] += h;
            xm[c] -= h;
            let fd = (ln(&xp, 20.0) - ln(&xm, 20.0)) / (2.0 * h);
            assert!(
                (fd - g[c]).abs() < 1e-6 * (1.0 + fd.abs()),
                "entry {c}: {} vs {fd}",
                g[c]
            );
        }
    }

    #[test]
    fn quaternion_of_inverts_rotate() {
        let q = [0.5f64, 0.5, -0.5, 0.5];
        let r: [[f64; 3]; 3] =
            std::array::from_fn(|i| std::array::from_fn(|j| rotate(&q, &FRAME[j])[i]));
        let back = quaternion_of(&r);
        for c in 0..4 {
            assert!((back[c] - q[c]).abs() < 1e-15);
        }
    }
}
