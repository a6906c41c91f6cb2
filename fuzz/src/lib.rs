//! petal's fuzzers: seeded generators with oracles that share no code with
//! the engine. `cargo xtask fuzz --seconds N` runs them; `cargo xtask test`
//! runs them for about a minute.
//!
//! Why a seeded generator and not cargo-fuzz: it runs on the stable
//! toolchain CI has, the same seed gives the same case on every machine,
//! and a finding prints as a replayable fixture (`tests/fixtures/*.case`)
//! that `tests/fixtures.rs` replays forever after. What coverage guidance
//! would add, the generators aim at directly: the degenerate families
//! (cocircular integer circles, grids, 1e-9 clusters, the ends of the
//! coordinate range, duplicates, collinear runs) and stale handles.

pub mod case;
mod claims;
pub mod ops;
pub mod oracle;
pub mod points;
pub mod polygon;
pub mod readers;
pub mod refine;
pub mod rng;
pub mod serve;

pub use readers::CountingAlloc;
