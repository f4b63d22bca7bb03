fn main() {
    let only = std::env::args().nth(1);
    for (id, f) in redimu::claims::app2::checkers() {
        if only.as_deref().is_some_and(|o| o != id) {
            continue;
        }
        match f() {
            Ok(r) => println!("{}", serde_json::to_string(&r.to_json()).unwrap()),
            Err(e) => println!("{id:18} ERROR {e}"),
        }
    }
}
