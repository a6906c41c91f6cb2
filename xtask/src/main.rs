//! Project tasks: `cargo xtask test` (installing Debian's chromium for the
//! browser tests when it is missing), `cargo xtask bench`, `cargo xtask
//! review`, `cargo xtask fuzz`.
//!
//! No dependencies: it runs cargo and reads criterion's JSON estimates with a
//! few lines of string handling.

use std::path::{Path, PathBuf};
use std::process::{Command, ExitCode};

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .expect("xtask lives in the workspace root")
        .to_path_buf()
}

fn cargo(args: &[&str]) -> Result<(), String> {
    cargo_with(args, &[("INSTA_UPDATE", "no")])
}

/// `cargo` with extra environment variables.
fn cargo_with(args: &[&str], env: &[(&str, &str)]) -> Result<(), String> {
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    eprintln!("$ cargo {}", args.join(" "));
    let status = Command::new(&cargo)
        .args(args)
        .envs(env.iter().copied())
        .current_dir(root())
        .status()
        .map_err(|e| format!("could not run cargo: {e}"))?;
    if status.success() {
        Ok(())
    } else {
        Err(format!("`cargo {}` failed", args.join(" ")))
    }
}

/// Test counts summed over the `test result:` lines cargo's harness prints.
#[derive(Default)]
struct Tally {
    passed: u64,
    failed: u64,
}

impl Tally {
    fn add_line(&mut self, line: &str) {
        let Some(rest) = line.trim().strip_prefix("test result: ") else {
            return;
        };
        let count = |word: &str| {
            rest.split(';')
                .find_map(|part| {
                    part.trim()
                        .strip_suffix(word)?
                        .trim()
                        .rsplit(' ')
                        .next()?
                        .parse::<u64>()
                        .ok()
                })
                .unwrap_or(0)
        };
        self.passed += count("passed");
        self.failed += count("failed");
    }
}

/// `cargo` with its standard output echoed line by line and tallied.
fn cargo_tests(args: &[&str], tally: &mut Tally) -> Result<(), String> {
    use std::io::{BufRead, BufReader};
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    eprintln!("$ cargo {}", args.join(" "));
    let mut child = Command::new(&cargo)
        .args(args)
        .current_dir(root())
        .env("INSTA_UPDATE", "no")
        .stdout(std::process::Stdio::piped())
        .spawn()
        .map_err(|e| format!("could not run cargo: {e}"))?;
    if let Some(stdout) = child.stdout.take() {
        for line in BufReader::new(stdout).lines().map_while(Result::ok) {
            println!("{line}");
            tally.add_line(&line);
        }
    }
    let status = child.wait().map_err(|e| e.to_string())?;
    if status.success() {
        Ok(())
    } else {
        Err(format!("`cargo {}` failed", args.join(" ")))
    }
}

fn test() -> Result<(), String> {
    let mut tally = Tally::default();
    let result = run_tests(&mut tally);
    // One closing line for the whole run, as CI reads it.
    let failed = tally.failed + u64::from(result.is_err() && tally.failed == 0);
    println!("{} passed, {} failed", tally.passed, failed);
    result
}

/// The browser tests drive Debian's chromium through chromedriver; on a
/// machine without them (a fresh CI machine) they are installed first.
fn ensure_browser() -> Result<(), String> {
    let have = |p: &str| Path::new(p).exists();
    let driver =
        std::env::var("PETAL_CHROMEDRIVER").unwrap_or_else(|_| "/usr/bin/chromedriver".into());
    let chromium = std::env::var("PETAL_CHROMIUM").unwrap_or_else(|_| "/usr/bin/chromium".into());
    if have(&driver) && have(&chromium) {
        return Ok(());
    }
    eprintln!("$ apt-get install chromium chromium-driver (for the browser tests)");
    let install = || {
        Command::new("apt-get")
            .args([
                "install",
                "-y",
                "--no-install-recommends",
                "chromium",
                "chromium-driver",
            ])
            .env("DEBIAN_FRONTEND", "noninteractive")
            .status()
            .map(|s| s.success())
            .unwrap_or(false)
    };
    let ok = install()
        || (Command::new("apt-get")
            .arg("update")
            .status()
            .map(|s| s.success())
            .unwrap_or(false)
            && install());
    if ok && have(&driver) && have(&chromium) {
        Ok(())
    } else {
        Err(format!(
            "the browser tests need {chromium} and {driver}: install Debian's chromium and \
             chromium-driver (as root: apt-get install chromium chromium-driver), or set \
             PETAL_CHROMIUM and PETAL_CHROMEDRIVER"
        ))
    }
}

fn run_tests(tally: &mut Tally) -> Result<(), String> {
    ensure_browser()?;
    cargo(&["fmt", "--all", "--", "--check"])?;
    cargo(&[
        "clippy",
        "--workspace",
        "--all-targets",
        "--",
        "-D",
        "warnings",
    ])?;
    // INSTA_UPDATE=no (set by `cargo`) makes a snapshot mismatch fail the run
    // instead of writing a .snap.new file.
    cargo_tests(&["test", "--workspace", "--all-targets"], tally)?;
    cargo_tests(&["test", "--workspace", "--doc"], tally)?;
    // The API documentation builds without a warning (broken or private
    // links; missing docs already fail the clippy step above, which denies
    // each crate's `warn(missing_docs)`).
    cargo_with(
        &["doc", "--workspace", "--no-deps"],
        &[("RUSTDOCFLAGS", "-D warnings")],
    )?;
    // The fuzzers for about a minute, with a fixed seed so that CI runs
    // the same cases every time (PETAL_FUZZ_SEED picks others).
    let seed = std::env::var("PETAL_FUZZ_SEED").unwrap_or_else(|_| "20261218".into());
    fuzz_run(&["--seconds", "60", "--seed", &seed], tally)
}

/// `cargo run` of the fuzzers in the fuzz profile; each target's closing
/// line counts as one test.
fn fuzz_run(args: &[&str], tally: &mut Tally) -> Result<(), String> {
    use std::io::{BufRead, BufReader};
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let mut all = vec!["run", "--profile", "fuzz", "-q", "-p", "petal-fuzz", "--"];
    all.extend_from_slice(args);
    eprintln!("$ cargo {}", all.join(" "));
    let mut child = Command::new(&cargo)
        .args(&all)
        .current_dir(root())
        .stdout(std::process::Stdio::piped())
        .spawn()
        .map_err(|e| format!("could not run cargo: {e}"))?;
    if let Some(stdout) = child.stdout.take() {
        for line in BufReader::new(stdout).lines().map_while(Result::ok) {
            println!("{line}");
            if line.ends_with(": no finding") {
                tally.passed += 1;
            } else if line.contains(": FINDING after") {
                tally.failed += 1;
            }
        }
    }
    let status = child.wait().map_err(|e| e.to_string())?;
    if status.success() {
        Ok(())
    } else {
        Err("the fuzzers found a defect (printed above as a fixture for tests/fixtures/)".into())
    }
}

/// `cargo xtask fuzz [--seconds N] [--seed S] [--target T]`.
fn fuzz(extra: &[String]) -> Result<(), String> {
    let args: Vec<&str> = extra.iter().map(String::as_str).collect();
    let mut tally = Tally::default();
    let result = fuzz_run(&args, &mut tally);
    println!("{} passed, {} failed", tally.passed, tally.failed);
    result
}

/// `cargo xtask review [--html]`: `cargo insta review`, or with `--html` a
/// page with every changed SVG snapshot old and new side by side.
fn review(extra: &[String]) -> Result<(), String> {
    if extra.iter().any(|a| a == "--html") {
        return review_html();
    }
    let has = Command::new("cargo")
        .args(["insta", "--version"])
        .output()
        .map(|o| o.status.success())
        .unwrap_or(false);
    if !has {
        return Err(
            "cargo-insta is not installed: `cargo install cargo-insta`, then `cargo xtask review`"
                .into(),
        );
    }
    let status = Command::new("cargo")
        .args(["insta", "review", "--workspace"])
        .current_dir(root())
        .status()
        .map_err(|e| e.to_string())?;
    status
        .success()
        .then_some(())
        .ok_or_else(|| "cargo insta review failed".into())
}

/// The SVG snapshots that changed: each pending `.snap.new` against its
/// `.snap`, and each `.snap` changed in the working tree against the last
/// commit's. Writes `target/review/index.html` and prints its path.
fn review_html() -> Result<(), String> {
    let root = root();
    let mut pairs: Vec<(String, String, String)> = Vec::new();
    let mut snaps = Vec::new();
    find_snapshots(&root.join("crates"), &mut snaps);
    find_snapshots(&root.join("fuzz"), &mut snaps);
    for path in &snaps {
        let name = path
            .strip_prefix(&root)
            .unwrap_or(path)
            .display()
            .to_string();
        if let Some(accepted) = name.strip_suffix(".new") {
            let old = std::fs::read_to_string(root.join(accepted)).unwrap_or_default();
            let new = std::fs::read_to_string(path).unwrap_or_default();
            pairs.push((accepted.to_string(), old, new));
        }
    }
    let changed = Command::new("git")
        .args(["diff", "--name-only", "HEAD", "--", "*.snap"])
        .current_dir(&root)
        .output()
        .map_err(|e| format!("could not run git: {e}"))?;
    for name in String::from_utf8_lossy(&changed.stdout).lines() {
        let old = Command::new("git")
            .args(["show", &format!("HEAD:{name}")])
            .current_dir(&root)
            .output()
            .map(|o| String::from_utf8_lossy(&o.stdout).into_owned())
            .unwrap_or_default();
        let new = std::fs::read_to_string(root.join(name)).unwrap_or_default();
        if !pairs.iter().any(|(n, _, _)| n == name) {
            pairs.push((name.to_string(), old, new));
        }
    }
    pairs.retain(|(_, old, new)| snapshot_svg(old).is_some() || snapshot_svg(new).is_some());
    pairs.sort();
    let mut html = String::from(
        "<!doctype html>\n<meta charset=\"utf-8\">\n<title>petal: changed SVG snapshots</title>\n\
         <style>body{font-family:sans-serif;margin:1em}td{vertical-align:top;padding:0 1em 1em 0}\
         svg{max-width:45vw;height:auto;border:1px solid #ccc}</style>\n",
    );
    html.push_str(&format!(
        "<h1>{} changed SVG snapshot(s)</h1>\n",
        pairs.len()
    ));
    for (name, old, new) in &pairs {
        let cell = |text: &str| snapshot_svg(text).unwrap_or("<p>(none)</p>").to_string();
        html.push_str(&format!(
            "<h2>{}</h2>\n<table><tr><th>old</th><th>new</th></tr><tr><td>{}</td><td>{}</td></tr></table>\n",
            name,
            cell(old),
            cell(new)
        ));
    }
    let dir = root.join("target/review");
    std::fs::create_dir_all(&dir).map_err(|e| e.to_string())?;
    let page = dir.join("index.html");
    std::fs::write(&page, html).map_err(|e| e.to_string())?;
    println!("{} ({} changed SVG snapshots)", page.display(), pairs.len());
    Ok(())
}

/// The `.snap` and `.snap.new` files under `dir`.
fn find_snapshots(dir: &Path, out: &mut Vec<PathBuf>) {
    let Ok(entries) = std::fs::read_dir(dir) else {
        return;
    };
    for e in entries.flatten() {
        let path = e.path();
        if path.is_dir() {
            if path.file_name().is_some_and(|n| n != "target") {
                find_snapshots(&path, out);
            }
        } else if path
            .file_name()
            .and_then(|n| n.to_str())
            .is_some_and(|n| n.ends_with(".snap") || n.ends_with(".snap.new"))
        {
            out.push(path);
        }
    }
}

/// The SVG document in a snapshot file (after insta's `---` header).
fn snapshot_svg(text: &str) -> Option<&str> {
    let start = text.find("<svg")?;
    let end = text.rfind("</svg>")? + "</svg>".len();
    (start < end).then(|| &text[start..end])
}

/// The median point estimate, in nanoseconds, from a criterion estimates.json.
fn median_ns(json: &str) -> Option<f64> {
    let at = json.find("\"median\"")?;
    let rest = &json[at..];
    let pe = rest.find("\"point_estimate\"")?;
    let num = rest[pe + "\"point_estimate\"".len()..].trim_start_matches([':', ' ']);
    let end = num.find([',', '}']).unwrap_or(num.len());
    num[..end].trim().parse().ok()
}

struct Row {
    group: String,
    function: String,
    input: String,
    ns: f64,
}

fn collect(dir: &Path, rows: &mut Vec<Row>) {
    let Ok(entries) = std::fs::read_dir(dir) else {
        return;
    };
    for e in entries.flatten() {
        let p = e.path();
        if p.is_dir() {
            if p.file_name().is_some_and(|n| n == "new") {
                if let Some(ns) = std::fs::read_to_string(p.join("estimates.json"))
                    .ok()
                    .and_then(|j| median_ns(&j))
                {
                    // target/criterion/<group>/<function>/<input>/new
                    let parts: Vec<String> = p
                        .ancestors()
                        .skip(1)
                        .take(3)
                        .map(|a| {
                            a.file_name()
                                .map(|n| n.to_string_lossy().into_owned())
                                .unwrap_or_default()
                        })
                        .collect();
                    if parts.len() == 3 {
                        rows.push(Row {
                            group: parts[2].clone(),
                            function: parts[1].clone(),
                            input: parts[0].clone(),
                            ns,
                        });
                    }
                }
            } else {
                collect(&p, rows);
            }
        }
    }
}

fn fmt_time(ns: f64) -> String {
    if ns >= 1e9 {
        format!("{:.3} s", ns / 1e9)
    } else if ns >= 1e6 {
        format!("{:.2} ms", ns / 1e6)
    } else if ns >= 1e3 {
        format!("{:.2} µs", ns / 1e3)
    } else {
        format!("{ns:.0} ns")
    }
}

fn bench(extra: &[String]) -> Result<(), String> {
    let mut args = vec!["bench", "-p", "petal-benches"];
    let extra_refs: Vec<&str> = extra.iter().map(String::as_str).collect();
    // `--report-only`: rebuild the table (and re-measure memory) from the
    // criterion results already in target/criterion.
    let report_only = extra_refs == ["--report-only"];
    if !extra_refs.is_empty() && !report_only {
        args.push("--");
        args.extend(extra_refs);
    }
    if !report_only {
        cargo(&args)?;
    }
    let peak = peak_memory_of_cli();
    let refine_memory = refine_memory();
    let refine_points = refine_points();
    let breakdown = locality_breakdown();
    let mut rows = Vec::new();
    collect(&root().join("target/criterion"), &mut rows);
    rows.sort_by(|a, b| (&a.group, &a.input, &a.function).cmp(&(&b.group, &b.input, &b.function)));
    let mut md = String::from(BENCH_HEADER);
    md.push_str(&machine_line());
    // Groups with no result in target/criterion (a filtered run, a fresh
    // checkout) keep their tables from the file as it was.
    let previous = std::fs::read_to_string(root().join("docs/benchmarks.md")).unwrap_or_default();
    md.push_str(&keep_missing_groups(&group_tables(&rows), &previous));
    // The same for the tables across groups, which need both sizes.
    md.push_str(&keep_missing_sections(
        &scaling_tables(&rows),
        &previous,
        &["## polygon scaling:", "## update locality:"],
    ));
    md.push_str(&breakdown);
    md.push_str(&refine_points);
    md.push_str(&format!(
        "## Memory\n\n* Arena slot sizes: see `petal -V` (`Mesh::BYTES_PER_TRIANGLE`, `Mesh::BYTES_PER_VERTEX`).\n* {peak}\n\n{refine_memory}"
    ));
    std::fs::write(root().join("docs/benchmarks.md"), md).map_err(|e| e.to_string())?;
    eprintln!("wrote docs/benchmarks.md");
    Ok(())
}

/// The `## group / input` tables of `fresh`, with those of `previous` whose
/// title `fresh` lacks, in the order of their titles.
fn keep_missing_groups(fresh: &str, previous: &str) -> String {
    // A table's title is `## group / input`, with no space in either.
    let is_table = |title: &str| {
        title
            .strip_prefix("## ")
            .and_then(|t| t.split_once(" / "))
            .is_some_and(|(g, i)| !g.contains(' ') && !i.contains(' '))
    };
    let sections = |doc: &str| -> Vec<(String, String)> {
        let mut out: Vec<(String, String)> = Vec::new();
        for line in doc.split_inclusive('\n') {
            if line.starts_with("## ") {
                out.push((line.trim_end().to_string(), String::new()));
            }
            if let Some(last) = out.last_mut() {
                last.1.push_str(line);
            }
        }
        out.retain(|(title, _)| is_table(title));
        out
    };
    let mut all = sections(fresh);
    let kept: Vec<(String, String)> = sections(previous)
        .into_iter()
        .filter(|(title, _)| all.iter().all(|(t, _)| t != title))
        .collect();
    all.extend(kept);
    all.sort_by(|a, b| a.0.cmp(&b.0));
    all.into_iter().map(|(_, body)| body).collect()
}

/// `fresh`, and for each title prefix it has no section for, that section
/// of `previous` (a `## ` line and what follows up to the next one).
fn keep_missing_sections(fresh: &str, previous: &str, titles: &[&str]) -> String {
    let section = |doc: &str, title: &str| -> Option<String> {
        let start = doc
            .match_indices("## ")
            .map(|(i, _)| i)
            .find(|&i| (i == 0 || doc[..i].ends_with('\n')) && doc[i..].starts_with(title))?;
        let rest = &doc[start + 3..];
        let end = rest
            .match_indices("\n## ")
            .next()
            .map_or(doc.len(), |(i, _)| start + 3 + i + 1);
        Some(doc[start..end].to_string())
    };
    let mut out = fresh.to_string();
    for title in titles {
        if section(fresh, title).is_none() {
            if let Some(kept) = section(previous, title) {
                out.push_str(&kept);
            }
        }
    }
    out
}

/// The opening paragraph of docs/benchmarks.md.
const BENCH_HEADER: &str = "# Benchmarks\n\nWritten by `cargo xtask bench` from criterion's medians. The machine is shared and noisy: \
         compare the ratios within one run, not the times across runs. The ratio is petal's median over the \
         peer's (below 1: petal is faster); `*_insert` rows (one point at a time, no hint) are compared with \
         `petal_insert`, the others with `petal` (bulk), `petal_locator`, or where there is neither `petal_simple`. In the builds, `petal` uses every core \
         and `petal_1t` one thread; the last column compares `petal_1t` with the peers, which are all \
         single-threaded.\n\n";

/// One table per criterion group and input: medians, and petal's ratio to
/// each row (and `petal_1t`'s, where a build has a one-thread row).
fn group_tables(rows: &[Row]) -> String {
    let mut md = String::new();
    let mut groups: Vec<(String, String)> = rows
        .iter()
        .map(|r| (r.group.clone(), r.input.clone()))
        .collect();
    groups.dedup();
    for (g, input) in groups {
        let in_group: Vec<&Row> = rows
            .iter()
            .filter(|r| r.group == g && r.input == input)
            .collect();
        // One-by-one insertion is compared with one-by-one insertion; bulk
        // construction and queries with petal's bulk / locator row.
        let petal_bulk = in_group
            .iter()
            .find(|r| r.function == "petal" || r.function == "petal_locator")
            .or_else(|| in_group.iter().find(|r| r.function == "petal_simple"))
            .map(|r| r.ns);
        let petal_insert = in_group
            .iter()
            .find(|r| r.function == "petal_insert")
            .map(|r| r.ns);
        // Builds also have a one-thread row, compared with the peers (all
        // single-threaded) in a column of its own.
        let petal_1t = in_group
            .iter()
            .find(|r| r.function == "petal_1t")
            .map(|r| r.ns);
        // Refinement also has aCute's row, compared in a column of its own.
        let petal_acute = in_group
            .iter()
            .find(|r| r.function == "petal_acute")
            .map(|r| r.ns);
        if let Some(acute) = petal_acute {
            md.push_str(&format!(
                "## {g} / {input}

| implementation | median | petal / this | petal_acute / this |
|---|---|---|---|
"
            ));
            for r in in_group {
                let ratio = |p: Option<f64>| {
                    p.map(|p| format_ratio(p / r.ns))
                        .unwrap_or_else(|| "-".into())
                };
                md.push_str(&format!(
                    "| {} | {} | {} | {} |\n",
                    r.function,
                    fmt_time(r.ns),
                    ratio(petal_bulk),
                    ratio(Some(acute))
                ));
            }
            md.push('\n');
            continue;
        }
        if petal_1t.is_some() {
            md.push_str(&format!(
                "## {g} / {input}\n\n| implementation | median | petal / this | petal_1t / this |\n|---|---|---|---|\n"
            ));
        } else {
            md.push_str(&format!(
                "## {g} / {input}\n\n| implementation | median | petal / this |\n|---|---|---|\n"
            ));
        }
        for r in in_group {
            let petal = if r.function.ends_with("_insert") {
                petal_insert
            } else {
                petal_bulk
            };
            let ratio = |p: Option<f64>| {
                p.map(|p| format_ratio(p / r.ns))
                    .unwrap_or_else(|| "-".into())
            };
            let one_thread = if petal_1t.is_some() && !r.function.ends_with("_insert") {
                format!(" {} |", ratio(petal_1t))
            } else if petal_1t.is_some() {
                " - |".to_string()
            } else {
                String::new()
            };
            md.push_str(&format!(
                "| {} | {} | {} |{}\n",
                r.function,
                fmt_time(r.ns),
                ratio(petal),
                one_thread
            ));
        }
        md.push('\n');
    }
    md
}

/// The tables that compare one group with another: polygon scans' time per
/// vertex at 1e6 over 1e3, and an update at a hint on 1e6 over 1e3.
fn scaling_tables(rows: &[Row]) -> String {
    let mut md = String::new();
    // Linear time shows as a flat time per element from 1e3 to 1e6.
    let big: Vec<&Row> = rows
        .iter()
        .filter(|r| r.group == "polygon_scaling_1e6")
        .collect();
    if !big.is_empty() {
        md.push_str("## polygon scaling: time per vertex at 1e6 over that at 1e3\n\n| scan | 1e3 | 1e6 | ratio |\n|---|---|---|---|\n");
        for r in big {
            if let Some(s) = rows
                .iter()
                .find(|s| s.group == "polygon_scaling_1e3" && s.function == r.function)
            {
                let (per_small, per_big) = (s.ns / 1e3, r.ns / 1e6);
                md.push_str(&format!(
                    "| {} | {:.0} ns | {:.0} ns | {:.2} |\n",
                    r.function,
                    per_small,
                    per_big,
                    per_big / per_small
                ));
            }
        }
        md.push('\n');
    }
    // Locality: one update at a hint should cost the same at 1e3 and 1e6.
    let big: Vec<&Row> = rows
        .iter()
        .filter(|r| r.group == "update_at_hint_1e6")
        .collect();
    if !big.is_empty() {
        md.push_str("## update locality: one insertion + deletion at a hint, 1e6-vertex mesh over 1e3\n\n| form | 1e3 | 1e6 | ratio |\n|---|---|---|---|\n");
        for r in big {
            if let Some(s) = rows
                .iter()
                .find(|s| s.group == "update_at_hint_1e3" && s.function == r.function)
            {
                // Each sample is 1000 update pairs.
                md.push_str(&format!(
                    "| {} | {} | {} | {:.2} |\n",
                    r.function,
                    fmt_time(s.ns / 1e3),
                    fmt_time(r.ns / 1e3),
                    r.ns / s.ns
                ));
            }
        }
        md.push('\n');
    }
    md
}

/// What the run measured on: ratios of memory-bound work move with the
/// processor and its caches (the `locality` section has the load latency),
/// so a reader comparing two reports needs to know whether the machine was
/// the same.
fn machine_line() -> String {
    let model = std::fs::read_to_string("/proc/cpuinfo")
        .ok()
        .and_then(|info| {
            info.lines()
                .find(|l| l.starts_with("model name"))
                .and_then(|l| l.split(':').nth(1))
                .map(|m| m.trim().to_string())
        })
        .unwrap_or_else(|| "unknown processor".to_string());
    let threads = std::thread::available_parallelism().map_or(0, |n| n.get());
    let date = Command::new("date")
        .args(["-u", "+%Y-%m-%d"])
        .output()
        .ok()
        .filter(|o| o.status.success())
        .map(|o| String::from_utf8_lossy(&o.stdout).trim().to_string())
        .unwrap_or_else(|| "unknown date".to_string());
    format!("Machine: {model}, {threads} threads; written {date}.\n\n")
}

/// Runs the `locality` example (load latency by working set, and an update
/// pair at a hint split up) and returns its tables.
fn locality_breakdown() -> String {
    let title = "## update locality, broken down (`cargo run --release -p petal-benches --example locality`)\n\n";
    if cargo(&[
        "build",
        "--release",
        "-p",
        "petal-benches",
        "--example",
        "locality",
    ])
    .is_err()
    {
        return format!("{title}Not measured: the example did not build.\n");
    }
    match Command::new(root().join("target/release/examples/locality")).output() {
        Ok(o) if o.status.success() => format!("{title}{}\n", String::from_utf8_lossy(&o.stdout)),
        Ok(o) => format!("{title}Not measured: the example failed ({}).\n", o.status),
        Err(e) => format!("{title}Not measured: {e}.\n"),
    }
}

/// Peak resident memory per output triangle of each refinement engine on
/// the refine bench inputs, each run in a process of its own
/// (`examples/refine_compare --memory`).
fn refine_memory() -> String {
    let built = cargo(&[
        "build",
        "--release",
        "-p",
        "petal-benches",
        "--example",
        "refine_compare",
    ]);
    let out = built.ok().and_then(|()| {
        Command::new(root().join("target/release/examples/refine_compare"))
            .arg("--memory")
            .output()
            .ok()
    });
    match out {
        Some(o) if o.status.success() => format!(
            "Refinement, peak resident memory per output triangle, each engine in its own process (the peak reset after the input is made; `refine_compare --memory`; the least of five runs below 10,000 triangles). The last ratio leaves out the file-backed pages first read during the run, the engines' code: under a few thousand triangles they are most of the peak, and the kernel maps them 64 KiB at a time:\n\n```text\n{}```\n",
            String::from_utf8_lossy(&o.stdout)
        ),
        _ => "Refinement memory: not measured (`refine_compare --memory` failed)\n".into(),
    }
}

/// The Steiner points and smallest angles of each refinement engine, beside
/// Triangle's: one run of `examples/refine_compare` on the bench inputs and
/// of `examples/refine_high_angles` above Ruppert's range (criterion's
/// tables are the record for time; these are for the counts).
fn refine_points() -> String {
    let mut out = String::from(
        "## Refinement: Steiner points and angles

",
    );
    for (example, what) in [
        ("refine_compare", "The bench inputs, one run of each engine (`refine_compare`; `acute` is `--method acute`, with its relocation)"),
        ("refine_high_angles", "Above Ruppert's range, every engine capped at 40 Steiner points per input vertex plus 20,000 (`refine_high_angles`)"),
    ] {
        let built = cargo(&["build", "--release", "-p", "petal-benches", "--example", example]);
        let run = built.ok().and_then(|()| {
            Command::new(root().join("target/release/examples").join(example))
                .output()
                .ok()
        });
        match run {
            Some(o) if o.status.success() => out.push_str(&format!(
                "{what}:\n\n```text\n{}```\n\n",
                String::from_utf8_lossy(&o.stdout)
            )),
            _ => out.push_str(&format!("{what}: not measured (`{example}` failed)\n\n")),
        }
    }
    out
}

/// Runs the release `petal -QNEV` on 1e6 uniform points and reports the peak
/// resident memory it prints.
fn peak_memory_of_cli() -> String {
    let dir = root().join("target/xtask-bench");
    let _ = std::fs::create_dir_all(&dir);
    let node = dir.join("uniform1e6.node");
    let mut s = String::from("1000000 2 0 0\n");
    let mut state: u64 = 0x9E37_79B9_7F4A_7C15;
    let mut next = || {
        state = state
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (state >> 11) as f64 / (1u64 << 53) as f64
    };
    for i in 0..1_000_000 {
        s.push_str(&format!("{i} {} {}\n", next(), next()));
    }
    if std::fs::write(&node, s).is_err() || cargo(&["build", "--release", "-p", "petal"]).is_err() {
        return "peak memory of `petal` on 1e6 points: not measured (build or write failed)".into();
    }
    let out = Command::new(root().join("target/release/petal"))
        .args(["-VNE"])
        .arg(&node)
        .output();
    match out {
        Ok(o) => {
            let text = String::from_utf8_lossy(&o.stdout);
            let peak = text
                .lines()
                .find(|l| l.contains("Peak resident memory"))
                .map(|l| l.trim().to_string());
            let tri = text
                .lines()
                .find(|l| l.contains("Triangulation:"))
                .map(|l| l.trim().to_string());
            format!(
                "`petal -VNE` on 1e6 uniform points: {}; {}",
                peak.unwrap_or_else(|| "peak memory not reported".into()),
                tri.unwrap_or_default()
            )
        }
        Err(e) => format!("peak memory of `petal` on 1e6 points: not measured ({e})"),
    }
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let result = match args.first().map(String::as_str) {
        Some("test") => test(),
        Some("bench") => bench(&args[1..]),
        Some("review") => review(&args[1..]),
        Some("fuzz") => fuzz(&args[1..]),
        _ => Err(
            "usage: cargo xtask test | bench [criterion args] | review [--html] | fuzz [--seconds N] [--seed S] [--target ops|polygon|readers|refine|serve]"
                .into(),
        ),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("xtask: {e}");
            ExitCode::FAILURE
        }
    }
}

fn format_ratio(r: f64) -> String {
    if r < 0.1 {
        format!("{r:.4}")
    } else {
        format!("{r:.2}")
    }
}

#[cfg(test)]
mod tests {
    use super::{keep_missing_groups, keep_missing_sections, snapshot_svg};

    #[test]
    fn cross_group_tables_missing_from_a_run_are_kept_from_the_previous_file() {
        let previous = "# B\n\n## x / 1\n\nt\n\n## scaling: a\n\nold a\n\n## locality: b\n\nold b\n\n## other\n\nz\n";
        let titles = ["## scaling:", "## locality:"];
        assert_eq!(
            keep_missing_sections("", previous, &titles),
            "## scaling: a\n\nold a\n\n## locality: b\n\nold b\n\n"
        );
        assert_eq!(
            keep_missing_sections("## scaling: a\n\nnew a\n\n", previous, &titles),
            "## scaling: a\n\nnew a\n\n## locality: b\n\nold b\n\n"
        );
        assert_eq!(keep_missing_sections("", "", &titles), "");
    }

    #[test]
    fn tables_missing_from_a_run_are_kept_from_the_previous_file() {
        let fresh = "## b / 1\n\n| new b |\n\n";
        let previous = "# Benchmarks\n\n## a / 1\n\n| old a |\n\n## b / 1\n\n| old b |\n\n## c / 2\n\n| old c |\n\n## update locality, broken down\n\ntext\n";
        assert_eq!(
            keep_missing_groups(fresh, previous),
            "## a / 1\n\n| old a |\n\n## b / 1\n\n| new b |\n\n## c / 2\n\n| old c |\n\n"
        );
    }

    #[test]
    fn the_svg_of_a_snapshot_is_found_after_its_header() {
        let snap = "---\nsource: x.rs\nexpression: c.finish()\n---\n<svg a=\"1\"><g/></svg>\n";
        assert_eq!(snapshot_svg(snap), Some("<svg a=\"1\"><g/></svg>"));
        assert_eq!(snapshot_svg("---\nsource: x.rs\n---\nvertices 3\n"), None);
    }
}
