use petal_benches::uniform;
use petal_mesh::Mesh;
fn main() {
    let n: usize = std::env::args()
        .nth(1)
        .and_then(|a| a.parse().ok())
        .unwrap_or(100_000);
    let reps: usize = std::env::args()
        .nth(2)
        .and_then(|a| a.parse().ok())
        .unwrap_or(20);
    let pts = uniform(n, 1);
    let mut best = f64::MAX;
    for _ in 0..reps {
        let t = std::time::Instant::now();
        let m = Mesh::delaunay(&pts).unwrap().mesh;
        best = best.min(t.elapsed().as_secs_f64() * 1e3);
        std::hint::black_box(m);
    }
    println!("{n}: best {best:.2} ms");
}
