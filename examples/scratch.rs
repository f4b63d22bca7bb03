use redimu::algebra::*;
use redimu::analyses::accuracy::*;
fn rows(t: &mut Tower, r: &[[&str; 3]]) -> Matrix<AlphaPoly<Surd>> {
    Matrix::from_rows(r.iter().map(|row| row.iter().map(|e| {
        let a = parse_alpha(e, t).unwrap();
        a.map(|f| f.numer().clone())
    }).collect()).collect())
}
fn main() {
    let mut t = Tower::new();
    let h = rows(&mut t, &[["1","0","0"],["0","1","0"],["0","0","1"],["sqrt(2)/2*s","sqrt(2)/2*s","c"]]);
    for m in 0..2 {
        let start = std::time::Instant::now();
        let e = er2(&h, m).unwrap();
        println!("4S-1 m={m}: {}  {:?}", as_rational_function(&e, "E_R²").unwrap(), start.elapsed());
    }
    let mut t = Tower::new();
    let h = rows(&mut t, &[["s","0","c"],["s*(sqrt(5)-1)/4","s*sqrt((5+sqrt(5))/8)","c"],["-s*(1+sqrt(5))/4","s*sqrt((5-sqrt(5))/8)","c"],["-s*(1+sqrt(5))/4","-s*sqrt((5-sqrt(5))/8)","c"],["s*(sqrt(5)-1)/4","-s*sqrt((5+sqrt(5))/8)","c"]]);
    println!("tower depth {}", t.depth());
    for m in 0..3 {
        let start = std::time::Instant::now();
        let e = er2(&h, m).unwrap();
        println!("5S m={m}: {}  {:?}", as_rational_function(&e, "E_R²").unwrap(), start.elapsed());
    }
    let mut t = Tower::new();
    let h = rows(&mut t, &[["s","0","c"],["-s","0","c"],["c","s","0"],["c","-s","0"],["0","c","s"],["0","c","-s"]]);
    for m in 0..4 {
        let start = std::time::Instant::now();
        let e = er2(&h, m).unwrap();
        println!("6S m={m}: {}  {:?}", as_rational_function(&e, "E_R²").unwrap(), start.elapsed());
    }
}
