//! Snapshot tests of error reports: every `tests/diagnostics/*.scn` holds one mistake (a few
//! hold several, to show they are all reported) and its `.expected` file the exact report, as
//! `Diagnostic::plain` writes it. The suite fails if a report changes; after a deliberate change
//! regenerate with `PRISM_BLESS=1 cargo test --release --test diagnostics` and review the diff.

mod common;

use common::root;

fn report(name: &str, text: &str) -> String {
    let dir = root().join("tests/diagnostics");
    let limits = prism::Limits {
        max_iterations: 100_000,
        ..prism::Limits::default()
    };
    let result = prism::load(
        prism::Input::Text {
            name,
            text,
            dir: &dir,
        },
        &prism::LoadOptions {
            limits,
            ..prism::LoadOptions::default()
        },
    );
    let (diags, sources) = match &result {
        Ok(l) => (&l.warnings, &l.sources),
        Err(f) => (&f.diagnostics, &f.sources),
    };
    let mut out = String::new();
    for d in diags {
        out.push_str(&d.plain(sources));
    }
    if result.is_ok() {
        out.push_str("(the scene loads)\n");
    }
    out
}

#[test]
fn every_report_matches_its_snapshot() {
    let dir = root().join("tests/diagnostics");
    let bless = std::env::var_os("PRISM_BLESS").is_some();
    let mut cases: Vec<_> = std::fs::read_dir(&dir)
        .unwrap()
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|e| e == "scn"))
        .collect();
    cases.sort();
    assert!(cases.len() >= 30, "only {} cases", cases.len());
    let mut failures = Vec::new();
    for case in &cases {
        let name = case.file_name().unwrap().to_string_lossy().into_owned();
        let text = std::fs::read_to_string(case).unwrap();
        let got = report(&name, &text);
        let expected_path = case.with_extension("expected");
        if bless {
            std::fs::write(&expected_path, &got).unwrap();
            continue;
        }
        let want = std::fs::read_to_string(&expected_path)
            .unwrap_or_else(|_| panic!("{} has no .expected file (run with PRISM_BLESS=1)", name));
        if got != want {
            failures.push(format!("--- {name}: expected\n{want}--- got\n{got}"));
        }
    }
    assert!(
        failures.is_empty(),
        "{} report(s) changed:\n{}",
        failures.len(),
        failures.join("\n")
    );
}

#[test]
fn every_error_has_a_code_a_span_a_label_and_a_help() {
    let dir = root().join("tests/diagnostics");
    for e in std::fs::read_dir(&dir).unwrap() {
        let p = e.unwrap().path();
        if p.extension().is_none_or(|e| e != "scn") {
            continue;
        }
        let text = std::fs::read_to_string(&p).unwrap();
        let name = p.file_name().unwrap().to_string_lossy().into_owned();
        if let Err(f) = prism::load(
            prism::Input::Text {
                name: &name,
                text: &text,
                dir: &dir,
            },
            &prism::LoadOptions {
                limits: prism::Limits {
                    max_iterations: 100_000,
                    ..prism::Limits::default()
                },
                ..prism::LoadOptions::default()
            },
        ) {
            for d in f.diagnostics.iter().filter(|d| d.is_error()) {
                assert!(d.code.as_str().starts_with("prism::"), "{name}: {}", d.code);
                assert!(d.span.is_some(), "{name}: {} has no span", d.code);
                assert!(!d.label.is_empty(), "{name}: {} has no label", d.code);
                if d.code != "prism::directive::error_directive" {
                    assert!(d.help.is_some(), "{name}: {} has no help", d.code);
                }
            }
        }
    }
}
