//! The language suite: each `tests/lang/NN_name.pov` writes its results with `#debug`, one case
//! a line (`label = value`), and `NN_name.out` holds exactly what POV-Ray 3.7 printed for it
//! (POV-Ray 3.7.0.10, recorded by `tests/lang/record.sh`, never edited by hand). Prism must
//! print the same bytes.
//!
//! `KNOWN` lists what Prism does not reproduce yet, each with its reason: a whole scene, or
//! single cases of a scene (every line whose label is the case's). Everything else must match
//! exactly, and everything listed must still differ, so that a fix says which entry to remove.
//!
//! `LANG_SUITE_DUMP=<folder> cargo test --release --test lang_suite` also writes what Prism
//! printed for each scene to `<folder>/NN_name.out` (and its errors to `NN_name.errors`), to
//! compare with `diff -r tests/lang <folder>`.

mod common;

use std::path::{Path, PathBuf};

use common::root;

/// What Prism does not reproduce yet: (scene, case, why). The case is a line's label (the text
/// before its first " = "), a label prefix ending in `*`, or "" for the whole scene.
const KNOWN: &[(&str, &str, &str)] = &[
    // Prism differs on purpose (docs/language.md): it stops where POV-Ray answers something.
    (
        "02_maths",
        "asin(2)",
        "out of -1..1 is an error; POV-Ray clamps",
    ),
    (
        "02_maths",
        "acos(2)",
        "out of -1..1 is an error; POV-Ray clamps",
    ),
    (
        "02_maths",
        "asin(-1.5)",
        "out of -1..1 is an error; POV-Ray clamps",
    ),
    (
        "02_maths",
        "acos(-3)",
        "out of -1..1 is an error; POV-Ray clamps",
    ),
    (
        "02_maths",
        "1 / 0",
        "division by zero is an error; POV-Ray answers inf",
    ),
    (
        "02_maths",
        "-1 / 0",
        "division by zero is an error; POV-Ray answers inf",
    ),
    (
        "02_maths",
        "0 / 0",
        "division by zero is an error; POV-Ray answers inf",
    ),
    (
        "02_maths",
        "vnormalize(<0, 0, 0>)",
        "a zero vector is an error; POV-Ray answers <0, 0, 0>",
    ),
    // Rounding.
    (
        "15_trace",
        "csg normal",
        "POV-Ray's cylinder cap normal comes through the transform of its unit cylinder and has \
         a negative zero where Prism's has a positive one",
    ),
];

/// Files the scenes write beside themselves, removed after each run.
const WRITTEN: &[&str] = &["11_file_io.tmp"];

/// The label of a line of output: the text before the first " = ", or the whole line.
fn label(line: &str) -> &str {
    line.split_once(" = ").map_or(line, |(l, _)| l)
}

/// Whether a line's label is the KNOWN `case` (a prefix if it ends in `*`).
fn is_case(label: &str, case: &str) -> bool {
    match case.strip_suffix('*') {
        Some(prefix) => label.starts_with(prefix),
        None => label == case,
    }
}

/// The lines of `text` (each with its newline), without those of the `skip` cases.
fn without(text: &str, skip: &[&str]) -> String {
    text.split_inclusive('\n')
        .filter(|l| {
            let l = label(l.trim_end_matches('\n'));
            !skip.iter().any(|c| is_case(l, c))
        })
        .collect()
}

/// The lines of `text` of the `case`.
fn lines_of<'a>(text: &'a str, case: &str) -> Vec<&'a str> {
    text.lines().filter(|l| is_case(label(l), case)).collect()
}

/// The first lines where `got` differs from `want`, line by line.
fn differences(want: &str, got: &str) -> String {
    let (w, g): (Vec<_>, Vec<_>) = (want.lines().collect(), got.lines().collect());
    let mut out = String::new();
    let differing: Vec<usize> = (0..w.len().max(g.len()))
        .filter(|&i| w.get(i) != g.get(i))
        .collect();
    for &i in differing.iter().take(8) {
        out.push_str(&format!(
            "  line {}:\n    POV-Ray: {}\n    Prism:   {}\n",
            i + 1,
            w.get(i).copied().unwrap_or("(nothing)"),
            g.get(i).copied().unwrap_or("(nothing)")
        ));
    }
    if differing.len() > 8 {
        out.push_str(&format!("  ... {} lines differ\n", differing.len()));
    }
    if want.ends_with('\n') != got.ends_with('\n') {
        out.push_str("  (one output ends with a newline, the other does not)\n");
    }
    out
}

struct Run {
    output: String,
    /// The errors, if the scene did not load.
    errors: Vec<String>,
}

fn run(scene: &Path) -> Run {
    // Every error reported, so that one failing case does not cut the rest short.
    // Writing beside itself, as POV-Ray's default I/O restriction lets a scene do.
    let dir = scene.parent().unwrap();
    let options = prism::LoadOptions {
        max_errors: 10_000,
        allow_paths: vec![dir.to_path_buf()],
        ..prism::LoadOptions::default()
    };
    let result = prism::load(prism::Input::File(scene), &options);
    for f in WRITTEN {
        let _ = std::fs::remove_file(dir.join(f));
    }
    match result {
        Ok(l) => Run {
            output: l.debug_output,
            errors: Vec::new(),
        },
        Err(f) => Run {
            errors: f
                .diagnostics
                .iter()
                .filter(|d| d.is_error())
                .map(|d| d.plain(&f.sources))
                .collect(),
            output: f.debug_output,
        },
    }
}

fn scenes(dir: &Path) -> Vec<PathBuf> {
    let mut v: Vec<_> = std::fs::read_dir(dir)
        .unwrap()
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|e| e == "pov"))
        .collect();
    v.sort();
    v
}

#[test]
fn every_scene_prints_what_povray_printed() {
    let dir = root().join("tests/lang");
    let scenes = scenes(&dir);
    assert!(scenes.len() >= 10, "only {} scenes", scenes.len());
    let names: Vec<String> = scenes
        .iter()
        .map(|p| p.file_stem().unwrap().to_string_lossy().into_owned())
        .collect();
    for (scene, _, _) in KNOWN {
        assert!(
            names.iter().any(|n| n == scene),
            "KNOWN names `{scene}`, which is not a scene in tests/lang"
        );
    }

    let mut problems = Vec::new();
    let (mut matched, mut partly, mut whole_scenes) = (0, 0, 0);
    for (path, name) in scenes.iter().zip(&names) {
        let out = path.with_extension("out");
        let want = std::fs::read_to_string(&out).unwrap_or_else(|e| {
            panic!("{}: {e} (run tests/lang/record.sh)", out.display());
        });
        let run = run(path);
        if let Some(dump) = std::env::var_os("LANG_SUITE_DUMP") {
            let dump = PathBuf::from(dump);
            std::fs::create_dir_all(&dump).unwrap();
            std::fs::write(dump.join(format!("{name}.out")), &run.output).unwrap();
            std::fs::write(dump.join(format!("{name}.errors")), run.errors.join("")).unwrap();
        }
        let errors = if run.errors.is_empty() {
            String::new()
        } else {
            format!(
                "  Prism's errors ({}):\n{}",
                run.errors.len(),
                run.errors
                    .iter()
                    .take(3)
                    .map(|e| format!("    {}\n", e.trim_end().replace('\n', "\n    ")))
                    .collect::<String>()
            )
        };
        let entries: Vec<_> = KNOWN.iter().filter(|(s, _, _)| s == name).collect();
        let whole = entries.iter().any(|(_, case, _)| case.is_empty());
        let cases: Vec<&str> = entries
            .iter()
            .map(|(_, c, _)| *c)
            .filter(|c| !c.is_empty())
            .collect();
        let exact = run.output == want && run.errors.is_empty();

        if whole {
            whole_scenes += 1;
            if exact {
                problems.push(format!(
                    "{name}: now matches POV-Ray; remove it from KNOWN in tests/lang_suite.rs"
                ));
            }
            continue;
        }
        if cases.is_empty() {
            if exact {
                matched += 1;
            } else {
                problems.push(format!(
                    "{name}: differs from {}\n{}{errors}",
                    out.display(),
                    differences(&want, &run.output)
                ));
            }
            continue;
        }
        partly += 1;
        let (w, g) = (without(&want, &cases), without(&run.output, &cases));
        if w != g {
            problems.push(format!(
                "{name}: differs (leaving out its KNOWN cases)\n{}{errors}",
                differences(&w, &g)
            ));
        }
        for case in &cases {
            let want_lines = lines_of(&want, case);
            if want_lines.is_empty() {
                problems.push(format!(
                    "{name}: KNOWN case `{case}` is not a label in {}",
                    out.display()
                ));
            } else if want_lines == lines_of(&run.output, case) {
                problems.push(format!(
                    "{name}: case `{case}` now matches POV-Ray; remove it from KNOWN"
                ));
            }
        }
    }

    let cases = KNOWN.iter().filter(|(_, c, _)| !c.is_empty()).count();
    eprintln!(
        "language suite: {} scenes: {matched} match exactly, {partly} match but for {cases} \
         known cases, {whole_scenes} known to differ as a whole",
        scenes.len(),
    );
    assert!(
        problems.is_empty(),
        "{} problem(s):\n{}",
        problems.len(),
        problems.join("\n")
    );
}

/// The recordings are usable: POV-Ray's debug stream wraps lines at 80 columns and drops a last
/// line with no newline, so a recording that could have been changed that way is refused.
#[test]
fn recordings_are_whole_lines_under_80_columns() {
    let dir = root().join("tests/lang");
    for scene in scenes(&dir) {
        let out = scene.with_extension("out");
        let text = std::fs::read_to_string(&out).unwrap();
        assert!(
            text.ends_with('\n'),
            "{} does not end with a newline",
            out.display()
        );
        for (i, line) in text.lines().enumerate() {
            assert!(
                line.chars().count() < 80,
                "{}:{}: 80 columns or more; POV-Ray may have wrapped it",
                out.display(),
                i + 1
            );
        }
    }
}
