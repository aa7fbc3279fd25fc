//! The `prism` command as a user meets it: exit codes, the file:line:column and label of every
//! kind of error, and the promise that a failed run leaves no image behind and clobbers nothing.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn prism(args: &[&str], dir: &Path) -> Output {
    Command::new(env!("CARGO_BIN_EXE_prism"))
        .args(args)
        .current_dir(dir)
        .env("NO_COLOR", "1")
        .output()
        .expect("prism runs")
}

fn scene(dir: &Path, name: &str, text: &str) -> PathBuf {
    let p = dir.join(name);
    std::fs::write(&p, text).unwrap();
    p
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

fn assert_no_panic(o: &Output) {
    let e = stderr(o);
    assert!(
        !e.contains("panicked") && !e.contains("RUST_BACKTRACE"),
        "{e}"
    );
}

const GOOD: &str = "camera { location <0, 1, -3> look_at 0 }\nlight_source { <2, 4, -3> color rgb 1 }\nsphere { 0, 1 pigment { color rgb <1, 0, 0> } }\n";

#[test]
fn a_good_scene_renders_to_the_default_name() {
    let d = tempfile::tempdir().unwrap();
    scene(d.path(), "ball.scn", GOOD);
    let o = prism(
        &["render", "ball.scn", "--width", "64", "--height", "48"],
        d.path(),
    );
    assert!(o.status.success(), "{}", stderr(&o));
    let img = image::open(d.path().join("ball.png")).unwrap();
    assert_eq!((img.width(), img.height()), (64, 48));
    // The time and the rays are reported.
    assert!(stderr(&o).contains("rays"), "{}", stderr(&o));
    // No temporary file is left beside it.
    let leftovers: Vec<_> = std::fs::read_dir(d.path())
        .unwrap()
        .filter_map(|e| e.ok())
        .filter(|e| e.file_name().to_string_lossy().contains(".tmp"))
        .collect();
    assert!(leftovers.is_empty());
}

#[test]
fn quiet_prints_nothing_on_success() {
    let d = tempfile::tempdir().unwrap();
    scene(d.path(), "ball.scn", GOOD);
    let o = prism(
        &[
            "render", "ball.scn", "-o", "x.ppm", "--width", "8", "--height", "8", "-q",
        ],
        d.path(),
    );
    assert!(o.status.success());
    assert!(o.stderr.is_empty(), "{}", stderr(&o));
    assert!(
        std::fs::read(d.path().join("x.ppm"))
            .unwrap()
            .starts_with(b"P6")
    );
}

#[test]
fn output_format_follows_the_extension() {
    let d = tempfile::tempdir().unwrap();
    scene(d.path(), "ball.scn", GOOD);
    for name in ["a.png", "a.tga", "a.ppm"] {
        let o = prism(
            &[
                "render", "ball.scn", "-o", name, "--width", "8", "--height", "6", "-q",
            ],
            d.path(),
        );
        assert!(o.status.success(), "{name}: {}", stderr(&o));
        let img = image::open(d.path().join(name)).unwrap();
        assert_eq!((img.width(), img.height()), (8, 6), "{name}");
    }
    let o = prism(&["render", "ball.scn", "-o", "a.bmp"], d.path());
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains(".png, .ppm, .tga"));
}

#[test]
fn syntax_error_names_line_column_and_the_unclosed_brace() {
    let d = tempfile::tempdir().unwrap();
    scene(
        d.path(),
        "bad.scn",
        "camera { location <0, 1, -3> look_at 0 }\nsphere { <0, 0, 0>, 1\n",
    );
    let o = prism(&["render", "bad.scn"], d.path());
    assert_eq!(o.status.code(), Some(1));
    let e = stderr(&o);
    assert!(e.contains("bad.scn:2:8"), "{e}");
    assert!(e.contains("this `{` is never closed"), "{e}");
    assert!(e.contains("prism::parse::syntax"), "{e}");
    assert!(!d.path().join("bad.png").exists());
    assert_no_panic(&o);
}

#[test]
fn unknown_keyword_suggests_the_near_one() {
    let d = tempfile::tempdir().unwrap();
    scene(
        d.path(),
        "bad.scn",
        "sphere { 0, 1\n  finish { phong_sise 40 } }\n",
    );
    let o = prism(&["check", "bad.scn"], d.path());
    assert_eq!(o.status.code(), Some(1));
    let e = stderr(&o);
    assert!(e.contains("bad.scn:2:12"), "{e}");
    assert!(e.contains("neither a keyword nor a declared name"), "{e}");
    assert!(e.contains("did you mean `phong_size`?"), "{e}");
}

#[test]
fn wrong_type_names_what_was_expected_and_found() {
    let d = tempfile::tempdir().unwrap();
    scene(d.path(), "bad.scn", "sphere { <0, 0, 0>, <1, 2, 3> }\n");
    let o = prism(&["check", "bad.scn"], d.path());
    assert_eq!(o.status.code(), Some(1));
    let e = stderr(&o);
    assert!(e.contains("expected a float, found a vector"), "{e}");
    assert!(e.contains("bad.scn:1:21"), "{e}");
    assert!(e.contains("this is a vector"), "{e}");
}

#[test]
fn missing_scene_file_is_an_error_not_a_panic() {
    let d = tempfile::tempdir().unwrap();
    let o = prism(&["render", "nothere.scn"], d.path());
    assert_eq!(o.status.code(), Some(1));
    assert!(
        stderr(&o).contains("cannot read scene file `nothere.scn`"),
        "{}",
        stderr(&o)
    );
    assert_no_panic(&o);
}

#[test]
fn missing_include_is_reported_at_the_include() {
    let d = tempfile::tempdir().unwrap();
    scene(d.path(), "bad.scn", "// first\n#include \"nothere.inc\"\n");
    let o = prism(&["check", "bad.scn"], d.path());
    assert_eq!(o.status.code(), Some(1));
    let e = stderr(&o);
    assert!(e.contains("cannot find `nothere.inc`"), "{e}");
    assert!(e.contains("bad.scn:2:10"), "{e}");
    assert!(e.contains("this file"), "{e}");
}

#[test]
fn unwritable_output_fails_cleanly() {
    let d = tempfile::tempdir().unwrap();
    scene(d.path(), "ball.scn", GOOD);
    let o = prism(
        &[
            "render",
            "ball.scn",
            "-o",
            "no/such/dir/out.png",
            "--width",
            "8",
            "--height",
            "8",
        ],
        d.path(),
    );
    assert_eq!(o.status.code(), Some(1));
    assert!(
        stderr(&o).contains("cannot write `no/such/dir/out.png`"),
        "{}",
        stderr(&o)
    );
    assert_no_panic(&o);
}

#[test]
fn a_failed_render_does_not_clobber_the_old_image() {
    let d = tempfile::tempdir().unwrap();
    scene(
        d.path(),
        "bad.scn",
        "sphere { 0, 1 pigment { colr rgb 1 } }\n",
    );
    std::fs::write(d.path().join("bad.png"), b"old image").unwrap();
    let o = prism(&["render", "bad.scn"], d.path());
    assert_eq!(o.status.code(), Some(1));
    assert_eq!(
        std::fs::read(d.path().join("bad.png")).unwrap(),
        b"old image"
    );
}

#[test]
fn an_image_too_large_for_memory_is_refused_before_rendering() {
    let d = tempfile::tempdir().unwrap();
    scene(d.path(), "ball.scn", GOOD);
    let o = prism(
        &[
            "render", "ball.scn", "--width", "100000", "--height", "100000",
        ],
        d.path(),
    );
    assert_eq!(o.status.code(), Some(1));
    assert!(
        stderr(&o).contains("a 100000×100000 image needs about"),
        "{}",
        stderr(&o)
    );
    assert!(!d.path().join("ball.png").exists());
}

#[test]
fn bad_usage_exits_with_two() {
    let d = tempfile::tempdir().unwrap();
    assert_eq!(prism(&["render"], d.path()).status.code(), Some(2));
    assert_eq!(
        prism(&["render", "x.scn", "--aa", "0"], d.path())
            .status
            .code(),
        Some(2)
    );
    assert_eq!(
        prism(&["render", "x.scn", "--width", "-3"], d.path())
            .status
            .code(),
        Some(2)
    );
    assert_eq!(prism(&["paint", "x.scn"], d.path()).status.code(), Some(2));
    // Antialiasing options: one way at a time, thresholds and jitter in range.
    for bad in [
        &["--aa", "3", "--aa-method", "2"][..],
        &["--aa-method", "3"],
        &["--aa-method", "1", "--aa-threshold", "-1"],
        &["--aa-threshold", "0.2"],
        &["--aa-method", "2", "--aa-depth", "10"],
        &["--jitter", "2"],
    ] {
        let args: Vec<&str> = ["render", "x.scn"].iter().chain(bad).copied().collect();
        assert_eq!(prism(&args, d.path()).status.code(), Some(2), "{bad:?}");
    }
}

#[test]
fn adaptive_antialiasing_with_jitter_is_reproducible() {
    let d = tempfile::tempdir().unwrap();
    scene(d.path(), "ball.scn", GOOD);
    let render = |out: &str, seed: &str| {
        let o = prism(
            &[
                "render",
                "ball.scn",
                "-o",
                out,
                "--width",
                "32",
                "--height",
                "24",
                "--aa-method",
                "2",
                "--aa-threshold",
                "0.1",
                "--jitter",
                "1",
                "--seed",
                seed,
            ],
            d.path(),
        );
        assert!(o.status.success(), "{}", stderr(&o));
        std::fs::read(d.path().join(out)).unwrap()
    };
    let a = render("a.png", "1");
    assert_eq!(a, render("b.png", "1"));
    assert_ne!(a, render("c.png", "2"));
}

#[test]
fn check_accepts_a_valid_scene() {
    let d = tempfile::tempdir().unwrap();
    scene(d.path(), "ball.scn", GOOD);
    let o = prism(&["check", "ball.scn"], d.path());
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(stderr(&o).contains("valid"));
}

#[test]
fn explain_prints_the_plan() {
    let d = tempfile::tempdir().unwrap();
    scene(d.path(), "ball.scn", GOOD);
    let o = prism(
        &[
            "render",
            "ball.scn",
            "--width",
            "8",
            "--height",
            "8",
            "--explain",
        ],
        d.path(),
    );
    assert!(o.status.success());
    let e = stderr(&o);
    assert!(e.contains("reflection:       off"), "{e}");
    assert!(e.contains("shadow rays:      on"), "{e}");
}

#[test]
fn check_names_each_unsupported_feature_once() {
    let d = tempfile::tempdir().unwrap();
    // pavement twice in the scene and once through a declared texture that is used; another
    // declared texture with pavement is never used, which is only a warning; an aoi normal in the
    // same object as a pavement, a rainbow, a media, photons.
    scene(
        d.path(),
        "inc.inc",
        "#declare T = texture { pigment { pavement } }\n#declare Unused = texture { pigment { pavement } }\n",
    );
    scene(
        d.path(),
        "many.pov",
        "#include \"inc.inc\"\n\
         camera { location <0, 1, -3> look_at 0 }\n\
         rainbow { angle 42 width 5 distance 100 direction -z color_map { [0 rgb 1] [1 rgb 0] } }\n\
         sphere { 0, 1 texture { pigment { pavement } normal { aoi } } }\n\
         sphere { 1, 1 pigment { pavement } interior { media { } } }\n\
         box { 0, 1 photons { target } }\n\
         sphere { 2, 1 texture { T } }\n",
    );
    let o = prism(&["check", "many.pov"], d.path());
    assert_eq!(o.status.code(), Some(1));
    let e = stderr(&o);
    assert_no_panic(&o);
    let last = e.lines().last().unwrap_or_default();
    assert_eq!(
        last, "unsupported features used: rainbow, pavement (3 places), aoi, media, photons",
        "{e}"
    );
    // Each is reported as an error once, at its first use; the use of `T` names `T`.
    assert_eq!(
        e.matches("`pavement` pattern is not supported").count(),
        1,
        "{e}"
    );
    assert!(e.contains("many.pov:4:"), "{e}");
    assert!(e.contains("(and in 2 more places)"), "{e}");
    // The unused declaration is a warning naming it.
    assert!(e.contains("prism::compat::unsupported_declaration"), "{e}");
    assert!(e.contains("`Unused` uses `pavement`"), "{e}");
}
