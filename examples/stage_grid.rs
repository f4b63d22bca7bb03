use num_bigint::BigInt;
use num_rational::BigRational;
use num_traits::{One, Zero};
use rand::{RngExt, SeedableRng};
use redimu::algebra::budget::rational_bits;
use redimu::algebra::{Poly, RatFunc, RealAlg, Q};
use std::time::Instant;

fn random_int(rng: &mut rand_pcg::Pcg64Mcg, bits: u64) -> BigInt {
    let mut x = BigInt::from(1);
    for _ in 1..bits {
        x = (x << 1usize) + BigInt::from(rng.random_range(0..2u8));
    }
    x
}
fn random_poly(rng: &mut rand_pcg::Pcg64Mcg, degree: usize, bits: u64) -> Poly<Q> {
    Poly::new(
        (0..=degree)
            .map(|_| Q(random_int(rng, bits).into()))
            .collect(),
    )
}
fn pbits(p: &Poly<Q>) -> u64 {
    p.coeffs()
        .iter()
        .map(|c| rational_bits(&c.0))
        .max()
        .unwrap_or(0)
}
fn main() {
    for &d in &[2usize, 4, 6, 8] {
        for &b in &[8u64, 32, 128, 512] {
            let mut rng = rand_pcg::Pcg64Mcg::seed_from_u64(296 + d as u64 * 1000 + b);
            let n = random_poly(&mut rng, d, b);
            let den = random_poly(&mut rng, d - 2, b) * &Poly::from_ints(&[0, 1, -1]);
            let f = RatFunc::new(n, den).unwrap();
            let dn = f.derivative().numer().clone();
            let t = Instant::now();
            let rs =
                RealAlg::roots_between(&dn, &BigRational::zero(), &BigRational::one()).unwrap();
            let t1 = t.elapsed().as_secs_f64();
            let mut line = format!(
                "d={d} b={b} | dn deg {} bits {} : {t1:.3}s",
                dn.degree().unwrap(),
                pbits(&dn)
            );
            let mut tot = t1;
            for r in &rs {
                let t = Instant::now();
                let v = r.eval_ratfunc(&f).unwrap();
                let t2 = t.elapsed().as_secs_f64();
                let t = Instant::now();
                let _s = v.sqrt().unwrap();
                let t3 = t.elapsed().as_secs_f64();
                tot += t2 + t3;
                line += &format!(
                    " | root deg {} bits {} eval {t2:.3}s -> value deg {} bits {} sqrt {t3:.3}s",
                    r.degree(),
                    pbits(r.poly()),
                    v.degree(),
                    pbits(v.poly())
                );
            }
            println!("{line} | total {tot:.3}");
            if tot > 15.0 {
                break;
            }
        }
    }
}
