use redimu::analyses::accuracy::*;
use redimu::array::systems::*;
fn main() {
    for name in SYSTEM_NAMES {
        let a = system(name).unwrap();
        println!(
            "{name}: n={} param={} tower depth {} H={}",
            a.n(),
            a.is_parametric(),
            a.tower.depth(),
            a.h
        );
        if SKEWED_NAMES.contains(name) {
            println!("  table2 diffs: {:?}", table2_differences(name).unwrap());
        }
        for m in 0..=a.n() - 3 {
            let t = std::time::Instant::now();
            match er2(&a.h, m) {
                Ok(e) => println!(
                    "  m={m}: {}  ({:?})",
                    as_rational_function(&e, "E_R²")
                        .map(|f| f.to_string())
                        .unwrap_or_else(|e| e.to_string()),
                    t.elapsed()
                ),
                Err(e) => println!("  m={m}: {e}"),
            }
        }
    }
}
