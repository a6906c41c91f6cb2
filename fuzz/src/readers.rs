//! The reader fuzzer: valid `.node`, `.poly`, `.ele` and `--ops` texts,
//! mutated (bytes flipped, tokens replaced by huge, negative or odd
//! numbers, lines dropped or repeated, the text cut short), through every
//! parser. None may panic; every error names the file and a line; and no
//! parse may allocate more than its input's length justifies (measured by
//! [`CountingAlloc`] when the binary installs it).

use std::alloc::{GlobalAlloc, Layout, System};
use std::sync::atomic::{AtomicUsize, Ordering};

use petal_io::triangle::{parse_ele, parse_node, parse_poly};
use petal_io::IoError;

use crate::rng::Rng;

static CURRENT: AtomicUsize = AtomicUsize::new(0);
static PEAK: AtomicUsize = AtomicUsize::new(0);
static INSTALLED: AtomicUsize = AtomicUsize::new(0);

/// A global allocator that counts live bytes and their peak.
pub struct CountingAlloc;

unsafe impl GlobalAlloc for CountingAlloc {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        INSTALLED.store(1, Ordering::Relaxed);
        // SAFETY: the layout comes from the caller, as for `System`.
        let p = unsafe { System.alloc(layout) };
        if !p.is_null() {
            let now = CURRENT.fetch_add(layout.size(), Ordering::Relaxed) + layout.size();
            PEAK.fetch_max(now, Ordering::Relaxed);
        }
        p
    }

    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        CURRENT.fetch_sub(layout.size(), Ordering::Relaxed);
        // SAFETY: `ptr` was allocated by `alloc` above with this layout.
        unsafe { System.dealloc(ptr, layout) }
    }
}

/// The peak of live bytes allocated while `f` ran, above what was live
/// before; `None` when no counting allocator is installed.
fn peak_during(f: impl FnOnce()) -> Option<usize> {
    let base = CURRENT.load(Ordering::Relaxed);
    PEAK.store(base, Ordering::Relaxed);
    f();
    (INSTALLED.load(Ordering::Relaxed) == 1)
        .then(|| PEAK.load(Ordering::Relaxed).saturating_sub(base))
}

const NODE: &str =
    "# a square\n5 2 1 1\n1 0 0 3.5 1\n2 1 0 2 0\n3 1 1 1 1\n4 0 1 0 0\n5 0.5 0.5 9 0\n";
const POLY: &str = "4 2 0 1\n1 0 0 1\n2 4 0 1\n3 4 4 1\n4 0 4 1\n4 1\n1 1 2 5\n2 2 3 5\n3 3 4 5\n4 4 1 5\n1\n1 2 2\n1\n1 1 1 7 0.5\n";
const ELE: &str = "2 3 1\n1 1 2 3 0.5\n2 1 3 4 0.25\n";
const OPS: &str =
    "mode delaunay\niv 0.5 0.25\nie 1 3\niec 0 0 2 1\nmode any\nde 3 9\ndec 4 5\ndv 12\n";

const ODD_TOKENS: [&str; 14] = [
    "99999999999",
    "-1",
    "0",
    "1e308",
    "1e-320",
    "nan",
    "inf",
    "-0",
    "4294967297",
    "18446744073709551616",
    "#",
    "x",
    "1.5",
    "-9223372036854775808",
];

fn mutate(rng: &mut Rng, text: &str) -> Vec<u8> {
    let mut lines: Vec<String> = text.lines().map(String::from).collect();
    for _ in 0..1 + rng.below(4) {
        if lines.is_empty() {
            break;
        }
        let i = rng.below(lines.len());
        match rng.below(6) {
            0 => {
                let mut toks: Vec<String> = lines[i].split_whitespace().map(String::from).collect();
                if !toks.is_empty() {
                    let k = rng.below(toks.len());
                    toks[k] = rng.pick(&ODD_TOKENS).to_string();
                }
                lines[i] = toks.join(" ");
            }
            1 => {
                lines.remove(i);
            }
            2 => {
                let l = lines[i].clone();
                lines.insert(i, l);
            }
            3 => lines[i].push_str(" 7"),
            4 => lines.truncate(i),
            _ => {}
        }
    }
    let mut bytes = lines.join("\n").into_bytes();
    if rng.chance(0.2) && !bytes.is_empty() {
        let i = rng.below(bytes.len());
        bytes[i] = rng.next_u64() as u8;
    }
    if rng.chance(0.1) {
        bytes.truncate(rng.below(bytes.len() + 1));
    }
    bytes
}

fn names_a_line(e: &IoError, file: &str) -> bool {
    match e {
        IoError::Parse { file: f, .. } => f == file,
        IoError::Io { .. } => false,
    }
}

/// One mutated input through every parser; `Err` describes a defect.
pub fn run_one(rng: &mut Rng) -> Result<u64, String> {
    let which = rng.below(4);
    let base = [NODE, POLY, ELE, OPS][which];
    let bytes = mutate(rng, base);
    let Ok(text) = String::from_utf8(bytes.clone()) else {
        // Byte-level input is the command line's to refuse (it names the
        // line); the parsers take text.
        return Ok(0);
    };
    let limit = 64 * text.len() + (1 << 20);
    let mut outcome: Result<(), String> = Ok(());
    let node = parse_node(NODE, "base.node").map_err(|e| e.to_string())?;
    let peak = peak_during(|| {
        let result = std::panic::catch_unwind(|| match which {
            0 => parse_node(&text, "f.node")
                .err()
                .map(|e| names_a_line(&e, "f.node")),
            1 => parse_poly(&text, "f.poly", Some(&node))
                .err()
                .map(|e| names_a_line(&e, "f.poly")),
            2 => parse_ele(&text, "f.ele", &node)
                .err()
                .map(|e| names_a_line(&e, "f.ele")),
            _ => petal::cli::parse_ops(&text, "f.ops")
                .err()
                .map(|e| e.to_string().starts_with("f.ops:")),
        });
        outcome = match result {
            Err(_) => Err("a parser panicked".into()),
            Ok(Some(false)) => Err("an error without its file and line".into()),
            Ok(_) => Ok(()),
        };
    });
    outcome.map_err(|m| format!("{m} on {text:?}"))?;
    if let Some(bytes) = peak {
        if bytes > limit {
            return Err(format!(
                "{bytes} bytes allocated to read {} bytes: {text:?}",
                text.len()
            ));
        }
    }
    Ok(1)
}
