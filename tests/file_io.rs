//! `#fopen`, `#read`, `#write`, `#fclose` beyond what tests/lang/11_file_io.pov checks against
//! POV-Ray: where a scene may write, that a file appears whole or not at all, and the errors.

use std::path::Path;

fn load(dir: &Path, text: &str, allow: bool) -> Result<prism::Loaded, String> {
    let options = prism::LoadOptions {
        allow_paths: if allow {
            vec![dir.to_path_buf()]
        } else {
            Vec::new()
        },
        ..prism::LoadOptions::default()
    };
    prism::load(
        prism::Input::Text {
            name: "scene.pov",
            text,
            dir,
        },
        &options,
    )
    .map_err(|f| {
        f.diagnostics
            .iter()
            .map(|d| format!("{} {}", d.code, d.message))
            .collect::<Vec<_>>()
            .join("\n")
    })
}

#[test]
fn a_scene_writes_only_below_an_allowed_folder() {
    let d = tempfile::tempdir().unwrap();
    let scene = "#fopen Out \"out.txt\" write #write (Out, 1, \",\", <1, 2>) #fclose Out";
    let err = load(d.path(), scene, false).unwrap_err();
    assert!(err.starts_with("prism::io::refused_path"), "{err}");
    assert!(!d.path().join("out.txt").exists());

    load(d.path(), scene, true).unwrap();
    let written = std::fs::read_to_string(d.path().join("out.txt")).unwrap();
    assert_eq!(written, "1,<1,2> ");

    // Not beside the scene's folder either, when only a subfolder is allowed.
    let sub = d.path().join("sub");
    std::fs::create_dir(&sub).unwrap();
    let options = prism::LoadOptions {
        allow_paths: vec![sub.clone()],
        ..prism::LoadOptions::default()
    };
    let text = "#fopen A \"sub/a.txt\" write #write (A, \"in\") #fclose A \
                #fopen B \"../b.txt\" write";
    let r = prism::load(
        prism::Input::Text {
            name: "scene.pov",
            text,
            dir: &sub.join(".."),
        },
        &options,
    );
    let Err(f) = r else {
        panic!("writing outside the allowed folder must fail");
    };
    assert_eq!(f.diagnostics[0].code, "prism::io::refused_path");
    assert_eq!(std::fs::read_to_string(sub.join("a.txt")).unwrap(), "in");
    assert!(!d.path().parent().unwrap().join("b.txt").exists());
}

#[test]
fn a_file_left_open_is_written_whole_at_the_end() {
    let d = tempfile::tempdir().unwrap();
    let scene = "#fopen Out \"log.txt\" write\n\
                 #for (I, 1, 3) #write (Out, I, \"\\n\") #end\n\
                 #error \"stop\"\n";
    let err = load(d.path(), scene, true).unwrap_err();
    assert!(err.contains("prism::directive::error_directive"), "{err}");
    let written = std::fs::read_to_string(d.path().join("log.txt")).unwrap();
    assert_eq!(written, "1\n2\n3\n");
    // No temporary file is left beside it.
    let names: Vec<_> = std::fs::read_dir(d.path())
        .unwrap()
        .map(|e| e.unwrap().file_name())
        .collect();
    assert_eq!(names, ["log.txt"]);
}

#[test]
fn append_keeps_what_was_there() {
    let d = tempfile::tempdir().unwrap();
    std::fs::write(d.path().join("data.txt"), "1,\n").unwrap();
    let scene = "#fopen Out \"data.txt\" append #write (Out, 2, \",\", \"\\\"s\\\"\") #fclose Out\n\
                 #fopen In \"data.txt\" read #read (In, A, B, C)\n\
                 #debug concat(str(A + B, 0, 0), C, str(defined(In), 0, 0))";
    let l = load(d.path(), scene, true).unwrap();
    assert_eq!(l.debug_output, "3s0");
}

#[test]
fn what_write_and_read_refuse() {
    let d = tempfile::tempdir().unwrap();
    std::fs::write(d.path().join("in.txt"), "1").unwrap();
    let cases = [
        (
            "#fopen Out \"o.txt\" write #write (Out, rgb 1)",
            "prism::eval::type_mismatch",
        ),
        (
            "#fopen In \"in.txt\" read #write (In, 1)",
            "prism::io::mode",
        ),
        (
            "#fopen Out \"o.txt\" write #read (Out, X)",
            "prism::io::mode",
        ),
        ("#read (Nothing, X)", "prism::io::not_open"),
        ("#fopen In \"missing.txt\" read", "prism::io::not_found"),
        ("#fopen In \"in.txt\" sideways", "prism::parse::syntax"),
        (
            "#fopen In \"in.txt\" read #read (In)",
            "prism::parse::syntax",
        ),
    ];
    for (scene, code) in cases {
        let err = load(d.path(), scene, true).unwrap_err();
        assert!(err.starts_with(code), "{scene}: {err}");
    }
    // `#fclose` of a name that is not defined is nothing, as in POV-Ray.
    load(d.path(), "#fclose Never", true).unwrap();
}
