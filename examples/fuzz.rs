//! The scene-language fuzzer: real scenes (tests/povray, scenes and POV-Ray's sample scenes),
//! mutated token by token and byte by byte, each loaded as `prism check` loads a file, in worker
//! child processes, so that a panic, a hang or a memory blow-up is recorded and the run goes on.
//!
//! ```text
//! cargo run --profile fuzz --example fuzz -- [--seed S] [--count N] [--jobs J] [--out DIR]
//!     [--examples DIR | --no-examples] [--timeout SECS] [--mem-kb KB] [--batch B] [--keep K]
//!     [--max-bytes N] [--unbalanced N]
//! cargo run --profile fuzz --example fuzz -- --reduce FILE --dir DIR [--timeout SECS]
//! cargo run --profile fuzz --example fuzz -- --selftest
//! ```
//!
//! The `fuzz` profile is `release` with overflow checks and debug assertions, so that arithmetic
//! that would wrap unseen in a release build is caught too (`--release` works as well).
//!
//! Input `i` of a run depends on `--seed` and `i` alone (and on the corpus). Every failing input
//! is written to the output folder (default /tmp/prism-fuzz; at most `--keep` of each distinct
//! failure, default 100) with a note saying what failed, where, the mutations that made it, and
//! how to run it again with `prism check`; `summary.txt` there holds the table printed at the end.
//!
//! Defaults: 100,000 inputs, seed 1, 2 jobs, 10 s of CPU time before an input counts as hung, 4,000,000 KiB
//! of address space a child (`ulimit -v`), seed files up to 1,000,000 bytes. `--unbalanced N`
//! (default 5,000) is how many unclosed openings, and how deep nested directives and comments, the
//! nesting mutation makes (see `fuzz::Corpus::unbalanced_max`).
//!
//! `--reduce` shrinks a failing input while it fails the same way (for a hang each try that
//! still hangs costs `--timeout`, so give a small one). `--selftest` makes a worker panic, hang,
//! run out of memory, overflow its stack and abort, and checks that each is counted as such.
//!
//! How the children work: each job has one worker child (this program with the hidden flag
//! `--worker`, under `sh -c 'ulimit -v KB && exec ...'`). The parent writes a batch of inputs to a
//! file and names it on the child's standard input; the child says `S i` before input `i` and
//! `D i ...` after it. A child that says nothing for `--timeout` seconds of its own CPU time after
//! `S i` (or ten times that of wall time) is killed and input `i` counted as a hang; one that
//! dies is read for why (its standard error) and restarted after the input it died on. A panic does not kill the child: `prism::load` interprets on a
//! thread of its own and returns an error when that thread panics, and the worker's panic hook
//! records the message, the place and the backtrace.

#[path = "../tests/common/fuzz.rs"]
mod fuzz;

use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::io::{BufRead, BufReader, Read as _, Write as _};
use std::path::{Path, PathBuf};
use std::process::{Child, Command, ExitCode, Stdio};
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::mpsc::{Receiver, RecvTimeoutError, channel};
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

use fuzz::{Corpus, Outcome};

#[derive(Clone)]
struct Options {
    seed: u64,
    count: u64,
    jobs: usize,
    out: PathBuf,
    examples: Option<PathBuf>,
    timeout: Duration,
    mem_kb: u64,
    batch: u64,
    keep: usize,
    max_bytes: u64,
    unbalanced: usize,
    reduce: Option<PathBuf>,
    dir: Option<PathBuf>,
    selftest: bool,
}

fn usage() -> ExitCode {
    eprintln!(
        "usage: fuzz [--seed S] [--count N] [--jobs J] [--out DIR] [--examples DIR | --no-examples]\n\
         \x20           [--timeout SECS] [--mem-kb KB] [--batch B] [--keep K] [--max-bytes N]\n\
         \x20           [--unbalanced N]\n\
         \x20      fuzz --reduce FILE --dir DIR [--timeout SECS] [--mem-kb KB]"
    );
    ExitCode::from(2)
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    if args.first().map(String::as_str) == Some("--worker") {
        return worker();
    }
    let mut o = Options {
        seed: 1,
        count: 100_000,
        jobs: 2,
        out: PathBuf::from("/tmp/prism-fuzz"),
        examples: Some(PathBuf::from(fuzz::DEFAULT_EXAMPLES)),
        timeout: Duration::from_secs(10),
        mem_kb: 4_000_000,
        batch: 500,
        keep: 100,
        max_bytes: 1_000_000,
        unbalanced: 5000,
        reduce: None,
        dir: None,
        selftest: false,
    };
    let mut it = args.iter();
    while let Some(a) = it.next() {
        let mut value = || it.next().cloned().unwrap_or_default();
        let ok = match a.as_str() {
            "--seed" => value().parse().map(|v| o.seed = v).is_ok(),
            "--count" => value().parse().map(|v| o.count = v).is_ok(),
            "--jobs" => value().parse().map(|v: usize| o.jobs = v.max(1)).is_ok(),
            "--out" => {
                o.out = PathBuf::from(value());
                true
            }
            "--examples" => {
                o.examples = Some(PathBuf::from(value()));
                true
            }
            "--no-examples" => {
                o.examples = None;
                true
            }
            "--timeout" => value()
                .parse()
                .map(|v: f64| o.timeout = Duration::from_secs_f64(v))
                .is_ok(),
            "--mem-kb" => value().parse().map(|v| o.mem_kb = v).is_ok(),
            "--batch" => value().parse().map(|v: u64| o.batch = v.max(1)).is_ok(),
            "--keep" => value().parse().map(|v| o.keep = v).is_ok(),
            "--max-bytes" => value().parse().map(|v| o.max_bytes = v).is_ok(),
            "--unbalanced" => value().parse().map(|v| o.unbalanced = v).is_ok(),
            "--reduce" => {
                o.reduce = Some(PathBuf::from(value()));
                true
            }
            "--selftest" => {
                o.selftest = true;
                true
            }
            "--dir" => {
                o.dir = Some(PathBuf::from(value()));
                true
            }
            _ => false,
        };
        if !ok {
            return usage();
        }
    }
    let result = match &o.reduce {
        _ if o.selftest => selftest(&o),
        Some(file) => reduce(&o, file),
        None => run(&o),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("fuzz: {e}");
            ExitCode::FAILURE
        }
    }
}

// ---------------------------------------------------------------------------------------------
// The worker
// ---------------------------------------------------------------------------------------------

/// One line of the protocol: no newlines in it.
fn escape(s: &str) -> String {
    s.replace('\\', "\\\\")
        .replace('\n', "\\n")
        .replace('\t', "\\t")
}

fn unescape(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    let mut chars = s.chars();
    while let Some(c) = chars.next() {
        if c == '\\' {
            match chars.next() {
                Some('n') => out.push('\n'),
                Some('t') => out.push('\t'),
                Some(c) => out.push(c),
                None => {}
            }
        } else {
            out.push(c);
        }
    }
    out
}

/// A batch file: for each input a line `index<TAB>length<TAB>name<TAB>dir`, then its bytes.
struct Job {
    index: u64,
    name: String,
    dir: PathBuf,
    bytes: Vec<u8>,
}

fn write_batch(path: &Path, jobs: &[Job]) -> std::io::Result<()> {
    let mut f = std::io::BufWriter::new(std::fs::File::create(path)?);
    for j in jobs {
        writeln!(
            f,
            "{}\t{}\t{}\t{}",
            j.index,
            j.bytes.len(),
            j.name,
            j.dir.display()
        )?;
        f.write_all(&j.bytes)?;
    }
    f.flush()
}

fn read_batch(path: &Path) -> std::io::Result<Vec<Job>> {
    let data = std::fs::read(path)?;
    let mut jobs = Vec::new();
    let mut at = 0;
    let bad = || std::io::Error::other("bad batch file");
    while at < data.len() {
        let nl = data[at..]
            .iter()
            .position(|&b| b == b'\n')
            .ok_or_else(bad)?
            + at;
        let head = std::str::from_utf8(&data[at..nl]).map_err(|_| bad())?;
        let mut parts = head.splitn(4, '\t');
        let (Some(index), Some(len), Some(name), Some(dir)) =
            (parts.next(), parts.next(), parts.next(), parts.next())
        else {
            return Err(bad());
        };
        let index: u64 = index.parse().map_err(|_| bad())?;
        let len: usize = len.parse().map_err(|_| bad())?;
        let start = nl + 1;
        let bytes = data.get(start..start + len).ok_or_else(bad)?.to_vec();
        at = start + len;
        jobs.push(Job {
            index,
            name: name.to_string(),
            dir: PathBuf::from(dir),
            bytes,
        });
    }
    Ok(jobs)
}

/// The child: reads `BATCH-FILE FIRST` lines from standard input, runs the batch's inputs from
/// position FIRST on, and reports on standard output.
fn worker() -> ExitCode {
    fuzz::install_panic_hook();
    let options = fuzz::load_options();
    let selftest = std::env::var_os(SELFTEST_VAR).is_some();
    let stdin = std::io::stdin();
    let mut out = std::io::stdout().lock();
    for line in stdin.lock().lines() {
        let Ok(line) = line else { break };
        let Some((path, first)) = line.rsplit_once(' ') else {
            break;
        };
        let first: usize = first.parse().unwrap_or(0);
        let jobs = match read_batch(Path::new(path)) {
            Ok(j) => j,
            Err(e) => {
                let _ = writeln!(out, "X {}", escape(&e.to_string()));
                let _ = out.flush();
                continue;
            }
        };
        for j in jobs.iter().skip(first) {
            let _ = writeln!(out, "S {}", j.index);
            let _ = out.flush();
            let started = Instant::now();
            let outcome = match selftest.then(|| j.bytes.strip_prefix(SELFTEST)).flatten() {
                Some(what) => selftest_input(what),
                None => fuzz::check(&j.name, &j.bytes, &j.dir, &options),
            };
            let ms = started.elapsed().as_millis();
            let _ = match outcome {
                Outcome::Loaded => writeln!(out, "D {} {ms} ok", j.index),
                Outcome::Rejected => writeln!(out, "D {} {ms} rejected", j.index),
                Outcome::Unparsed => writeln!(out, "D {} {ms} unparsed", j.index),
                Outcome::Internal(m) => {
                    writeln!(out, "D {} {ms} internal\t{}", j.index, escape(&m))
                }
                Outcome::Panic(p) => writeln!(
                    out,
                    "D {} {ms} panic\t{}\t{}\t{}\t{}",
                    j.index,
                    escape(&p.message),
                    escape(&p.location),
                    escape(&p.frame),
                    escape(&p.backtrace)
                ),
            };
        }
        let _ = writeln!(out, "E");
        let _ = out.flush();
    }
    ExitCode::SUCCESS
}

/// With this variable set, a worker takes an input that starts with `SELFTEST` as an order to
/// fail in the way the rest names: how `--selftest` checks that every kind of failure is seen.
const SELFTEST_VAR: &str = "PRISM_FUZZ_SELFTEST";
const SELFTEST: &[u8] = b"PRISM-FUZZ-SELFTEST ";

fn selftest_input(what: &[u8]) -> Outcome {
    match what {
        b"panic" => {
            let _ = std::thread::spawn(|| panic!("a self-test panic")).join();
            fuzz::take_panic().map_or(Outcome::Loaded, Outcome::Panic)
        }
        // A loop that spins (as a parser that never advances does), and one that waits (as a
        // deadlock does): the first is caught by its CPU time, the second by wall time.
        b"hang" => {
            let mut n = 0u64;
            loop {
                n = std::hint::black_box(n.wrapping_add(1));
            }
        }
        b"sleep" => loop {
            std::thread::sleep(Duration::from_secs(1));
        },
        b"memory" => {
            let v: Vec<u8> = Vec::with_capacity(std::hint::black_box(64 << 30));
            Outcome::Internal(format!("allocated {}", v.capacity()))
        }
        b"stack" => {
            fn deeper(n: u64) -> u64 {
                if n == u64::MAX {
                    return 0;
                }
                let a = std::hint::black_box([n; 64]);
                deeper(n + 1).wrapping_add(a[7])
            }
            Outcome::Internal(deeper(0).to_string())
        }
        _ => std::process::abort(),
    }
}

/// Runs one input of each kind of failure, between good ones, and checks what each is counted as.
fn selftest(o: &Options) -> Result<(), String> {
    let work = std::env::temp_dir().join(format!("prism-fuzz-selftest-{}", std::process::id()));
    std::fs::create_dir_all(&work).map_err(|e| e.to_string())?;
    let good = b"sphere { 0, 1 pigment { rgb 1 } }".to_vec();
    let bad = b"sphere { 0, }".to_vec();
    let order: &[(&[u8], &str)] = &[
        (&good, "ok"),
        (b"panic", "panic"),
        (&bad, "rejected"),
        (b"hang", "hang"),
        (&good, "ok"),
        (b"sleep", "hang"),
        (b"memory", "memory"),
        (b"stack", "stack-overflow"),
        (b"abort", "crash"),
        (&bad, "rejected"),
    ];
    let jobs: Vec<Job> = order
        .iter()
        .enumerate()
        .map(|(i, (what, _))| Job {
            index: i as u64,
            name: "selftest.pov".into(),
            dir: work.clone(),
            bytes: if what.starts_with(b"sphere") {
                what.to_vec()
            } else {
                [SELFTEST, what].concat()
            },
        })
        .collect();
    let batch = work.join("batch.bin");
    write_batch(&batch, &jobs).map_err(|e| e.to_string())?;
    let mut worker = None;
    let o2 = Options {
        timeout: Duration::from_secs(2),
        ..o.clone()
    };
    let results = run_batch(
        &mut worker,
        &batch,
        &jobs,
        &work.join("worker.stderr"),
        &o2,
        true,
    )?;
    let mut wrong = Vec::new();
    for ((r, _), (what, want)) in results.iter().zip(order) {
        let got = match r {
            Result1::Ok => "ok",
            Result1::Rejected | Result1::Unparsed => "rejected",
            Result1::Failed(f) => f.kind,
        };
        println!(
            "{:<16} counted as {got}",
            String::from_utf8_lossy(&what[..what.len().min(12)])
        );
        if let Result1::Failed(f) = r {
            println!("                 {} {}", f.message, f.frame);
        }
        if got != *want {
            wrong.push(format!("{want} counted as {got}"));
        }
    }
    if let Some(w) = worker {
        let _ = w.post_mortem(true);
    }
    let _ = std::fs::remove_dir_all(&work);
    if wrong.is_empty() {
        println!("self-test passed");
        Ok(())
    } else {
        Err(format!("self-test failed: {}", wrong.join(", ")))
    }
}

// ---------------------------------------------------------------------------------------------
// The parent's side of a worker
// ---------------------------------------------------------------------------------------------

/// What became of one input.
#[derive(Clone, Debug)]
enum Result1 {
    Ok,
    Rejected,
    Unparsed,
    Failed(Failure),
}

#[derive(Clone, Debug)]
struct Failure {
    /// `panic`, `hang`, `memory`, `stack-overflow`, `crash` or `internal`.
    kind: &'static str,
    message: String,
    location: String,
    frame: String,
    detail: String,
}

impl Failure {
    fn signature(&self) -> String {
        fuzz::signature(self.kind, &self.message, &self.frame)
    }
}

struct Worker {
    child: Child,
    lines: Receiver<String>,
    stderr_path: PathBuf,
}

impl Worker {
    fn spawn(stderr_path: &Path, mem_kb: u64, selftest: bool) -> Result<Worker, String> {
        let me = std::env::current_exe().map_err(|e| e.to_string())?;
        let stderr = std::fs::File::create(stderr_path).map_err(|e| e.to_string())?;
        let mut command = Command::new("sh");
        if selftest {
            command.env(SELFTEST_VAR, "1");
        } else {
            command.env_remove(SELFTEST_VAR);
        }
        let mut child = command
            .arg("-c")
            .arg(format!("ulimit -v {mem_kb} && exec \"$0\" --worker"))
            .arg(&me)
            .stdin(Stdio::piped())
            .stdout(Stdio::piped())
            .stderr(Stdio::from(stderr))
            .spawn()
            .map_err(|e| format!("cannot start a worker: {e}"))?;
        let stdout = child.stdout.take().ok_or("no worker stdout")?;
        let (tx, rx) = channel();
        std::thread::spawn(move || {
            for line in BufReader::new(stdout).lines() {
                let Ok(line) = line else { break };
                if tx.send(line).is_err() {
                    break;
                }
            }
        });
        Ok(Worker {
            child,
            lines: rx,
            stderr_path: stderr_path.to_path_buf(),
        })
    }

    /// The CPU time the child has used so far (user and system, all its threads), from
    /// `/proc/PID/stat`; `None` where that cannot be read (then only wall time counts).
    fn cpu_time(&self) -> Option<Duration> {
        let stat = std::fs::read_to_string(format!("/proc/{}/stat", self.child.id())).ok()?;
        // Fields after the command name, which is in parentheses and may hold spaces.
        let rest = &stat[stat.rfind(')')? + 2..];
        let mut fields = rest.split(' ');
        // utime and stime are fields 14 and 15 of the line, 12 and 13 after the name.
        let utime: u64 = fields.nth(11)?.parse().ok()?;
        let stime: u64 = fields.next()?.parse().ok()?;
        // Linux reports these in USER_HZ ticks, which is 100 a second on every platform.
        Some(Duration::from_millis((utime + stime) * 10))
    }

    /// How long the input started at `started` (when the child had used `cpu0`) has taken,
    /// as a hang is measured: the child's own CPU time, so that a machine busy with other work
    /// does not make a slow input look hung. Wall time counts instead where CPU time cannot be
    /// read, and once ten timeouts of wall time have passed.
    fn time_used(&self, started: Instant, cpu0: Option<Duration>, timeout: Duration) -> Duration {
        let wall = started.elapsed();
        match (cpu0, self.cpu_time()) {
            (Some(a), Some(b)) if wall < timeout * 10 => b.saturating_sub(a),
            _ => wall,
        }
    }

    fn send(&mut self, batch: &Path, first: usize) -> bool {
        let Some(stdin) = self.child.stdin.as_mut() else {
            return false;
        };
        writeln!(stdin, "{} {first}", batch.display())
            .and_then(|_| stdin.flush())
            .is_ok()
    }

    /// Why the child died (it has, or is killed now).
    fn post_mortem(mut self, killed: bool) -> (String, String) {
        if killed {
            let _ = self.child.kill();
        }
        let status = self.child.wait().map(|s| s.to_string()).unwrap_or_default();
        let mut err = String::new();
        if let Ok(mut f) = std::fs::File::open(&self.stderr_path) {
            let mut buf = Vec::new();
            let _ = f.read_to_end(&mut buf);
            let tail = buf.len().saturating_sub(4000);
            err = String::from_utf8_lossy(&buf[tail..]).into_owned();
        }
        (status, err)
    }
}

/// A batch's results, by position in it.
fn run_batch(
    worker: &mut Option<Worker>,
    batch: &Path,
    jobs: &[Job],
    stderr_path: &Path,
    o: &Options,
    selftest: bool,
) -> Result<Vec<(Result1, u64)>, String> {
    let mut results: Vec<Option<(Result1, u64)>> = vec![None; jobs.len()];
    let first_index = jobs.first().map_or(0, |j| j.index);
    let mut next = 0usize;
    while next < jobs.len() {
        if worker.is_none() {
            *worker = Some(Worker::spawn(stderr_path, o.mem_kb, selftest)?);
        }
        let w = worker.as_mut().unwrap();
        if !w.send(batch, next) {
            let (status, err) = worker.take().unwrap().post_mortem(true);
            return Err(format!("a worker would not take work ({status}): {err}"));
        }
        // The input being worked on: its place, when it started, and the child's CPU time then.
        let mut current: Option<(usize, Instant, Option<Duration>)> = None;
        let died = loop {
            let wait = match current {
                Some((_, t, cpu0)) => {
                    let used = w.time_used(t, cpu0, o.timeout);
                    o.timeout
                        .saturating_sub(used)
                        .max(Duration::from_millis(if used < o.timeout { 50 } else { 0 }))
                }
                None => Duration::from_secs(600),
            };
            match w.lines.recv_timeout(wait) {
                Ok(line) => {
                    let (tag, rest) = line.split_once(' ').unwrap_or((line.as_str(), ""));
                    match tag {
                        "S" => {
                            let i: u64 = rest.parse().map_err(|_| format!("bad line {line}"))?;
                            let pos = (i - first_index) as usize;
                            current = Some((pos, Instant::now(), w.cpu_time()));
                        }
                        "D" => {
                            let (pos, _, _) = current.take().ok_or("D without S")?;
                            results[pos] = Some(parse_done(rest));
                            next = pos + 1;
                        }
                        "E" => break None,
                        "X" => return Err(format!("worker: {}", unescape(rest))),
                        _ => return Err(format!("worker said {line:?}")),
                    }
                }
                Err(RecvTimeoutError::Timeout) => {
                    if let Some((_, t, cpu0)) = current {
                        if w.time_used(t, cpu0, o.timeout) < o.timeout {
                            continue;
                        }
                        break Some(true);
                    }
                    return Err("a worker went quiet between inputs".into());
                }
                Err(RecvTimeoutError::Disconnected) => break Some(false),
            }
        };
        let Some(killed) = died else {
            if next < jobs.len() {
                return Err("a worker ended a batch early".into());
            }
            break;
        };
        let w = worker.take().unwrap();
        let (status, err) = w.post_mortem(killed);
        let Some((pos, started, _)) = current else {
            return Err(format!("a worker died between inputs ({status}): {err}"));
        };
        let ms = started.elapsed().as_millis() as u64;
        let failure = if killed {
            Failure {
                kind: "hang",
                message: format!(
                    "no answer in {:.0} s of CPU time (or {:.0} s of wall time)",
                    o.timeout.as_secs_f64(),
                    o.timeout.as_secs_f64() * 10.0
                ),
                location: String::new(),
                frame: String::new(),
                detail: String::new(),
            }
        } else {
            classify_death(&status, &err)
        };
        results[pos] = Some((Result1::Failed(failure), ms));
        next = pos + 1;
    }
    Ok(results.into_iter().map(|r| r.unwrap()).collect())
}

fn classify_death(status: &str, err: &str) -> Failure {
    let line = |needle: &str| {
        err.lines()
            .find(|l| l.contains(needle))
            .unwrap_or(needle)
            .trim()
            .to_string()
    };
    let (kind, message) = if err.contains("memory allocation of") {
        ("memory", line("memory allocation of"))
    } else if err.contains("overflowed its stack") {
        ("stack-overflow", line("overflowed its stack"))
    } else {
        ("crash", format!("the worker died: {status}"))
    };
    Failure {
        kind,
        message,
        location: String::new(),
        frame: String::new(),
        detail: format!("worker status: {status}\nworker stderr (tail):\n{err}"),
    }
}

fn parse_done(rest: &str) -> (Result1, u64) {
    // `index ms what[\tfields...]`
    let mut head = rest.splitn(3, ' ');
    let _index = head.next();
    let ms: u64 = head.next().and_then(|m| m.parse().ok()).unwrap_or(0);
    let tail = head.next().unwrap_or("");
    let mut fields = tail.split('\t');
    let what = fields.next().unwrap_or("");
    let mut f = || unescape(fields.next().unwrap_or(""));
    let r = match what {
        "ok" => Result1::Ok,
        "rejected" => Result1::Rejected,
        "unparsed" => Result1::Unparsed,
        "internal" => {
            let message = f();
            Result1::Failed(Failure {
                kind: if message.contains("cannot start the interpreter") {
                    "memory"
                } else {
                    "internal"
                },
                message,
                location: String::new(),
                frame: String::new(),
                detail: String::new(),
            })
        }
        _ => {
            let message = f();
            let location = f();
            let frame = f();
            let detail = f();
            Result1::Failed(Failure {
                kind: "panic",
                message,
                location,
                frame,
                detail,
            })
        }
    };
    (r, ms)
}

// ---------------------------------------------------------------------------------------------
// The run
// ---------------------------------------------------------------------------------------------

#[derive(Default)]
struct Tally {
    run: u64,
    loaded: u64,
    rejected: u64,
    unparsed: u64,
    slow: u64,
    by_kind: BTreeMap<&'static str, u64>,
    /// Signature → (count, the first failure, its input index, files written).
    distinct: BTreeMap<String, (u64, Failure, u64, usize)>,
}

fn corpus_dirs(o: &Options) -> Vec<PathBuf> {
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    let mut dirs = vec![root.join("tests/povray"), root.join("scenes")];
    if let Some(e) = &o.examples {
        if e.is_dir() {
            dirs.push(e.clone());
        } else {
            eprintln!("fuzz: {} is not there; fuzzing without it", e.display());
        }
    }
    dirs
}

fn load_corpus(o: &Options) -> Result<Corpus, String> {
    let mut corpus = Corpus::load(&corpus_dirs(o), o.max_bytes);
    corpus.unbalanced_max = o.unbalanced;
    if corpus.seeds.is_empty() {
        return Err("no scene files to mutate".into());
    }
    Ok(corpus)
}

fn run(o: &Options) -> Result<(), String> {
    let corpus = load_corpus(o)?;
    let work = o.out.join("work");
    std::fs::create_dir_all(&work).map_err(|e| format!("{}: {e}", work.display()))?;
    eprintln!(
        "fuzz: {} seed files ({} left out as larger than {} bytes), {} inputs, seed {}, {} jobs",
        corpus.seeds.len(),
        corpus.skipped.len(),
        o.max_bytes,
        o.count,
        o.seed,
        o.jobs
    );
    let next = AtomicU64::new(0);
    let tally = Mutex::new(Tally::default());
    let started = Instant::now();
    let last_print = Mutex::new(Instant::now());
    let corpus = Arc::new(corpus);
    let errors: Vec<String> = std::thread::scope(|s| {
        let handles: Vec<_> = (0..o.jobs)
            .map(|job| {
                let (next, tally, corpus, work, last_print) =
                    (&next, &tally, &corpus, &work, &last_print);
                s.spawn(move || -> Result<(), String> {
                    let batch_path = work.join(format!("batch-{job}.bin"));
                    let stderr_path = work.join(format!("worker-{job}.stderr"));
                    let mut worker: Option<Worker> = None;
                    loop {
                        let start = next.fetch_add(o.batch, Ordering::Relaxed);
                        if start >= o.count {
                            break;
                        }
                        let end = (start + o.batch).min(o.count);
                        let mutants: Vec<fuzz::Mutant> = (start..end)
                            .map(|i| fuzz::make_input(corpus, o.seed, i))
                            .collect();
                        let jobs: Vec<Job> = mutants
                            .iter()
                            .zip(start..end)
                            .map(|(m, index)| {
                                let seed = &corpus.seeds[m.seed];
                                Job {
                                    index,
                                    name: seed.name(),
                                    dir: seed.dir().to_path_buf(),
                                    bytes: m.bytes.clone(),
                                }
                            })
                            .collect();
                        write_batch(&batch_path, &jobs)
                            .map_err(|e| format!("{}: {e}", batch_path.display()))?;
                        let results =
                            run_batch(&mut worker, &batch_path, &jobs, &stderr_path, o, false)?;
                        let mut t = tally.lock().unwrap();
                        for ((r, ms), (m, index)) in
                            results.into_iter().zip(mutants.iter().zip(start..end))
                        {
                            t.run += 1;
                            if ms > 2000 {
                                t.slow += 1;
                            }
                            match r {
                                Result1::Ok => t.loaded += 1,
                                Result1::Rejected => t.rejected += 1,
                                Result1::Unparsed => t.unparsed += 1,
                                Result1::Failed(f) => {
                                    record(&mut t, o, corpus, f, m, index);
                                }
                            }
                        }
                        let mut lp = last_print.lock().unwrap();
                        if lp.elapsed() > Duration::from_secs(30) {
                            *lp = Instant::now();
                            let secs = started.elapsed().as_secs_f64();
                            eprintln!(
                                "fuzz: {} inputs in {:.0} s ({:.0}/s), {} failed ({} distinct)",
                                t.run,
                                secs,
                                t.run as f64 / secs,
                                t.by_kind.values().sum::<u64>(),
                                t.distinct.len()
                            );
                        }
                    }
                    if let Some(w) = worker {
                        let mut c = w.child;
                        drop(c.stdin.take());
                        let _ = c.wait();
                    }
                    Ok(())
                })
            })
            .collect();
        handles
            .into_iter()
            .filter_map(|h| match h.join() {
                Ok(Ok(())) => None,
                Ok(Err(e)) => Some(e),
                Err(_) => Some("a job thread panicked".into()),
            })
            .collect()
    });
    let secs = started.elapsed().as_secs_f64();
    let t = tally.into_inner().unwrap();
    let summary = summary(o, &corpus, &t, secs);
    print!("{summary}");
    let _ = std::fs::write(o.out.join("summary.txt"), &summary);
    let _ = std::fs::remove_dir_all(&work);
    if errors.is_empty() {
        Ok(())
    } else {
        Err(errors.join("; "))
    }
}

fn record(t: &mut Tally, o: &Options, corpus: &Corpus, f: Failure, m: &fuzz::Mutant, index: u64) {
    *t.by_kind.entry(f.kind).or_default() += 1;
    let sig = f.signature();
    let entry = t
        .distinct
        .entry(sig.clone())
        .or_insert_with(|| (0, f.clone(), index, 0));
    entry.0 += 1;
    if entry.3 >= o.keep {
        return;
    }
    entry.3 += 1;
    let seed = &corpus.seeds[m.seed];
    let base = format!("{}-{}-{index}", f.kind, fuzz::short_hash(&sig));
    let scene = o.out.join(format!("{base}.pov"));
    let mut note = String::new();
    let _ = writeln!(note, "what failed: {}", f.kind);
    let _ = writeln!(note, "message: {}", f.message);
    if !f.location.is_empty() {
        let _ = writeln!(note, "raised at: {}", f.location);
    }
    if !f.frame.is_empty() {
        let _ = writeln!(note, "innermost Prism frame: {}", f.frame);
    }
    let _ = writeln!(note, "signature: {sig}");
    let _ = writeln!(
        note,
        "input: {index} of seed {} ({} bytes)",
        o.seed,
        m.bytes.len()
    );
    let _ = writeln!(note, "mutated from: {}", seed.path.display());
    let _ = writeln!(note, "mutations:");
    for op in &m.ops {
        let _ = writeln!(note, "  {op}");
    }
    let _ = writeln!(
        note,
        "reproduce: prism check --include-path {} --max-iterations 100000 --max-objects 100000 --max-tokens 20000000 {}",
        seed.dir().display(),
        scene.display()
    );
    let _ = writeln!(
        note,
        "reduce:    cargo run --profile fuzz --example fuzz -- --reduce {} --dir {}",
        scene.display(),
        seed.dir().display()
    );
    if !f.detail.is_empty() {
        let _ = writeln!(note, "\n{}", f.detail);
    }
    let _ = std::fs::write(&scene, &m.bytes);
    let _ = std::fs::write(o.out.join(format!("{base}.txt")), note);
}

fn summary(o: &Options, corpus: &Corpus, t: &Tally, secs: f64) -> String {
    let mut s = String::new();
    let k = |name: &str| t.by_kind.get(name).copied().unwrap_or(0);
    let _ = writeln!(s, "\n| measure | value |\n| --- | --- |");
    let _ = writeln!(s, "| seed | {} |", o.seed);
    let _ = writeln!(s, "| seed files | {} |", corpus.seeds.len());
    let _ = writeln!(s, "| inputs run | {} |", t.run);
    let _ = writeln!(s, "| seconds | {secs:.1} |");
    let _ = writeln!(
        s,
        "| inputs per second | {:.0} |",
        t.run as f64 / secs.max(1e-9)
    );
    let _ = writeln!(s, "| loaded | {} |", t.loaded);
    let _ = writeln!(s, "| rejected by the evaluator | {} |", t.rejected);
    let _ = writeln!(s, "| rejected by the parser | {} |", t.unparsed);
    let _ = writeln!(s, "| slower than 2 s | {} |", t.slow);
    let _ = writeln!(s, "| panics | {} |", k("panic"));
    let _ = writeln!(
        s,
        "| hangs (> {:.0} s of CPU) | {} |",
        o.timeout.as_secs_f64(),
        k("hang")
    );
    let _ = writeln!(s, "| memory failures | {} |", k("memory"));
    let _ = writeln!(s, "| stack overflows | {} |", k("stack-overflow"));
    let _ = writeln!(s, "| other crashes | {} |", k("crash"));
    let _ = writeln!(s, "| internal errors | {} |", k("internal"));
    let _ = writeln!(s, "| distinct failures | {} |", t.distinct.len());
    if !t.distinct.is_empty() {
        let _ = writeln!(
            s,
            "\n| count | kind | where | message | first input |\n| --- | --- | --- | --- | --- |"
        );
        let mut rows: Vec<_> = t.distinct.values().collect();
        rows.sort_by_key(|r| std::cmp::Reverse(r.0));
        for (n, f, index, _) in rows {
            let _ = writeln!(
                s,
                "| {n} | {} | {} | {} | {} |",
                f.kind,
                f.frame,
                f.message.lines().next().unwrap_or("").replace('|', "\\|"),
                o.out
                    .join(format!(
                        "{}-{}-{index}.pov",
                        f.kind,
                        fuzz::short_hash(&f.signature())
                    ))
                    .display()
            );
        }
    }
    s
}

// ---------------------------------------------------------------------------------------------
// Reduction
// ---------------------------------------------------------------------------------------------

/// Shrinks a failing input while it fails the same way (same signature): chunks of lines, then
/// of tokens, then of bytes, removed while the failure stays. Writes FILE.min.pov beside it.
fn reduce(o: &Options, file: &Path) -> Result<(), String> {
    let dir = o
        .dir
        .clone()
        .or_else(|| file.parent().map(Path::to_path_buf))
        .unwrap_or_else(|| PathBuf::from("."));
    let bytes = std::fs::read(file).map_err(|e| format!("{}: {e}", file.display()))?;
    let work = std::env::temp_dir().join(format!("prism-fuzz-reduce-{}", std::process::id()));
    std::fs::create_dir_all(&work).map_err(|e| e.to_string())?;
    let batch = work.join("batch.bin");
    let stderr_path = work.join("worker.stderr");
    let name = file
        .file_name()
        .map_or("fuzz.pov".into(), |n| n.to_string_lossy().into_owned());
    let mut worker: Option<Worker> = None;
    let tries = std::cell::Cell::new(0u64);
    let mut test = |candidate: &[u8]| -> Result<Option<String>, String> {
        tries.set(tries.get() + 1);
        let jobs = [Job {
            index: 0,
            name: name.clone(),
            dir: dir.clone(),
            bytes: candidate.to_vec(),
        }];
        write_batch(&batch, &jobs).map_err(|e| e.to_string())?;
        let r = run_batch(&mut worker, &batch, &jobs, &stderr_path, o, false)?;
        Ok(match &r[0].0 {
            Result1::Failed(f) => Some(f.signature()),
            _ => None,
        })
    };
    let Some(target) = test(&bytes)? else {
        return Err(format!("{} does not fail", file.display()));
    };
    eprintln!("reduce: {} bytes, failing as {target}", bytes.len());
    let mut best = bytes;
    // Units: lines, then tokens, then bytes.
    for unit in 0..3 {
        let mut chunk = usize::MAX;
        loop {
            let pieces = split_units(&best, unit);
            if pieces.len() <= 1 && unit < 2 {
                break;
            }
            chunk = chunk.min(pieces.len().div_ceil(2)).max(1);
            let mut changed = false;
            let mut start = 0;
            let mut current = pieces;
            while start < current.len() {
                let end = (start + chunk).min(current.len());
                let candidate: Vec<u8> = current[..start]
                    .iter()
                    .chain(current[end..].iter())
                    .flat_map(|p| p.iter().copied())
                    .collect();
                if test(&candidate)?.as_deref() == Some(target.as_str()) {
                    current.drain(start..end);
                    best = candidate;
                    changed = true;
                } else {
                    start = end;
                }
            }
            if chunk == 1 && !changed {
                break;
            }
            if !changed {
                chunk = chunk.div_ceil(2);
            }
        }
        eprintln!("reduce: {} bytes after {} tries", best.len(), tries.get());
    }
    if let Some(w) = worker {
        let _ = w.post_mortem(true);
    }
    let _ = std::fs::remove_dir_all(&work);
    let out = file.with_extension("min.pov");
    std::fs::write(&out, &best).map_err(|e| e.to_string())?;
    println!(
        "{} ({} bytes, {} tries):\n{}",
        out.display(),
        best.len(),
        tries.get(),
        String::from_utf8_lossy(&best)
    );
    Ok(())
}

/// `bytes` cut into lines (0), tokens with their trailing whitespace (1) or bytes (2).
fn split_units(bytes: &[u8], unit: usize) -> Vec<Vec<u8>> {
    match unit {
        0 => bytes
            .split_inclusive(|&b| b == b'\n')
            .map(<[u8]>::to_vec)
            .collect(),
        1 => match std::str::from_utf8(bytes) {
            Ok(text) => {
                let toks = fuzz::tokenize(text);
                (0..toks.len())
                    .map(|i| {
                        let start = if i == 0 { 0 } else { toks[i].start as usize };
                        let end = toks.get(i + 1).map_or(text.len(), |n| n.start as usize);
                        text.as_bytes()[start..end].to_vec()
                    })
                    .collect()
            }
            Err(_) => bytes.iter().map(|&b| vec![b]).collect(),
        },
        _ => bytes.iter().map(|&b| vec![b]).collect(),
    }
}
