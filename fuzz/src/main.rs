//! `petal-fuzz [--seconds N] [--seed S] [--target ops|polygon|readers|refine|serve|all]`:
//! runs the fuzzers for about N seconds (split evenly between the targets)
//! and prints what they did; a finding is printed as a fixture and ends the
//! run with a non-zero exit.

use std::process::ExitCode;
use std::time::{Duration, Instant};

use petal_fuzz::rng::Rng;
use petal_fuzz::{ops, polygon, readers, refine, serve};

#[global_allocator]
static ALLOC: petal_fuzz::CountingAlloc = petal_fuzz::CountingAlloc;

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let mut seconds = 60.0f64;
    let mut seed: u64 = std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .map(|d| d.as_nanos() as u64)
        .unwrap_or(1);
    let mut target = "all".to_string();
    let mut i = 0;
    while i < args.len() {
        let value = args.get(i + 1).cloned().unwrap_or_default();
        match args[i].as_str() {
            "--seconds" => seconds = value.parse().unwrap_or(seconds),
            "--seed" => seed = value.parse().unwrap_or(seed),
            "--target" => target = value,
            other => {
                eprintln!("petal-fuzz: unknown argument `{other}`");
                return ExitCode::FAILURE;
            }
        }
        i += 2;
    }
    let targets: Vec<&str> = match target.as_str() {
        "all" => vec!["ops", "polygon", "readers", "refine", "serve"],
        t => vec![t],
    };
    let share = Duration::from_secs_f64(seconds / targets.len() as f64);
    println!("petal-fuzz: seed {seed}, {seconds} s");
    let mut failed = 0;
    for t in targets {
        let deadline = Instant::now() + share;
        let started = Instant::now();
        let mut rng = Rng::new(seed);
        let result = match t {
            "ops" => fuzz_ops(&mut rng, deadline),
            "polygon" => fuzz_polygon(&mut rng, deadline),
            "readers" => fuzz_readers(&mut rng, deadline),
            "refine" => fuzz_refine(&mut rng, deadline),
            "serve" => fuzz_serve(&mut rng, deadline),
            other => Err(format!("no target `{other}`")),
        };
        let secs = started.elapsed().as_secs_f64();
        match result {
            Ok(line) => println!("{t}: {line} in {secs:.1} s: no finding"),
            Err(finding) => {
                failed += 1;
                println!("{t}: FINDING after {secs:.1} s (seed {seed}):\n{finding}");
            }
        }
    }
    if failed == 0 {
        ExitCode::SUCCESS
    } else {
        ExitCode::FAILURE
    }
}

fn fuzz_ops(rng: &mut Rng, deadline: Instant) -> Result<String, String> {
    let mut total = ops::Stats::default();
    while Instant::now() < deadline {
        match ops::run_random(rng) {
            Ok(s) => {
                total.cases += s.cases;
                total.operations += s.operations;
                total.done += s.done;
                total.refused += s.refused;
                for (k, v) in s.reasons {
                    *total.reasons.entry(k).or_default() += v;
                }
            }
            Err(f) => {
                let shrunk = shrink(f);
                return Err(format!(
                    "# {} (step {})\n{}",
                    shrunk.message.replace('\n', " "),
                    shrunk.step,
                    shrunk.case.to_text()
                ));
            }
        }
    }
    let mut reasons: Vec<_> = total.reasons.iter().collect();
    reasons.sort_by(|a, b| b.1.cmp(a.1));
    let top: Vec<String> = reasons
        .iter()
        .take(6)
        .map(|(k, v)| format!("{k} {v}"))
        .collect();
    Ok(format!(
        "{} cases, {} operations ({} done, {} refused: {})",
        total.cases,
        total.operations,
        total.done,
        total.refused,
        top.join(", ")
    ))
}

/// Drops operations from the end and one at a time while the case still
/// fails, so that a finding prints small.
fn shrink(mut f: Box<ops::Finding>) -> Box<ops::Finding> {
    f.case.ops.truncate(f.step);
    let mut i = 0;
    while i < f.case.ops.len() {
        let mut trial = f.case.clone();
        trial.ops.remove(i);
        match ops::run_case(&trial) {
            Err(g) => {
                f = Box::new(ops::Finding {
                    step: g.step,
                    message: g.message,
                    case: trial,
                })
            }
            Ok(_) => i += 1,
        }
    }
    f
}

fn fuzz_polygon(rng: &mut Rng, deadline: Instant) -> Result<String, String> {
    let (mut shapes, mut calls) = (0u64, 0u64);
    while Instant::now() < deadline {
        let shape = polygon::random_shape(rng);
        calls += polygon::run_shape(rng, &shape)?;
        shapes += 1;
    }
    Ok(format!("{shapes} polygons, {calls} calls"))
}

fn fuzz_readers(rng: &mut Rng, deadline: Instant) -> Result<String, String> {
    let mut inputs = 0u64;
    while Instant::now() < deadline {
        inputs += readers::run_one(rng)?;
    }
    Ok(format!("{inputs} inputs"))
}

fn fuzz_refine(rng: &mut Rng, deadline: Instant) -> Result<String, String> {
    let (mut cases, mut steiner) = (0u64, 0usize);
    while Instant::now() < deadline {
        steiner += refine::run_one(rng)?;
        cases += 1;
    }
    Ok(format!("{cases} refinements, {steiner} Steiner points"))
}

fn fuzz_serve(rng: &mut Rng, deadline: Instant) -> Result<String, String> {
    let (mut sessions, mut requests) = (0u64, 0u64);
    while Instant::now() < deadline {
        requests += serve::run_one(rng)?;
        sessions += 1;
    }
    Ok(format!("{sessions} sessions, {requests} requests"))
}
