//! Text, against POV-Ray 3.7 with its own fonts: the layout (`tests/text/extents.pov`, whose
//! `#debug` output of extents and inside tests POV-Ray recorded in `extents.out` with
//! `tests/text/record.sh`; Prism must print the same bytes) and an image
//! (`tests/povray/51_text.pov` against POV-Ray's render of it, `refs/51_text.png`, held to the
//! parity tolerance).
//!
//! POV-Ray's fonts are POV-Ray's (Debian's povray-includes), not Prism's to ship: both tests are
//! skipped, saying so, where they are not installed, unless `PRISM_REQUIRE_POVRAY` is set (as
//! `.ci/run` sets it).

mod common;

use std::io::Write as _;

use common::{compare, render_scene_aa, root, within_tolerance};
use prism::lang::library::installed::{LibraryPath, discover};

/// POV-Ray's include folders, if they hold its fonts.
fn fonts() -> Option<Vec<LibraryPath>> {
    let libs = discover();
    if libs.iter().any(|l| l.dir.join("timrom.ttf").is_file()) {
        return Some(libs);
    }
    assert!(
        std::env::var_os("PRISM_REQUIRE_POVRAY").is_none(),
        "POV-Ray's fonts were not found in its include folder (through povray.ini)"
    );
    let _ = writeln!(
        std::io::stderr(),
        "SKIPPED the text tests (tests/text.rs): POV-Ray's fonts are not installed; \
         apt-get install povray povray-includes to run them"
    );
    None
}

#[test]
fn text_layout_and_inside_match_povray() {
    let Some(libs) = fonts() else { return };
    let dir = root().join("tests/text");
    let options = prism::LoadOptions {
        library_paths: libs,
        ..prism::LoadOptions::default()
    };
    let loaded = prism::load(prism::Input::File(&dir.join("extents.pov")), &options)
        .unwrap_or_else(|f| {
            let msgs: Vec<String> = f.diagnostics.iter().map(|d| d.plain(&f.sources)).collect();
            panic!("extents.pov did not load:\n{}", msgs.join("\n"))
        });
    let want = std::fs::read_to_string(dir.join("extents.out")).unwrap();
    let got = loaded.debug_output;
    let differing: Vec<String> = want
        .lines()
        .zip(got.lines())
        .filter(|(w, g)| w != g)
        .map(|(w, g)| format!("  POV-Ray: {w}\n  Prism:   {g}"))
        .collect();
    assert!(
        differing.is_empty() && want.lines().count() == got.lines().count(),
        "Prism's text layout differs from POV-Ray's ({} of {} lines, and {} against {} lines):\n{}",
        differing.len(),
        want.lines().count(),
        got.lines().count(),
        want.lines().count(),
        differing.join("\n")
    );
}

#[test]
fn a_text_scene_renders_as_povray_renders_it() {
    let Some(libs) = fonts() else { return };
    let dir = root().join("tests/povray");
    let (w, h) = (320, 240);
    let options = prism::LoadOptions {
        library_paths: libs,
        image_size: (w, h),
        ..prism::LoadOptions::default()
    };
    let loaded = prism::load(prism::Input::File(&dir.join("51_text.pov")), &options)
        .unwrap_or_else(|f| {
            let msgs: Vec<String> = f.diagnostics.iter().map(|d| d.plain(&f.sources)).collect();
            panic!("51_text.pov did not load:\n{}", msgs.join("\n"))
        });
    let img = render_scene_aa(&loaded.scene, w, h, &prism::Antialias::off());
    let reference = image::open(dir.join("refs/51_text.png")).unwrap().to_rgb8();
    let m = compare(&img, &reference);
    println!(
        "51_text: RMSE {:.5}, {:.3}% of pixels off",
        m.0,
        m.1 * 100.0
    );
    assert!(
        within_tolerance(m),
        "51_text: RMSE {:.5}, {:.3}% of pixels off",
        m.0,
        m.1 * 100.0
    );
}

/// A macro of an installed include file that names a font finds it beside itself, through the
/// installer's link (Debian links POV-Ray's fonts into its include folder from
/// /usr/share/fonts), as `shapes.inc`'s `Bevelled_Text` does.
#[test]
fn a_macro_in_an_include_file_finds_the_fonts_beside_it() {
    let Some(libs) = fonts() else { return };
    let dir = std::env::temp_dir().join(format!("prism-text-macro-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let scene = dir.join("scene.pov");
    std::fs::write(
        &scene,
        "#include \"shapes.inc\"\n\
         object { Bevelled_Text(\"crystal.ttf\", \"P\", 2, 45, 0.02, 0.2, 0, no) }\n",
    )
    .unwrap();
    let options = prism::LoadOptions {
        library_paths: libs,
        ..prism::LoadOptions::default()
    };
    let loaded = prism::load(prism::Input::File(&scene), &options);
    let _ = std::fs::remove_dir_all(&dir);
    if let Err(f) = loaded {
        let msgs: Vec<String> = f.diagnostics.iter().map(|d| d.plain(&f.sources)).collect();
        panic!("the scene did not load:\n{}", msgs.join("\n"));
    }
}
