//! CI's short run of the scene-language fuzzer (examples/fuzz.rs runs the long ones): a few
//! thousand inputs (1000 by default) made from the real scenes by the fuzzer's own mutations, each loaded in this
//! process as `prism check` loads a file, under small limits so that none runs for long. No input
//! may make Prism panic.

#[path = "common/fuzz.rs"]
mod fuzz;

use std::path::PathBuf;
use std::time::Instant;

use fuzz::{Corpus, Outcome};

/// Inputs in a run: `PRISM_FUZZ_SMOKE` overrides.
const INPUTS: u64 = 1000;

#[test]
fn mutated_scenes_load_without_panicking() {
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    let mut dirs = vec![root.join("tests/povray"), root.join("scenes")];
    let examples = PathBuf::from(fuzz::DEFAULT_EXAMPLES);
    if examples.is_dir() {
        dirs.push(examples);
    }
    let corpus = Corpus::load(&dirs, 200_000);
    assert!(
        corpus.seeds.len() >= 40,
        "only {} seeds",
        corpus.seeds.len()
    );
    let options = fuzz::load_options();
    let count = std::env::var("PRISM_FUZZ_SMOKE")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(INPUTS);
    fuzz::install_panic_hook();
    let out = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("fuzz_smoke");
    let started = Instant::now();
    let (mut loaded, mut rejected) = (0, 0);
    let mut failures = Vec::new();
    for i in 0..count {
        let m = fuzz::make_input(&corpus, 0x5EED, i);
        let seed = &corpus.seeds[m.seed];
        match fuzz::check(&seed.name(), &m.bytes, seed.dir(), &options) {
            Outcome::Loaded => loaded += 1,
            Outcome::Rejected | Outcome::Unparsed => rejected += 1,
            failed => {
                let what = match failed {
                    Outcome::Panic(p) => format!("panic: {} at {}", p.message, p.frame),
                    Outcome::Internal(m) => format!("internal error: {m}"),
                    _ => unreachable!(),
                };
                std::fs::create_dir_all(&out).unwrap();
                let file = out.join(format!("input-{i}.pov"));
                std::fs::write(&file, &m.bytes).unwrap();
                failures.push(format!(
                    "input {i} (from {}, in {}): {what}\n  mutations: {}",
                    seed.path.display(),
                    file.display(),
                    m.ops.join("; ")
                ));
            }
        }
    }
    let secs = started.elapsed().as_secs_f64();
    eprintln!(
        "{count} inputs in {secs:.1} s: {loaded} loaded, {rejected} rejected, {} failed",
        failures.len()
    );
    assert!(failures.is_empty(), "{}", failures.join("\n"));
    // The mutations are not all fatal: some inputs still load.
    assert!(
        loaded > count / 50,
        "only {loaded} of {count} inputs loaded"
    );
}
