use redimu::algebra::budget::ratfunc_q_size;
use redimu::algebra::{Alpha, Field, RatFunc, Ring, Surd};
use redimu::analyses::accuracy::GramRing;
use redimu::analyses::accuracy_report::{weighted_gram_parts, TowerForm, Weights};
use redimu::analyses::minimize::minimize_unit;
use redimu::array::failure_sets::{binomial, combinations, survivors};
use std::time::Instant;

fn main() {
    let path = std::env::args().nth(1).unwrap();
    let arr = redimu::array::file::read(std::path::Path::new(&path)).unwrap();
    let e = arr.exact.as_ref().unwrap();
    let unit = e.weights.iter().all(|w| w == &Surd::one());
    let w = Weights {
        gram: &e.weights,
        sigma_f64: &arr.sigma_f64,
    };
    let w = (!unit).then_some(w);
    let n = e.array.n();
    for m in 0..=n - 3 {
        let t = Instant::now();
        let mut sum: Alpha<Surd> = Alpha::zero();
        for failed in combinations(n, m) {
            let (det, adj) = weighted_gram_parts(&e.array, &survivors(n, &failed), w);
            if det.is_zero() {
                continue;
            }
            sum = sum + &(adj.trace().to_frac() * &det.to_frac().inv().unwrap());
        }
        let mean = sum.div(&Alpha::from_int(binomial(n, m) as i64)).unwrap();
        let ts = t.elapsed().as_secs_f64();
        let f: RatFunc<_> = match TowerForm::classify(mean) {
            Ok(f) => f,
            Err(_) => {
                println!("m={m} tower");
                continue;
            }
        };
        let z = ratfunc_q_size(&f);
        if std::env::var("STEPS").is_ok() && z.degree > 0 {
            steps(&f);
        }
        let t = Instant::now();
        let mm = minimize_unit(&f).unwrap();
        let v = mm.constant.clone().or_else(|| mm.min_value.clone());
        let _ = v.map(|v| v.sqrt()).transpose().unwrap();
        let tm = t.elapsed().as_secs_f64();
        println!(
            "m={m} deg={} bits={} crit={} dn_deg={:?} sums={ts:.3}s min={tm:.3}s units={}",
            z.degree,
            z.bits,
            mm.critical.len(),
            mm.derivative_numerator.degree(),
            z.bits * (z.degree as u64 + 1).pow(2)
        );
    }
}

#[allow(dead_code)]
pub fn steps(f: &RatFunc<redimu::algebra::Q>) {
    use num_rational::BigRational;
    use num_traits::{One, Zero};
    let t = Instant::now();
    let dn = f.derivative().numer().clone();
    let sf = dn.squarefree_part();
    println!("  sqfree {:.3}s", t.elapsed().as_secs_f64());
    let t = Instant::now();
    let seq = sf.sturm_sequence();
    println!("  sturm {:.3}s", t.elapsed().as_secs_f64());
    let t = Instant::now();
    let ivs = sf.isolate_real_roots().unwrap();
    println!(
        "  isolate {} {:.3}s; sturm len {}",
        ivs.len(),
        t.elapsed().as_secs_f64(),
        seq.len()
    );
    let t = Instant::now();
    let rs =
        redimu::algebra::RealAlg::roots_between(&dn, &BigRational::zero(), &BigRational::one())
            .unwrap();
    println!(
        "  roots of f' in (0,1): {} in {:.3}s",
        rs.len(),
        t.elapsed().as_secs_f64()
    );
    for r in &rs {
        let t = Instant::now();
        let v = r.eval_ratfunc(f).unwrap();
        let te = t.elapsed().as_secs_f64();
        let t = Instant::now();
        let s = v.sqrt().unwrap();
        println!(
            "  root deg {} minimal {}: value deg {} in {te:.3}s, sqrt deg {} in {:.3}s",
            r.degree(),
            r.is_minimal(),
            v.degree(),
            s.degree(),
            t.elapsed().as_secs_f64()
        );
    }
}
