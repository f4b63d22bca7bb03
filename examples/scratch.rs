use redimu::analyses::accuracy_report::*;
use redimu::array::systems::*;
fn main() {
    for name in SYSTEM_NAMES {
        let a = system(name).unwrap();
        let t = std::time::Instant::now();
        let r = accuracy(&a).unwrap();
        println!("{name} ({:?})", t.elapsed());
        for b in &r.by_failures {
            println!(
                "  m={} er2={} min={:?} min_er={} sing={:?} float={:?}",
                b.m,
                b.er2.as_ref().map(|f| f.to_string()).unwrap_or("-".into()),
                b.minimum.as_ref().map(|m| m
                    .minimizers
                    .iter()
                    .map(|u| format!("{u} ({:.4}°)", redimu::analyses::minimize::alpha_deg(u)))
                    .collect::<Vec<_>>()),
                b.min_er
                    .as_ref()
                    .map(|x| x.to_string())
                    .unwrap_or("-".into()),
                b.singular
                    .iter()
                    .map(|s| (s.u.to_string(), s.alpha_deg, s.sets.clone()))
                    .collect::<Vec<_>>(),
                b.float.as_ref().map(|f| (f.points, f.max_rel_diff))
            );
        }
    }
}
