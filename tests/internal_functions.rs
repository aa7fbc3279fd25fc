//! POV-Ray's internal functions (`function { internal(N) }`, 0 to 78) against the values
//! POV-Ray 3.7 computed for them: `tests/function/internal_values.csv`, every function at
//! several points and parameter sets, its branches and its NaN clamps. Each row is checked
//! twice: called directly, and declared and called in scene text (where the pattern-block
//! rows of 77, the scene's noise generator and the f_ridged_mf pair go). The functions.inc
//! wrappers built on patterns (`tests/function/pattern_values.csv`) are checked through
//! `#include "functions.inc"`, skipped, saying so, where POV-Ray's include folder is not
//! installed, unless `PRISM_REQUIRE_POVRAY` is set.
//!
//! Agreement means |Prism - POV-Ray| <= 1e-9 max(1, |POV-Ray|).

use std::io::Write as _;
use std::path::Path;

use prism::scene::function::Internal;
use prism::scene::pattern::noise::Generator;

/// One row of a CSV of POV-Ray's values.
struct Row {
    name: String,
    number: Option<u16>,
    /// x, y, z, then the parameters (internal rows only).
    args: Vec<f64>,
    /// The same, as the CSV writes them (what POV-Ray read).
    args_text: Vec<String>,
    value: f64,
    case: String,
}

/// The fields of a CSV line; a field may be quoted, with commas inside.
fn fields(line: &str) -> Vec<String> {
    let mut out = vec![String::new()];
    let mut quoted = false;
    for c in line.chars() {
        match c {
            '"' => quoted = !quoted,
            ',' if !quoted => out.push(String::new()),
            _ => out.last_mut().unwrap().push(c),
        }
    }
    out
}

/// The rows of a CSV in tests/function: `name, internal, x, y, z, [p0..p9,] value,
/// value_exact, case`.
fn rows(file: &str) -> Vec<Row> {
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/function")
        .join(file);
    let text = std::fs::read_to_string(&path).expect("the CSV reads");
    let mut lines = text.lines();
    let header = fields(lines.next().unwrap());
    let col = |n: &str| header.iter().position(|h| h == n).unwrap();
    let (value, case) = (col("value_exact"), col("case"));
    lines
        .map(|l| {
            let f = fields(l);
            let args_text: Vec<String> = f[2..value - 1]
                .iter()
                .filter(|s| !s.is_empty())
                .cloned()
                .collect();
            Row {
                name: f[0].clone(),
                number: f[1].parse().ok(),
                args: args_text.iter().map(|s| s.parse().unwrap()).collect(),
                args_text,
                value: f[value].parse().unwrap(),
                case: f[case].clone(),
            }
        })
        .collect()
}

/// How far `got` is from POV-Ray's `want`, relative to max(1, |want|).
fn error(got: f64, want: f64) -> f64 {
    (got - want).abs() / want.abs().max(1.0)
}

const TOLERANCE: f64 = 1e-9;

/// The scene's `noise_generator` a row was recorded under (POV-Ray 3.7's default is 2).
fn scene_generator(row: &Row) -> u8 {
    match row.case.split_once("global noise_generator ") {
        Some((_, rest)) => rest[..1].parse().unwrap(),
        None => 2,
    }
}

/// A row that declares its own pattern block for internal 77.
fn pattern_block(row: &Row) -> Option<&str> {
    row.case
        .starts_with("function {")
        .then_some(row.case.as_str())
}

/// The f_ridged_mf row POV-Ray computed on a function first called with other parameters.
fn second_cache_call(row: &Row) -> bool {
    row.case.starts_with("CACHE: second call")
}

/// Loads `text` and returns what it wrote with `#debug`, one value a line.
fn debug_values(text: &str, libs: &[prism::lang::library::installed::LibraryPath]) -> Vec<f64> {
    let dir = tempfile::tempdir().unwrap();
    let opts = prism::LoadOptions {
        library_paths: libs.to_vec(),
        ..prism::LoadOptions::default()
    };
    let input = prism::Input::Text {
        name: "internal.pov",
        text,
        dir: dir.path(),
    };
    match prism::load(input, &opts) {
        Ok(l) => l
            .debug_output
            .lines()
            .map(|v| v.parse().unwrap_or_else(|_| panic!("not a number: {v}")))
            .collect(),
        Err(f) => {
            let msgs: Vec<String> = f.diagnostics.iter().map(|d| d.plain(&f.sources)).collect();
            panic!("scene did not load:\n{text}\n{}", msgs.join("\n"))
        }
    }
}

/// `#debug` of a float to 20 decimals and a line break.
fn debug_line(expr: &str) -> String {
    format!("#debug concat(str({expr}, 0, 20), \"\\n\")\n")
}

/// Checks every (row, value) pair and panics with the rows that disagree; returns how many
/// agreed and the worst relative error.
fn check<'a>(what: &str, results: impl Iterator<Item = (&'a Row, f64)>) -> (usize, f64) {
    let mut worst = 0.0f64;
    let mut n = 0;
    let mut bad = Vec::new();
    for (row, got) in results {
        let e = error(got, row.value);
        if e <= TOLERANCE {
            n += 1;
            worst = worst.max(e);
        } else {
            bad.push(format!(
                "{} {:?} ({}): Prism {got:?}, POV-Ray {:?}",
                row.name, row.args, row.case, row.value
            ));
        }
    }
    assert!(
        bad.is_empty(),
        "{what}: {} rows disagree with POV-Ray:\n{}",
        bad.len(),
        bad.join("\n")
    );
    let _ = writeln!(
        std::io::stderr(),
        "{what}: {n} rows agree with POV-Ray, worst relative error {worst:e}"
    );
    (n, worst)
}

#[test]
fn every_internal_function_called_directly_gives_povrays_value() {
    let all = rows("internal_values.csv");
    assert_eq!(all.len(), 382);
    let direct: Vec<&Row> = all
        .iter()
        .filter(|r| pattern_block(r).is_none() && !second_cache_call(r))
        .collect();
    let mut numbers: Vec<u16> = direct.iter().map(|r| r.number.unwrap()).collect();
    numbers.sort();
    numbers.dedup();
    assert_eq!(
        numbers,
        (0..=78).collect::<Vec<_>>(),
        "a row for every number"
    );
    let mut exact = 0;
    let results = direct.iter().map(|row| {
        let g = match scene_generator(row) {
            1 => Generator::Original,
            3 => Generator::Perlin,
            _ => Generator::RangeCorrected,
        };
        let f = Internal::new(row.number.unwrap().into(), g).unwrap();
        assert_eq!(f.name(), row.name.trim_matches(['(', ')']), "{}", row.name);
        assert_eq!(3 + f.extra_params(), row.args.len(), "{}", row.name);
        let v = f.eval(&row.args);
        if v.to_bits() == row.value.to_bits() {
            exact += 1;
        }
        (*row, v)
    });
    let (n, _) = check("called directly", results);
    let _ = writeln!(std::io::stderr(), "{exact} of {n} bit for bit");
}

#[test]
fn every_internal_function_declared_in_a_scene_gives_povrays_value() {
    let all = rows("internal_values.csv");
    let mut got = Vec::new();
    let mut checked = Vec::new();
    for row in all.iter().filter(|r| !second_cache_call(r)) {
        let body = match pattern_block(row) {
            Some(b) => b.trim_start_matches("function").trim().to_string(),
            None => format!("{{ internal({}) }}", row.number.unwrap()),
        };
        let text = format!(
            "global_settings {{ noise_generator {} }}\n#declare F = function {body}\n{}",
            scene_generator(row),
            debug_line(&format!("F({})", row.args_text.join(", ")))
        );
        got.push(debug_values(&text, &[])[0]);
        checked.push(row);
    }
    check(
        "declared in a scene",
        checked.into_iter().zip(got.iter().copied()),
    );
}

/// POV-Ray computes f_ridged_mf's octave weights from the H and lacunarity of the first call
/// of each declared function and reuses them for every later call. Prism computes
/// them from each call's own parameters (see internal.rs), so the second of the CSV's two
/// CACHE rows, which POV-Ray evaluated after a call with other parameters, is checked against
/// what POV-Ray gives those parameters on a fresh function (the "benchmark floor" row). The
/// first row is POV-Ray's value as it is.
#[test]
fn ridged_mf_weights_come_from_each_calls_own_parameters() {
    let all = rows("internal_values.csv");
    let cache: Vec<&Row> = all
        .iter()
        .filter(|r| r.case.starts_with("CACHE:"))
        .collect();
    assert_eq!(cache.len(), 2);
    let fresh = all
        .iter()
        .find(|r| r.number == Some(59) && !r.case.starts_with("CACHE:") && r.args == cache[1].args)
        .expect("a fresh-function row with the second call's parameters");
    let call = |r: &Row| format!("F({})", r.args_text.join(", "));
    let text = format!(
        "#declare F = function {{ internal(59) }}\n{}{}",
        debug_line(&call(cache[0])),
        debug_line(&call(cache[1]))
    );
    let v = debug_values(&text, &[]);
    assert!(
        error(v[0], cache[0].value) <= TOLERANCE,
        "{} {}",
        v[0],
        cache[0].value
    );
    assert!(
        error(v[1], fresh.value) <= TOLERANCE,
        "{} {}",
        v[1],
        fresh.value
    );
    // And the difference from POV-Ray's cached value is the cache, not noise: it is large.
    assert!(error(v[1], cache[1].value) > 1e-3);
}

#[test]
fn functions_inc_pattern_wrappers_give_povrays_values() {
    let libs = prism::lang::library::installed::discover();
    if !libs.iter().any(|l| l.dir.join("functions.inc").is_file()) {
        assert!(
            std::env::var_os("PRISM_REQUIRE_POVRAY").is_none(),
            "POV-Ray's include folder was not found through povray.ini"
        );
        let _ = writeln!(
            std::io::stderr(),
            "SKIPPED the functions.inc wrappers (tests/internal_functions.rs): POV-Ray's \
             include folder is not installed; apt-get install povray povray-includes to run it"
        );
        return;
    }
    let all = rows("pattern_values.csv");
    assert_eq!(all.len(), 106);
    let mut text = String::from("#include \"functions.inc\"\n");
    for row in &all {
        // `f_hexagon.gray` is a pigment function's channel: f_hexagon(x, y, z).gray.
        let (name, channel) = match row.name.split_once('.') {
            Some((n, c)) => (n, format!(".{c}")),
            None => (row.name.as_str(), String::new()),
        };
        text += &debug_line(&format!("{name}({}){channel}", row.args_text.join(", ")));
    }
    let got = debug_values(&text, &libs);
    assert_eq!(got.len(), all.len());
    check("functions.inc wrappers", all.iter().zip(got));
}
