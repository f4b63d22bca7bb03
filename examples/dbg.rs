use redimu::algebra::*;
fn main() {
    let f = expr::eval_ratfunc_q(&parse("(2*u - 14/5)/(u^2 - u)").unwrap(), "u").unwrap();
    let p: Poly<Q> = Poly::new(vec![Q::int(7), Q::int(-14), Q::int(5)]);
    let r = RealAlg::roots_of(&p).unwrap();
    println!("theta {} = {}", r[0], r[0].to_f64());
    let u = r[0].to_f64();
    println!("f(theta) f64 = {}", (2.0 * u - 2.8) / (u * u - u));
    let (n, d) = (f.numer(), f.denom());
    let mut ys = vec![];
    let mut vs = vec![];
    for j in 0..=2i64 {
        let y = Q::int(j);
        let g = n.clone() - &d.scale(&y);
        ys.push(y);
        vs.push(resultant::resultant(&g, &p));
    }
    println!(
        "vs {:?}",
        vs.iter().map(|v| v.to_string()).collect::<Vec<_>>()
    );
    let rr = resultant::interpolate(&ys, &vs).unwrap();
    println!("R = {}", rr);
    for c in RealAlg::roots_of(&rr).unwrap() {
        println!("cand {c} {} {:?}", c.to_f64(), c.interval());
    }
    let iv = r[0].interval();
    println!("theta iv {iv}");
    let e = algebraic_eval::enclose_poly(n, &interval::Interval::new(iv.lo.clone(), iv.hi.clone()))
        .div(&algebraic_eval::enclose_poly(
            d,
            &interval::Interval::new(iv.lo.clone(), iv.hi.clone()),
        ));
    println!("enc {:?}", e);
    match r[0].eval_ratfunc(&f) {
        Ok(v) => println!("v = {v} {}", v.to_f64()),
        Err(e) => println!("err {e}"),
    }
}
#[allow(dead_code)]
fn extra() {}
