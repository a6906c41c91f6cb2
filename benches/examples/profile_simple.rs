use petal_benches::star_polygon;
fn main() {
    let n: usize = std::env::args()
        .nth(1)
        .and_then(|a| a.parse().ok())
        .unwrap_or(1_000_000);
    let reps: usize = std::env::args()
        .nth(2)
        .and_then(|a| a.parse().ok())
        .unwrap_or(5);
    let p = star_polygon(n, 16);
    let mut best = f64::MAX;
    for _ in 0..reps {
        let t = std::time::Instant::now();
        std::hint::black_box(petal_polygon::check_simple(&p).is_ok());
        best = best.min(t.elapsed().as_secs_f64() * 1e9 / n as f64);
    }
    println!("{n}: best {best:.0} ns/vertex");
}
