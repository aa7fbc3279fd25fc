//! CI's guard over POV-Ray's own sample scenes: every scene listed in tests/corpus/pass.txt
//! (written by `cargo run --release --example corpus`) is rendered again by POV-Ray and by
//! Prism, and must still match within the parity tolerance.
//!
//! Needs `povray` and Debian's `povray-examples` and `povray-includes`, which `.ci/run`
//! installs. Without them the guard says plainly that it was skipped, unless
//! `PRISM_REQUIRE_POVRAY` is set (as `.ci/run` sets it), when that is a failure.

mod common;

use std::io::Write as _;
use std::process::Stdio;

use common::corpus;

/// Printed past the test harness's capture, so a plain `cargo test` shows it.
fn say(text: &str) {
    let _ = writeln!(std::io::stderr(), "{text}");
}

fn listed() -> Vec<String> {
    let text = std::fs::read_to_string(common::root().join("tests/corpus/pass.txt"))
        .expect("tests/corpus/pass.txt is in the repository");
    text.lines()
        .map(str::trim)
        .filter(|l| !l.is_empty() && !l.starts_with('#'))
        .map(str::to_string)
        .collect()
}

#[test]
fn the_list_names_real_scenes_once_each() {
    let scenes = listed();
    assert!(!scenes.is_empty(), "the pass list is empty");
    let mut sorted = scenes.clone();
    sorted.sort();
    sorted.dedup();
    assert_eq!(sorted.len(), scenes.len(), "a scene is listed twice");
    assert!(
        scenes
            .iter()
            .all(|s| s.ends_with(".pov") && !s.starts_with('/'))
    );
    if let Some(dir) = corpus::examples_dir() {
        for s in &scenes {
            assert!(dir.join(s).is_file(), "{s} is not among the sample scenes");
        }
    }
}

#[test]
fn sample_scenes_that_passed_still_match_pov_ray() {
    let required = std::env::var_os("PRISM_REQUIRE_POVRAY").is_some();
    let missing = match (corpus::povray_available(), corpus::examples_dir()) {
        (false, _) => Some("povray is not installed"),
        (_, None) => Some("POV-Ray's sample scenes (povray-examples) are not installed"),
        _ => None,
    };
    if let Some(why) = missing {
        assert!(!required, "the corpus guard cannot run: {why}");
        say(&format!(
            "SKIPPED the corpus guard (tests/corpus.rs): {why}; \
             apt-get install povray povray-includes povray-examples to run it"
        ));
        return;
    }
    let dir = corpus::examples_dir().expect("checked above");
    let out = tempfile::tempdir().expect("a temporary folder");
    let mut failures = Vec::new();
    let scenes = listed();
    for (i, rel) in scenes.iter().enumerate() {
        let scene = dir.join(rel);
        let png = out.path().join(format!("{i}.png"));
        let ended = corpus::run_with_timeout(
            &mut corpus::povray_command(&scene, &png, Stdio::null()),
            corpus::POVRAY_TIMEOUT,
        )
        .expect("povray runs");
        if !matches!(ended, corpus::Ended::Exited { code: 0, .. }) {
            failures.push(format!("{rel}: POV-Ray did not render it"));
            continue;
        }
        let reference = corpus::read_rgb(&png).expect("POV-Ray's image reads");
        let prism = corpus::prism_render(&scene);
        let image = match prism.image {
            Ok(img) => img,
            Err(why) => {
                let first = prism
                    .diagnostics
                    .iter()
                    .find(|d| d.is_error())
                    .map(|d| d.plain(&prism.sources))
                    .unwrap_or_default();
                failures.push(format!("{rel}: {why}\n{first}"));
                continue;
            }
        };
        match prism::parity::compare(&image, &reference) {
            Some(d) if d.within_tolerance() => {
                println!("{rel}: RMSE {:.5}, {:.3}% off", d.rmse, d.bad * 100.0)
            }
            Some(d) => failures.push(format!(
                "{rel}: RMSE {:.5}, {:.3}% of pixels off",
                d.rmse,
                d.bad * 100.0
            )),
            None => failures.push(format!("{rel}: the image sizes differ")),
        }
    }
    assert!(
        failures.is_empty(),
        "{} of {} corpus scenes fell out of tolerance:\n{}",
        failures.len(),
        scenes.len(),
        failures.join("\n")
    );
}
