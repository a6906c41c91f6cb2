//! One run of each refinement bench input through petal, Triangle 1.6
//! (`triangle-rs`) and spade: Steiner points, smallest angle and time,
//! side by side. `petal` is the CLI's `-q` (off-centres and aCute's
//! relocation), `acute` its `--method acute`, `unmoved` the off-centres
//! with `--no-relocate` (Triangle's algorithm).
//! `cargo run --release -p petal-benches --example refine_compare [filter]`.
//! criterion's `refine` groups are the measurement of record for time.
//!
//! `refine_compare --memory [filter]`: peak resident memory per output
//! triangle, each engine in a process of its own (this program run again
//! with `--one ENGINE CASE`): the input is made, the peak is reset
//! (`/proc/self/clear_refs`), the engine runs, and the growth of the peak
//! over the resident size before the run is divided by the triangles. The
//! last column leaves out the file-backed pages first read during the run
//! (the engine's code: on the inputs of a few hundred triangles, most of
//! the peak), so it compares the data alone.

#[path = "../benches/refine_inputs.rs"]
mod refine_inputs;

use refine_inputs::{
    cases_named, petal_acute_run, petal_refine_run, petal_unmoved_run, spade_refine,
    triangle_refine, Case, Outcome,
};
use std::time::Instant;

const ENGINES: [&str; 5] = ["petal", "triangle", "spade", "acute", "unmoved"];

fn run(engine: &str, case: &Case) -> Outcome {
    match engine {
        "petal" => petal_refine_run(case),
        "triangle" => triangle_refine(case),
        "acute" => petal_acute_run(case),
        "unmoved" => petal_unmoved_run(case),
        _ => spade_refine(case),
    }
}

/// A field of /proc/self/status, in bytes.
fn status_bytes(field: &str) -> Option<u64> {
    let status = std::fs::read_to_string("/proc/self/status").ok()?;
    let line = status.lines().find(|l| l.starts_with(field))?;
    let kb: u64 = line.split_whitespace().nth(1)?.parse().ok()?;
    Some(kb * 1024)
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    match args.first().map(String::as_str) {
        Some("--one") => {
            let (engine, name) = (&args[1], &args[2]);
            let case = cases_named(name)
                .into_iter()
                .find(|c| c.name == name.as_str())
                .expect("a case");
            // Resets VmHWM to the current resident size (Linux).
            std::fs::write("/proc/self/clear_refs", "5").expect("clear_refs");
            let before = status_bytes("VmRSS:").expect("VmRSS");
            let file_before = status_bytes("RssFile:").expect("RssFile");
            let out = run(engine, &case);
            let peak = status_bytes("VmHWM:").expect("VmHWM");
            // File-backed pages first read during the run: the engine's
            // code and constants, not its data (most of a small run's peak).
            let file_after = status_bytes("RssFile:").expect("RssFile");
            println!(
                "{} {} {} {}",
                peak.saturating_sub(before),
                out.triangles,
                out.steiner,
                file_after.saturating_sub(file_before)
            );
        }
        Some("--memory") => memory(args.get(1).map_or("", String::as_str)),
        _ => timing(args.first().map_or("", String::as_str)),
    }
}

fn memory(only: &str) {
    let me = std::env::current_exe().expect("this program");
    println!(
        "{:<22} {:>28} {:>28} {:>28} {:>28}",
        "case", "petal", "triangle", "spade", "petal acute"
    );
    for case in &cases_named(only) {
        let mut line = format!("{:<22}", case.name);
        let mut per = Vec::new();
        let mut data = Vec::new();
        // The memory table keeps to the CLI's rules, Triangle, spade and
        // aCute.
        for engine in &ENGINES[..4] {
            if *engine == "spade" && !case.spade {
                per.push(0.0);
                data.push(0.0);
                line.push_str(&format!(" {:>28}", "-"));
                continue;
            }
            let (bytes, triangles, data_bytes) = least_of_runs(&me, engine, case.name);
            per.push(bytes / triangles.max(1.0));
            data.push(data_bytes / triangles.max(1.0));
            line.push_str(&format!(
                " {:>9.1} MiB {:>6.0} B/tri",
                bytes / 1048576.0,
                bytes / triangles.max(1.0)
            ));
        }
        line.push_str(&format!(
            "  petal/Triangle {:.2}, without code pages {:.2}",
            per[0] / per[1],
            data[0] / data[1]
        ));
        println!("{line}");
    }
}

/// One engine on one case in processes of its own: the peak's growth, the
/// output triangles, and the growth less the code pages first read. Each
/// the least of five runs when the output is small (a few dozen pages,
/// where the kernel's fault-around of file pages alone varies by a third
/// from run to run), else of one run.
fn least_of_runs(me: &std::path::Path, engine: &str, case: &str) -> (f64, f64, f64) {
    let once = || {
        let out = std::process::Command::new(me)
            .args(["--one", engine, case])
            .output()
            .expect("a run");
        let v: Vec<f64> = String::from_utf8_lossy(&out.stdout)
            .split_whitespace()
            .filter_map(|x| x.parse().ok())
            .collect();
        let (peak, triangles) = (
            v.first().copied().unwrap_or(0.0),
            v.get(1).copied().unwrap_or(1.0),
        );
        let code = v.get(3).copied().unwrap_or(0.0);
        (peak, triangles, (peak - code).max(0.0))
    };
    let first = once();
    let runs = if first.1 < 10_000.0 { 5 } else { 1 };
    (1..runs).map(|_| once()).fold(first, |least, run| {
        (least.0.min(run.0), least.1, least.2.min(run.2))
    })
}

fn timing(only: &str) {
    for case in cases_named(only) {
        let mut line = format!("{:<22}", case.name);
        let mut times = Vec::new();
        let mut steiner = Vec::new();
        for engine in ENGINES {
            if engine == "spade" && !case.spade {
                times.push(0.0);
                steiner.push(0.0);
                line.push_str(&format!(" | {engine}: not run"));
                continue;
            }
            let t = Instant::now();
            let o = run(engine, &case);
            let s = t.elapsed().as_secs_f64();
            times.push(s);
            steiner.push(o.steiner as f64);
            line.push_str(&format!(
                " | {engine}: {:>7} Steiner, {:>8} triangles, min angle {:6.2}, {:7.3} s",
                o.steiner, o.triangles, o.min_angle, s
            ));
        }
        line.push_str(&format!(
            " | petal/Triangle time {:.2}, Steiner {:.2} | acute/Triangle time {:.2}, Steiner {:.2} | unmoved/Triangle time {:.2}, Steiner {:.2}",
            times[0] / times[1],
            steiner[0] / steiner[1].max(1.0),
            times[3] / times[1],
            steiner[3] / steiner[1].max(1.0),
            times[4] / times[1],
            steiner[4] / steiner[1].max(1.0)
        ));
        println!("{line}");
    }
}
