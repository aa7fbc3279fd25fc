//! What a `#while` or `#for` pass costs, Prism against POV-Ray: each loop scene is loaded as
//! `prism check` loads it, and parsed by POV-Ray when it is installed (`povray -D +W1 +H1`,
//! one pixel rendered; its time is mostly the parse). Prints a table of CPU seconds (from
//! /proc/self/stat, so that other work on a shared machine counts less; wall time elsewhere).
//!
//! ```text
//! cargo run --release --example loop_cost [-- --passes N]
//! ```

use std::path::Path;
use std::process::Command;
use std::time::Instant;

/// CPU seconds of this process and of its waited-for children, if Linux says.
fn cpu() -> Option<(f64, f64)> {
    let stat = std::fs::read_to_string("/proc/self/stat").ok()?;
    // The fields after the command name (in parentheses), from field 3 (the state) on:
    // utime, stime, cutime and cstime are fields 14 to 17.
    let f: Vec<&str> = stat.rsplit_once(')')?.1.split_whitespace().collect();
    let field = |n: usize| f.get(n - 3).and_then(|x| x.parse::<f64>().ok());
    let tick = 100.0;
    Some((
        (field(14)? + field(15)?) / tick,
        (field(16)? + field(17)?) / tick,
    ))
}

/// Seconds `f` takes: CPU of this process (`own`) or of its children, else wall.
fn time(own: bool, f: impl FnOnce() -> bool) -> Option<f64> {
    let (c0, t0) = (cpu(), Instant::now());
    let ok = f();
    let wall = t0.elapsed().as_secs_f64();
    let spent = match (c0, cpu()) {
        (Some(a), Some(b)) if own => b.0 - a.0,
        (Some(a), Some(b)) => b.1 - a.1,
        _ => wall,
    };
    ok.then_some(spent)
}

fn scenes(n: u64) -> Vec<(&'static str, String)> {
    vec![
        (
            "#while, I = I + 1",
            format!("#declare I = 0;\n#while (I < {n})\n  #declare I = I + 1;\n#end\n"),
        ),
        ("#for, empty body", format!("#for (I, 1, {n})\n#end\n")),
        (
            "#while, three names",
            format!(
                "#declare I = 0; #declare S = 0; #declare Step = 1;\n\
                 #while (I < {n} & S >= 0)\n  #declare S = S + I * Step;\n  #declare I = I + Step;\n#end\n"
            ),
        ),
        (
            "#while, macro call",
            format!(
                "#macro Inc(A) A + 1 #end\n#declare I = 0;\n\
                 #while (I < {n})\n  #declare I = Inc(I);\n#end\n"
            ),
        ),
        (
            "#while, untaken #if of 50 #ifs",
            format!(
                "#declare I = 0;\n#while (I < {n})\n  #if (I < 0)\n{}  #end\n  #declare I = I + 1;\n#end\n",
                "    #if (1) #declare J = 1; #end\n".repeat(50)
            ),
        ),
    ]
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let passes: u64 = args
        .iter()
        .position(|a| a == "--passes")
        .and_then(|i| args.get(i + 1))
        .and_then(|v| v.parse().ok())
        .unwrap_or(1_000_000);
    let dir = std::env::temp_dir().join(format!("prism-loop-cost-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("a temporary folder");
    let options = prism::LoadOptions {
        limits: prism::Limits {
            max_iterations: passes * 2 + 10,
            ..prism::Limits::default()
        },
        ..prism::LoadOptions::default()
    };
    let povray = Path::new("/usr/bin/povray").exists();
    println!("{passes} passes of each loop\n");
    println!("| loop | Prism CPU s | ns a pass | POV-Ray CPU s | ns a pass |");
    println!("| --- | ---: | ---: | ---: | ---: |");
    for (name, text) in scenes(passes) {
        let file = dir.join("loop.pov");
        std::fs::write(&file, &text).expect("a scene file");
        let mut failed = None;
        let prism_s = time(true, || {
            match prism::load(prism::Input::File(&file), &options) {
                Ok(_) => true,
                Err(f) => {
                    failed = f.diagnostics.first().map(|d| d.message.clone());
                    false
                }
            }
        });
        let Some(prism_s) = prism_s else {
            println!("| {name} | failed: {} | | | |", failed.unwrap_or_default());
            continue;
        };
        let pov = povray.then(|| {
            time(false, || {
                Command::new("/usr/bin/povray")
                    .args(["-D", "+W1", "+H1", "-GA", "+O/dev/null"])
                    .arg(&file)
                    .current_dir(&dir)
                    .output()
                    .is_ok_and(|o| o.status.success())
            })
        });
        let ns = |s: f64| s * 1e9 / passes as f64;
        match pov.flatten() {
            Some(p) => println!(
                "| {name} | {prism_s:.3} | {:.0} | {p:.3} | {:.0} |",
                ns(prism_s),
                ns(p)
            ),
            None => println!("| {name} | {prism_s:.3} | {:.0} | - | - |", ns(prism_s)),
        }
    }
    let _ = std::fs::remove_dir_all(&dir);
}
