use redimu::analyses::parity::{report, At};
fn main() {
    let args: Vec<String> = std::env::args().collect();
    let at = match args.get(2) {
        Some(u) => At::U(u.clone()),
        None => At::Generic,
    };
    let t = std::time::Instant::now();
    match report(&args[1], at) {
        Ok(r) => println!("{}", redimu::outputs::parity::human(&r)),
        Err(e) => println!("ERR {e}"),
    }
    eprintln!("{:?}", t.elapsed());
}
