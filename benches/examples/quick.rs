fn main() {
    use std::time::Instant;
    for (name, pts) in [("uniform1e6", petal_benches::uniform(1_000_000, 1)), ("circle1e5", petal_benches::circle(100_000)), ("grid", petal_benches::grid(316)), ("clustered", petal_benches::clustered(100_000, 7))] {
        let t = Instant::now();
        let m = petal_mesh::Mesh::delaunay(&pts).unwrap().mesh;
        let tp = t.elapsed();
        let dl: Vec<delaunator::Point> = pts.iter().map(|p| delaunator::Point { x: p.x, y: p.y }).collect();
        let t = Instant::now();
        let d = delaunator::triangulate(&dl);
        let td = t.elapsed();
        let sp: Vec<spade::Point2<f64>> = pts.iter().map(|p| spade::Point2::new(p.x, p.y)).collect();
        let t = Instant::now();
        let s = <spade::DelaunayTriangulation<spade::Point2<f64>>>::bulk_load(sp).unwrap();
        let ts = t.elapsed();
        use spade::Triangulation;
        println!("{name}: petal {:?} ({}) delaunator {:?} ({}) spade {:?} ({})", tp, m.triangle_count(), td, d.triangles.len()/3, ts, s.num_inner_faces());
    }
}
