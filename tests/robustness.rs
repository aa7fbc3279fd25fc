//! No input may make Prism panic: thousands of scenes mutated at random (cut, repeated, spliced
//! with stray tokens) must load to a scene or to diagnostics, and what loads must render.

mod common;

use common::*;
use glam::{DVec2, DVec3};
use prism::{Input, LoadOptions, RenderOptions};

/// A small deterministic generator (xorshift64*), so a failure reproduces.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_F491_4F6C_DD1D)
    }
    fn below(&mut self, n: usize) -> usize {
        (self.next() % n.max(1) as u64) as usize
    }
}

const TOKENS: &[&str] = &[
    "{",
    "}",
    "(",
    ")",
    "<",
    ">",
    "[",
    "]",
    ",",
    ";",
    "-",
    "/0",
    "*1e308",
    "1e308",
    "-1e-308",
    "0",
    "\"",
    "#if (1)",
    "#else",
    "#end",
    "#while (1)",
    "#declare X = ",
    "#local Y = 2;",
    "#macro M(A)",
    "M(1)",
    "#include \"nope.inc\"",
    "#break",
    "x",
    "rgb",
    "color",
    "sphere { 0, 1 }",
    "pigment {",
    "finish {",
    "scale 0",
    "rotate 1e308",
    "translate <1,2>",
    "matrix <0,0,0,0,0,0,0,0,0,0,0,0>",
    "plane { 0, 0 }",
    "interior { ior 0 }",
    "/*",
    "*/",
    "//",
    "#switch (1) #case (1)",
    "#for (I, 0, 1e9)",
    "camera { location 0 look_at 0 }",
    "light_source { 0 }",
    "checker",
    "#undef X",
    "X",
    "union {",
    "object { X }",
    "#version 3.7;",
    "str(1, 1e9, 1e9)",
    "array[1e9]",
    "substr(\"a\", 0, 9)",
];

fn mutate(text: &str, rng: &mut Rng) -> String {
    let mut s: Vec<char> = text.chars().collect();
    for _ in 0..1 + rng.below(4) {
        let n = s.len();
        match rng.below(4) {
            0 if n > 0 => {
                let a = rng.below(n);
                let b = (a + 1 + rng.below(40)).min(n);
                s.drain(a..b);
            }
            1 if n > 0 => {
                let a = rng.below(n);
                let b = (a + 1 + rng.below(60)).min(n);
                let piece: Vec<char> = s[a..b].to_vec();
                let at = rng.below(n);
                s.splice(at..at, piece);
            }
            _ => {
                let t = TOKENS[rng.below(TOKENS.len())];
                let at = rng.below(n + 1);
                s.splice(at..at, format!(" {t} ").chars());
            }
        }
    }
    s.into_iter().collect()
}

#[test]
fn mutated_scenes_never_panic() {
    let mut sources = Vec::new();
    for dir in ["tests/povray", "scenes"] {
        for e in std::fs::read_dir(root().join(dir)).unwrap() {
            let p = e.unwrap().path();
            if matches!(p.extension().and_then(|x| x.to_str()), Some("pov" | "scn")) {
                sources.push(std::fs::read_to_string(&p).unwrap());
            }
        }
    }
    let mut rng = Rng(0x5EED_1234_ABCD_0001);
    let options = LoadOptions {
        limits: prism::Limits {
            max_iterations: 20_000,
            ..prism::Limits::default()
        },
        ..LoadOptions::default()
    };
    let dir = root().join("tests/povray");
    let mut loaded_ok = 0;
    let runs: usize = std::env::var("PRISM_FUZZ_RUNS")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(2500);
    for i in 0..runs {
        let text = mutate(&sources[i % sources.len()], &mut rng);
        match prism::load(
            Input::Text {
                name: "fuzz.scn",
                text: &text,
                dir: &dir,
            },
            &options,
        ) {
            Ok(l) => {
                loaded_ok += 1;
                let r = std::panic::catch_unwind(|| {
                    if let Ok(p) = prism::prepare(&l.scene, &prism::Antialias::off()) {
                        let opts = RenderOptions {
                            width: 8,
                            height: 6,
                            aa: prism::Antialias::off(),
                        };
                        prism::render(&p, &opts, None, None).unwrap();
                    }
                });
                assert!(r.is_ok(), "render panicked on:\n{text}");
            }
            Err(f) => {
                assert!(!f.diagnostics.is_empty());
                for d in &f.diagnostics {
                    assert_ne!(
                        d.code, "prism::internal",
                        "the interpreter panicked on:\n{text}"
                    );
                    // Every error points somewhere, except a file that could not be read at all.
                    if d.is_error() && d.code != "prism::io::read_scene" {
                        assert!(d.span.is_some(), "{} has no span on:\n{text}", d.code);
                    }
                }
            }
        }
    }
    // The mutations are not all fatal: some scenes still load and render.
    assert!(loaded_ok > 100, "only {loaded_ok} mutated scenes loaded");
}

/// Every report a load of `text` gives, drawn: its diagnostics and the size of their drawing.
fn reports(text: &str) -> (usize, usize) {
    let dir = root().join("tests/povray");
    let input = Input::Text {
        name: "nest.pov",
        text,
        dir: &dir,
    };
    let (diagnostics, sources) = match prism::load(input, &LoadOptions::default()) {
        Ok(l) => (l.warnings, l.sources),
        Err(f) => (f.diagnostics, f.sources),
    };
    let handler =
        miette::GraphicalReportHandler::new_themed(miette::GraphicalTheme::unicode_nocolor());
    let mut drawn = String::new();
    for d in &diagnostics {
        let _ = handler.render_report(&mut drawn, &prism::Report::new(d, &sources));
    }
    (diagnostics.len(), drawn.len())
}

/// Openings nested 1,000 and 5,000 deep on one line, closed or not, with an error inside: what
/// is reported grows no faster than the input (4,379 `#if`s left open once gave 4,379 errors,
/// each drawing the 35 KB line they stood on).
#[test]
fn deep_nesting_reports_grow_linearly() {
    let cases: &[(&str, &str, &str)] = &[
        ("#if (1)", "sphere { 0, }", "#end"),
        ("#if (1)", "sphere { 0, }", ""),
        ("#if (0) #else", "sphere { 0, }", "#end"),
        ("#ifdef (X)", "", ""),
        ("#while (0)", "x", "#end"),
        ("#while (0)", "x", ""),
        ("#macro M()", "x", ""),
        ("#switch (1) #case (1)", "sphere { 0, }", ""),
        ("/*", "x", ""),
        ("#declare X = (", "1", ""),
        ("#declare X = (", "1", ")"),
        ("#declare X = <", "1", ""),
        ("#declare X = <1,", "1", ">"),
        ("union {", "sphere { 0, }", "}"),
        ("union {", "sphere { 0, 1 }", ""),
        ("#macro U() union { #end U()", "sphere { 0, }", ""),
    ];
    for &(open, inner, close) in cases {
        let nest = |n: usize| {
            format!(
                "{}{inner} {}",
                format!("{open} ").repeat(n),
                format!("{close} ").repeat(n)
            )
        };
        let (small_count, small_size) = reports(&nest(1000));
        let (count, size) = reports(&nest(5000));
        assert!(
            count <= 21 && small_count <= 21,
            "{open:?}: {small_count} and {count} reports"
        );
        assert!(
            size <= 6 * small_size.max(nest(1000).len()),
            "{open:?}: reports of {small_size} bytes for 1,000 deep, {size} for 5,000"
        );
    }
}

/// A loop whose body opens a value and never closes it runs its next pass inside that value,
/// one level deeper on the stack each time: found by the fuzzer as a stack overflow (input
/// 23,105 of seed 4). Directives nested in directives' values stop at the depth limit.
#[test]
fn a_loop_inside_an_unclosed_value_stops_at_the_depth_limit() {
    let text =
        "#declare I = 0;\n#while (I < 1000000)\n  #declare I = I + 1;\n  #declare X = abs(\n#end\n";
    let dir = root().join("tests/povray");
    let input = Input::Text {
        name: "loop.pov",
        text,
        dir: &dir,
    };
    let f = prism::load(input, &LoadOptions::default()).expect_err("an unclosed value");
    assert!(
        f.diagnostics
            .iter()
            .any(|d| d.code == "prism::limit::depth"),
        "{:?}",
        f.diagnostics.iter().map(|d| &d.message).collect::<Vec<_>>()
    );
}

/// A loop that lays texture after texture on one object: found by the fuzzer as a hang (input
/// 298,844 of seed 12: `#while (1)` around an object's textures), because each layer copied all
/// those below it. Laying one on top now costs the same however many lie below, so a hundred
/// thousand load in a fraction of a second (they took hours).
#[test]
fn a_hundred_thousand_layered_textures_load() {
    let text = "sphere { 0, 1\n  #declare I = 0;\n  #while (I < 100000)\n    \
                texture { pigment { rgbt <I / 100000, 0, 0, 0.5> } }\n    \
                #declare I = I + 1;\n  #end\n}\n";
    let dir = root().join("tests/povray");
    let input = Input::Text {
        name: "layers.pov",
        text,
        dir: &dir,
    };
    let loaded = prism::load(input, &LoadOptions::default()).expect("the layers load");
    let texture = loaded.scene.objects[0].texture.as_ref().expect("textured");
    assert_eq!(texture.layers().count(), 100_000);
    // The last written is the top; each layer's red says which it was.
    let red = |t: &prism::scene::Texture| t.pigment.colour_at(DVec3::ZERO, DVec2::ZERO).rgb.x;
    let reds: Vec<f64> = texture.layers().map(red).collect();
    assert_eq!(reds[0], 0.99999);
    assert_eq!(reds[99_999], 0.0);
    assert!(reds.windows(2).all(|w| w[0] > w[1]), "layers out of order");
}
