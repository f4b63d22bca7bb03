use redimu::algebra::*;
fn main() {
    let p: Poly<Q> = Poly::new(vec![Q::frac(-14,5), Q::frac(28,5), Q::int(-2)]);
    let ivs = p.isolate_real_roots().unwrap();
    for iv in &ivs { println!("iv {iv}"); }
    let r = RealAlg::roots_of(&p).unwrap();
    for x in &r { println!("root {x} {:?} {}", x.interval(), x.to_f64()); }
    let zero = RealAlg::from_rational(&num_rational::BigRational::from_integer(0.into()));
    for x in &r { println!("cmp0 {:?}", x.cmp(&zero)); }
}
