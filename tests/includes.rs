//! Every file of POV-Ray 3.7's include folder (Debian's `povray-includes`) loads when a scene of
//! its own includes it after `colors.inc`: features Prism lacks in declarations the scene never
//! uses are warnings, not errors. `shapes2.inc` and `shapesq.inc` use `shapes.inc`'s shapes
//! without including it (POV-Ray stops on them alone too), so they are included after
//! `shapes.inc`.
//!
//! Skipped, saying so, where the include folder is not installed, unless `PRISM_REQUIRE_POVRAY`
//! is set (as `.ci/run` sets it).

mod common;

use std::io::Write as _;

#[test]
fn every_standard_include_file_loads() {
    let libs = prism::lang::library::installed::discover();
    let dir = libs
        .iter()
        .map(|l| l.dir.clone())
        .find(|d| d.join("shapes.inc").is_file());
    let Some(dir) = dir else {
        assert!(
            std::env::var_os("PRISM_REQUIRE_POVRAY").is_none(),
            "POV-Ray's include folder was not found through povray.ini"
        );
        let _ = writeln!(
            std::io::stderr(),
            "SKIPPED the standard include files (tests/includes.rs): POV-Ray's include folder \
             is not installed; apt-get install povray povray-includes to run it"
        );
        return;
    };
    let mut files: Vec<_> = std::fs::read_dir(&dir)
        .expect("the include folder reads")
        .flatten()
        .map(|e| e.file_name().to_string_lossy().to_string())
        .filter(|n| n.ends_with(".inc"))
        .collect();
    files.sort();
    assert!(
        files.len() > 30,
        "only {} include files in {}",
        files.len(),
        dir.display()
    );
    let scratch = tempfile::tempdir().unwrap();
    let mut failures = Vec::new();
    for f in &files {
        let before = if f == "shapes2.inc" || f == "shapesq.inc" {
            "#include \"shapes.inc\"\n"
        } else {
            ""
        };
        let text = format!("#include \"colors.inc\"\n{before}#include \"{f}\"\n");
        let opts = prism::LoadOptions {
            library_paths: libs.clone(),
            ..prism::LoadOptions::default()
        };
        let r = prism::load(
            prism::Input::Text {
                name: "inc.pov",
                text: &text,
                dir: scratch.path(),
            },
            &opts,
        );
        if let Err(e) = r {
            let first = e
                .diagnostics
                .iter()
                .find(|d| d.is_error())
                .map(|d| d.plain(&e.sources))
                .unwrap_or_default();
            failures.push(format!("{f}:\n{first}"));
        }
    }
    assert!(
        failures.is_empty(),
        "{} of {} include files do not load:\n{}",
        failures.len(),
        files.len(),
        failures.join("\n")
    );
}
