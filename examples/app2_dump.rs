fn main() {
    for (id, f) in redimu::claims::app2::checkers() {
        match f() {
            Ok(r) => println!("{id:18} {:12} {}", r.verdict.as_str(), r.summary),
            Err(e) => println!("{id:18} ERROR {e}"),
        }
    }
}
