fn main() {
    let pts = petal_benches::uniform(1_000_000, 1);
    for _ in 0..3 { let t = std::time::Instant::now(); let m = petal_mesh::Mesh::delaunay(&pts).unwrap().mesh; println!("{:?} {}", t.elapsed(), m.triangle_count()); }
}
