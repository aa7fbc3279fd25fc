//! `seed()` and `rand()` draw POV-Ray 3.7's own sequence, so scenes that scatter objects with
//! `rand` put them where POV-Ray does.
//!
//! Each scene in tests/random/ prints numbers with `#debug` to 20 decimals, and the `.txt` beside
//! it is what POV-Ray 3.7.0.10 printed for it, recorded in tests/random/ with
//!
//! ```sh
//! povray +Isequences.pov -D -GA +GDsequences.txt -F +W1 +H1
//! povray +Isharing.pov -D -GA +GDsharing.txt -F +W1 +H1
//! povray +Irand_inc.pov -D -GA +GDrand_inc.txt -F +W1 +H1
//! ```
//!
//! (`+GD<file>` writes the debug stream alone to the file; `-GA` keeps the other streams off the
//! console; the 1×1 render itself is discarded.) Prism must print the same text, character for
//! character: every number equal to the 20 decimals printed.

mod common;

use common::*;

/// What Prism's `#debug` prints for a scene in tests/random/.
fn prism_debug(name: &str) -> String {
    prism_debug_with(name, &prism::LoadOptions::default())
}

fn prism_debug_with(name: &str, options: &prism::LoadOptions) -> String {
    let dir = root().join("tests/random");
    let text = std::fs::read_to_string(dir.join(format!("{name}.pov"))).unwrap();
    let input = prism::Input::Text {
        name: "test.scn",
        text: &text,
        dir: &dir,
    };
    match prism::load(input, options) {
        Ok(l) => l.debug_output,
        Err(f) => {
            let msgs: Vec<String> = f.diagnostics.iter().map(|d| d.plain(&f.sources)).collect();
            panic!("{name}.pov did not load:\n{}", msgs.join("\n"))
        }
    }
}

/// POV-Ray's recorded output for a scene in tests/random/.
fn povray_debug(name: &str) -> String {
    std::fs::read_to_string(root().join(format!("tests/random/{name}.txt"))).unwrap()
}

/// Compares line by line, so a failure names the first line that differs.
fn assert_same_lines(name: &str, prism: &str, povray: &str) {
    let (p, r): (Vec<&str>, Vec<&str>) = (prism.lines().collect(), povray.lines().collect());
    for (i, (a, b)) in p.iter().zip(&r).enumerate() {
        // The nearest "seed ..." or label line above says which stream this is.
        let context = r[..=i]
            .iter()
            .rev()
            .find(|l| l.starts_with(|c: char| c.is_alphabetic()))
            .unwrap_or(&"");
        assert_eq!(a, b, "{name}: line {} differs (under `{context}`)", i + 1);
    }
    assert_eq!(
        p.len(),
        r.len(),
        "{name}: Prism printed another number of lines"
    );
}

#[test]
fn every_stream_draws_pov_rays_numbers() {
    // 22 seeds × 100 numbers, then 347 from three interleaved streams.
    let povray = povray_debug("sequences");
    assert_eq!(povray.lines().count(), 22 * 101 + 1 + 200 + 67 + 80);
    assert_same_lines("sequences", &prism_debug("sequences"), &povray);
}

#[test]
fn copies_parameters_and_array_elements_share_the_stream_as_in_pov_ray() {
    assert_same_lines("sharing", &prism_debug("sharing"), &povray_debug("sharing"));
}

#[test]
fn rand_inc_macros_draw_pov_rays_numbers() {
    // rand.inc is POV-Ray's, not bundled with Prism: found as `prism render` finds it.
    let library = prism::lang::library::installed::discover();
    if !library.iter().any(|l| l.dir.join("rand.inc").is_file()) {
        assert!(
            std::env::var_os("PRISM_REQUIRE_POVRAY").is_none(),
            "rand.inc is not installed (povray-includes)"
        );
        eprintln!("skipped: POV-Ray's rand.inc is not installed (povray-includes)");
        return;
    }
    let options = prism::LoadOptions {
        library_paths: library,
        ..prism::LoadOptions::default()
    };
    assert_same_lines(
        "rand_inc",
        &prism_debug_with("rand_inc", &options),
        &povray_debug("rand_inc"),
    );
}

/// The numbers a scene's `#debug` lines print, one per line.
fn numbers(text: &str) -> Vec<String> {
    let l = load_text(text, &root()).unwrap();
    l.debug_output.lines().map(str::to_string).collect()
}

#[test]
fn seed_zero_starts_with_pov_rays_first_numbers() {
    // The first four numbers POV-Ray prints for `seed(0)` (in sequences.txt too), inline here
    // so the sequence can be seen: 12345/(2^32 - 1), then each state times 1812433253 plus
    // 12345, modulo 2^32, over 2^32 - 1.
    let got = numbers(
        "#declare R = seed(0);
         #for (I, 1, 4) #debug concat(str(rand(R), 0, 20), \"\\n\") #end",
    );
    assert_eq!(
        got,
        [
            "0.00000287429429657624",
            "0.46656368450880136844",
            "0.24907022883395438240",
            "0.96587604213642797024",
        ]
    );
}
