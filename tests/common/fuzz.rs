//! The scene-language fuzzer's parts: the corpus of real scenes, a tokeniser of its own, the
//! mutations (token by token and byte by byte) and one input's check, run as `prism check` runs
//! it. Shared by `examples/fuzz.rs` (the long runs, in child processes) and `tests/fuzz_smoke.rs`
//! (CI's short run, in process).
//!
//! Everything is deterministic: input `i` of a run with seed `s` is made by `Rng::for_input(s, i)`
//! alone, so any input can be made again without the ones before it.

#![allow(dead_code)]

use std::borrow::Cow;
use std::path::{Path, PathBuf};
use std::sync::Mutex;

use prism::{Input, Limits, LoadOptions};

/// Where Debian's `povray-examples` puts POV-Ray's sample scenes.
pub const DEFAULT_EXAMPLES: &str = "/usr/share/doc/povray/examples";

/// The limits an input runs under: small, so that loops and object floods end quickly.
pub fn load_options() -> LoadOptions {
    LoadOptions {
        // As `prism check` does: an installed POV-Ray's include folders are searched.
        library_paths: prism::lang::library::installed::discover(),
        limits: Limits {
            max_iterations: 100_000,
            max_depth: 200,
            max_objects: 100_000,
            max_tokens: 20_000_000,
        },
        echo_debug: false,
        ..LoadOptions::default()
    }
}

// ---------------------------------------------------------------------------------------------
// Randomness
// ---------------------------------------------------------------------------------------------

/// splitmix64: small, fast and the same everywhere.
#[derive(Clone, Debug)]
pub struct Rng(u64);

impl Rng {
    pub fn new(seed: u64) -> Rng {
        Rng(seed)
    }

    /// The generator of input `index` of a run: independent of every other input's.
    pub fn for_input(seed: u64, index: u64) -> Rng {
        let mut r = Rng(seed ^ index.wrapping_mul(0xD1B5_4A32_D192_ED03));
        r.next();
        Rng(r.next() ^ index)
    }

    pub fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// Uniform in `0..n` (0 when `n` is 0).
    pub fn below(&mut self, n: usize) -> usize {
        if n == 0 {
            0
        } else {
            (self.next() % n as u64) as usize
        }
    }

    /// True `percent` times in a hundred.
    pub fn chance(&mut self, percent: u64) -> bool {
        self.next() % 100 < percent
    }

    pub fn pick<'a, T>(&mut self, xs: &'a [T]) -> &'a T {
        &xs[self.below(xs.len())]
    }

    /// A small count, mostly 1: 1 + the number of further heads in a row, up to `max`.
    pub fn small(&mut self, max: usize) -> usize {
        let mut n = 1;
        while n < max && self.chance(45) {
            n += 1;
        }
        n
    }
}

// ---------------------------------------------------------------------------------------------
// Tokens
// ---------------------------------------------------------------------------------------------

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    Number,
    Word,
    Directive,
    Str,
    Comment,
    Punct,
}

/// A token of a seed: its byte range and what it looks like.
#[derive(Clone, Copy, Debug)]
pub struct Tok {
    pub start: u32,
    pub end: u32,
    pub kind: Kind,
}

/// Splits scene text into tokens for mutation: numbers, words, `#words`, strings, comments and
/// single punctuation characters. Whitespace is between tokens, never in one (but in strings and
/// comments). Not Prism's lexer, and need not agree with it.
pub fn tokenize(text: &str) -> Vec<Tok> {
    let b = text.as_bytes();
    let mut out = Vec::new();
    let mut i = 0;
    let is_word = |c: u8| c.is_ascii_alphanumeric() || c == b'_';
    while i < b.len() {
        let c = b[i];
        if c.is_ascii_whitespace() {
            i += 1;
            continue;
        }
        let start = i;
        let kind;
        if c == b'/' && b.get(i + 1) == Some(&b'/') {
            while i < b.len() && b[i] != b'\n' {
                i += 1;
            }
            kind = Kind::Comment;
        } else if c == b'/' && b.get(i + 1) == Some(&b'*') {
            i += 2;
            while i < b.len() && !(b[i] == b'*' && b.get(i + 1) == Some(&b'/')) {
                i += 1;
            }
            i = (i + 2).min(b.len());
            kind = Kind::Comment;
        } else if c == b'"' {
            i += 1;
            while i < b.len() && b[i] != b'"' && b[i] != b'\n' {
                i += if b[i] == b'\\' { 2 } else { 1 };
            }
            i = (i + 1).min(b.len());
            kind = Kind::Str;
        } else if c == b'#' {
            i += 1;
            while i < b.len() && is_word(b[i]) {
                i += 1;
            }
            kind = Kind::Directive;
        } else if c.is_ascii_digit() || (c == b'.' && b.get(i + 1).is_some_and(u8::is_ascii_digit))
        {
            while i < b.len() && (b[i].is_ascii_digit() || b[i] == b'.') {
                i += 1;
            }
            if i < b.len() && (b[i] == b'e' || b[i] == b'E') {
                let mut j = i + 1;
                if j < b.len() && (b[j] == b'+' || b[j] == b'-') {
                    j += 1;
                }
                if j < b.len() && b[j].is_ascii_digit() {
                    i = j;
                    while i < b.len() && b[i].is_ascii_digit() {
                        i += 1;
                    }
                }
            }
            kind = Kind::Number;
        } else if is_word(c) {
            while i < b.len() && is_word(b[i]) {
                i += 1;
            }
            kind = Kind::Word;
        } else {
            // One character, however many bytes it takes.
            i += text[i..].chars().next().map_or(1, char::len_utf8);
            kind = Kind::Punct;
        }
        // A string or comment cut short inside a multi-byte character ends at a boundary.
        while !text.is_char_boundary(i) {
            i += 1;
        }
        out.push(Tok {
            start: start as u32,
            end: i as u32,
            kind,
        });
    }
    out
}

// ---------------------------------------------------------------------------------------------
// The corpus
// ---------------------------------------------------------------------------------------------

/// A real scene or include file to mutate.
pub struct Seed {
    pub path: PathBuf,
    pub text: String,
    pub tokens: Vec<Tok>,
}

impl Seed {
    pub fn token(&self, i: usize) -> &str {
        let t = self.tokens[i];
        &self.text[t.start as usize..t.end as usize]
    }

    /// The folder an input made from it loads in, so its includes and image files are found.
    pub fn dir(&self) -> &Path {
        self.path.parent().unwrap_or(Path::new("."))
    }

    pub fn name(&self) -> String {
        self.path
            .file_name()
            .map_or("fuzz.pov".into(), |n| n.to_string_lossy().into_owned())
    }
}

pub struct Corpus {
    pub seeds: Vec<Seed>,
    /// Files left out for their size, with it.
    pub skipped: Vec<(PathBuf, u64)>,
    /// POV-Ray's reserved words, for a word to become.
    pub keywords: Vec<String>,
    /// Most openings (`#if`, `/*`, `(`...) the nesting mutation puts in without closing them, and
    /// the deepest it nests directives and comments. The old tree parser took time exponential
    /// in that depth around a syntax error; the token front end reads such nesting in linear
    /// time and reports it in linear size (`tests/robustness.rs`,
    /// `deep_nesting_reports_grow_linearly`), so it goes as deep as the other openings.
    pub unbalanced_max: usize,
}

/// Every `.pov`, `.inc` and `.scn` file below each folder (missing folders are skipped), sorted,
/// leaving out files larger than `max_bytes`.
pub fn scene_files(dirs: &[PathBuf]) -> Vec<PathBuf> {
    fn walk(dir: &Path, out: &mut Vec<PathBuf>) {
        let Ok(rd) = std::fs::read_dir(dir) else {
            return;
        };
        for e in rd.flatten() {
            let p = e.path();
            if p.is_dir() {
                walk(&p, out);
            } else if matches!(
                p.extension().and_then(|x| x.to_str()),
                Some("pov" | "inc" | "scn")
            ) {
                out.push(p);
            }
        }
    }
    let mut out = Vec::new();
    for d in dirs {
        walk(d, &mut out);
    }
    out.sort();
    out.dedup();
    out
}

impl Corpus {
    /// The corpus below `dirs`; a word may be replaced by one of POV-Ray's reserved words.
    pub fn load(dirs: &[PathBuf], max_bytes: u64) -> Corpus {
        let mut seeds = Vec::new();
        let mut skipped = Vec::new();
        for path in scene_files(dirs) {
            let size = std::fs::metadata(&path).map_or(0, |m| m.len());
            if size > max_bytes {
                skipped.push((path, size));
                continue;
            }
            let Ok(bytes) = std::fs::read(&path) else {
                continue;
            };
            // As Prism reads a scene file.
            let text = String::from_utf8_lossy(&bytes).into_owned();
            let tokens = tokenize(&text);
            if tokens.is_empty() {
                continue;
            }
            seeds.push(Seed { path, text, tokens });
        }
        Corpus {
            seeds,
            skipped,
            keywords: prism::lang::keywords::RESERVED
                .iter()
                .map(|w| w.to_string())
                .collect(),
            unbalanced_max: 5000,
        }
    }

    /// A token from anywhere in the corpus (so common tokens come up often).
    fn any_token(&self, rng: &mut Rng) -> &str {
        let s = rng.pick(&self.seeds);
        s.token(rng.below(s.tokens.len()))
    }

    /// A token of the corpus of the same kind, most likely (any token after a few tries).
    fn token_like(&self, kind: Kind, rng: &mut Rng) -> &str {
        for _ in 0..16 {
            let s = rng.pick(&self.seeds);
            let i = rng.below(s.tokens.len());
            if s.tokens[i].kind == kind {
                return s.token(i);
            }
        }
        self.any_token(rng)
    }
}

// ---------------------------------------------------------------------------------------------
// Mutations
// ---------------------------------------------------------------------------------------------

/// Numbers at the edges: what a number token may become.
const NUMBERS: &[&str] = &[
    "0",
    "-0",
    "1",
    "-1",
    "0.5",
    "1e308",
    "-1e308",
    "1e309",
    "1e-308",
    "1e-320",
    "1e999999999",
    "1e-999999999",
    "nan",
    "inf",
    "-inf",
    "2147483647",
    "2147483648",
    "-2147483649",
    "4294967296",
    "9223372036854775807",
    "18446744073709551616",
    "1e9",
    "-1e9",
    "1e18",
    "3.4e38",
    "65536",
    "0.0000001",
    ".5",
    "1.",
    "1e",
    "1e+",
    "1.5.5",
    "00000000000000000000000000000000001",
    "99999999999999999999999999999999999999999",
];

/// Punctuation, for punctuation to become (`{` to `}` and the like).
const PUNCT: &[&str] = &[
    "{", "}", "(", ")", "<", ">", "[", "]", ",", ";", "=", "+", "-", "*", "/", "?", ":", ".", "!",
    "&", "|", "\"", "#", "^", "'", "\\", "<=", ">=", "!=", "//", "/*", "*/",
];

/// Directives and small pieces of scene: what a word may become, or what may be put in.
const SNIPPETS: &[&str] = &[
    "#end",
    "#else",
    "#elseif (1)",
    "#macro M(A)",
    "#macro M()",
    "#while (1)",
    "#while (true)",
    "#if (1)",
    "#if (0)",
    "#ifdef (X)",
    "#ifndef (X)",
    "#declare",
    "#declare X =",
    "#declare X = 1;",
    "#local X =",
    "#undef X",
    "#for (I, 0, 1e9)",
    "#for (I, 1e9, 0, -1)",
    "#for (I, 0, 1, 0)",
    "#switch (1)",
    "#case (1)",
    "#range (0, 1)",
    "#break",
    "#include",
    "#include \"colors.inc\"",
    "#include \"textures.inc\"",
    "#include \"nothing.inc\"",
    "#include \"\"",
    "#include \"/\"",
    "#version 3.7;",
    "#version 1e308;",
    "#version -1;",
    "#default {",
    "#default { pigment { rgb 1 } }",
    "#debug \"x\\n\"",
    "#debug concat(str(1, 0, 1e9))",
    "#error \"x\"",
    "#warning \"x\"",
    "#fopen F \"x\" read",
    "#read (F, X)",
    "#",
    "#while (1) #end",
    "#macro M() M() #end M()",
    "#macro M() union { M() } #end M()",
    "#declare A = array[1e9];",
    "#declare A = array[3] { 1, 2, 3 }; A[5]",
    "#declare A = array[2][2]; A[0][-1]",
    "#declare S = str(1, 1e9, 1e9);",
    "#declare S = substr(\"abc\", 2, 1e9);",
    "#declare F = function(x) { F(x) };",
    "#declare F = function { x * y };",
    "M(1)",
    "M()",
    "X",
    "I",
    "F(1)",
    "clock",
    "pi",
    "version",
    "image_width",
    "sphere { 0, 1 }",
    "sphere { 0, -1e308 }",
    "box { -1e308, 1e308 }",
    "plane { 0, 0 }",
    "torus { 0, 0 }",
    "cone { 0, 1, 0, 1 }",
    "cylinder { 0, 0, 1 }",
    "mesh { triangle { 0, 0, 0 } }",
    "mesh2 { vertex_vectors { 1e9 } face_indices { 1, <0,0,0> } }",
    "union {",
    "difference {",
    "intersection { plane { y, 0 } }",
    "object { X }",
    "pigment {",
    "pigment { image_map { png \"nothing.png\" } }",
    "pigment { checker rgb 0 rgb 1 scale 0 }",
    "color_map { [0 rgb 0] [1e308 rgb 1] }",
    "finish { reflection 1e308 }",
    "interior { ior 0 }",
    "normal { bumps 1 }",
    "scale 0",
    "scale -1e308",
    "rotate 1e308",
    "rotate <nan, 0, 0>",
    "translate <1, 2>",
    "matrix <0,0,0,0,0,0,0,0,0,0,0,0>",
    "transform { inverse scale 0 }",
    "camera { location 0 look_at 0 }",
    "camera { orthographic angle 0 }",
    "camera { angle 1e308 }",
    "light_source { 0 rgb 1 }",
    "light_source { 0 rgb 1 area_light x, y, 1e9, 1e9 }",
    "global_settings { max_trace_level 1e9 }",
    "<1, 2, 3, 4, 5, 6>",
    "<",
    "<<<<<<<<",
    "((((((((",
    "1 / 0",
    "0 / 0",
    "mod(1, 0)",
    "pow(0, -1)",
    "sqrt(-1)",
    "asc(\"\")",
    "chr(1e9)",
    "val(\"1e999\")",
    "vnormalize(0)",
    "vrotate(x, 1e308)",
    "int(1e308)",
    "div(1, 0)",
    "select(-1, 1, 2)",
    "seed(1e308)",
    "rand(seed(-1))",
    "strlen(\"\")",
    "dimension_size(A, 9)",
    "concat(\"a\"",
    "\"unterminated",
    "\"\\",
    "/* unterminated",
    "//",
    "\u{FEFF}",
    "\u{0}",
];

/// What the nesting mutation repeats: an opening, what stands innermost, and the closing (empty
/// for a prefix that needs none, like a unary minus).
const NESTERS: &[(&str, &str, &str)] = &[
    ("(", "1", ")"),
    ("{", "", "}"),
    ("<", "1", ">"),
    ("<1,", "1", ">"),
    ("[", "", "]"),
    ("abs(", "1", ")"),
    ("M(", "", ")"),
    ("-", "1", ""),
    ("+", "1", ""),
    ("!", "1", ""),
    ("union {", "sphere { 0, 1 }", "}"),
    ("difference {", "", "}"),
    ("object {", "", "}"),
    ("pigment {", "", "}"),
    ("texture {", "", "}"),
    ("array[1] {", "1", "}"),
    ("#if (1)", "", "#end"),
    ("#ifdef (X)", "", "#end"),
    ("#while (0)", "", "#end"),
    ("#macro M()", "", "#end"),
    ("#declare X =", "1;", ""),
    ("/*", "", "*/"),
];

/// Byte sequences that are not UTF-8, or are unusual UTF-8.
const ODD_BYTES: &[&[u8]] = &[
    b"\xFF",
    b"\xFE\xFF",
    b"\x80",
    b"\xC0\x80",
    b"\xC3",
    b"\xE2\x82",
    b"\xED\xA0\x80",
    b"\xF4\x90\x80\x80",
    b"\xF0\x9F\x98",
    b"\x00",
    b"\r",
    b"\r\n",
    b"\x0B",
    b"\x0C",
    "é".as_bytes(),
    "€".as_bytes(),
    "𝄞".as_bytes(),
    "\u{200B}".as_bytes(),
    "\u{FEFF}".as_bytes(),
    "\u{2028}".as_bytes(),
    "\u{0301}".as_bytes(),
    "\u{FFFD}".as_bytes(),
    "\u{1F600}\u{1F600}".as_bytes(),
];

/// One mutated input.
#[derive(Clone, Debug)]
pub struct Mutant {
    /// Index of the seed it was made from.
    pub seed: usize,
    pub bytes: Vec<u8>,
    /// What was done, for the failure's note.
    pub ops: Vec<String>,
}

/// Makes input `index` of the run with `seed`.
pub fn make_input(corpus: &Corpus, seed: u64, index: u64) -> Mutant {
    mutate(corpus, &mut Rng::for_input(seed, index))
}

/// A seed, changed token by token, byte by byte, or both.
pub fn mutate(corpus: &Corpus, rng: &mut Rng) -> Mutant {
    let seed_index = rng.below(corpus.seeds.len());
    let seed = &corpus.seeds[seed_index];
    let mut ops = Vec::new();
    // Token mutations alone mostly, so that many inputs get past the parser to the evaluator.
    let mode = rng.below(20);
    let mut bytes = if mode >= 18 {
        seed.text.as_bytes().to_vec()
    } else {
        token_mutations(corpus, seed, rng, &mut ops)
    };
    if mode >= 16 {
        byte_mutations(&mut bytes, rng, &mut ops);
    }
    Mutant {
        seed: seed_index,
        bytes,
        ops,
    }
}

/// A piece of the text: one token, with the whitespace that followed it in the seed.
struct Piece<'a> {
    tok: Cow<'a, str>,
    ws: &'a str,
    kind: Kind,
}

fn token_mutations(corpus: &Corpus, seed: &Seed, rng: &mut Rng, ops: &mut Vec<String>) -> Vec<u8> {
    let text = seed.text.as_str();
    let toks = &seed.tokens;
    let head = &text[..toks[0].start as usize];
    let mut pieces: Vec<Piece> = toks
        .iter()
        .enumerate()
        .map(|(i, t)| {
            let next = toks.get(i + 1).map_or(text.len(), |n| n.start as usize);
            Piece {
                tok: Cow::Borrowed(&text[t.start as usize..t.end as usize]),
                ws: &text[t.end as usize..next],
                kind: t.kind,
            }
        })
        .collect();
    let new = |s: String, kind: Kind| Piece {
        tok: Cow::Owned(s),
        ws: " ",
        kind,
    };
    let count = if rng.chance(60) { 1 } else { rng.small(8) };
    for _ in 0..count {
        let n = pieces.len();
        let at = rng.below(n);
        let op = rng.below(16);
        match op {
            // Delete a token, or a run of them.
            0 | 1 if n > 1 => {
                let len = if op == 0 { 1 } else { 1 + rng.below(16) };
                let end = (at + len).min(n);
                ops.push(format!("delete tokens {at}..{end}"));
                pieces.drain(at..end);
            }
            // Repeat a token or a run.
            2 => {
                let long = rng.chance(30);
                let len = 1 + rng.below(if long { 24 } else { 1 });
                let end = (at + len).min(n);
                let times = rng.small(4);
                ops.push(format!("repeat tokens {at}..{end} {times}x"));
                let copy: Vec<Piece> = (0..times)
                    .flat_map(|_| pieces[at..end].iter())
                    .map(|p| Piece {
                        tok: p.tok.clone(),
                        ws: p.ws,
                        kind: p.kind,
                    })
                    .collect();
                pieces.splice(end..end, copy);
            }
            // Swap neighbours.
            3 if n > 1 => {
                let at = at.min(n - 2);
                ops.push(format!("swap tokens {at} and {}", at + 1));
                let (a, b) = pieces.split_at_mut(at + 1);
                std::mem::swap(&mut a[at].tok, &mut b[0].tok);
                std::mem::swap(&mut a[at].kind, &mut b[0].kind);
            }
            // Replace with a token from anywhere in the corpus, mostly one of its kind.
            4 | 5 | 14 | 15 => {
                let t = if op >= 14 {
                    corpus.token_like(pieces[at].kind, rng).to_string()
                } else {
                    corpus.any_token(rng).to_string()
                };
                ops.push(format!("replace token {at} by corpus token {t:?}"));
                pieces[at].tok = Cow::Owned(t);
            }
            // Replace by something of its own kind, at the edges.
            6 | 7 => {
                let t = match pieces[at].kind {
                    Kind::Number => rng.pick(NUMBERS).to_string(),
                    Kind::Punct => rng.pick(PUNCT).to_string(),
                    Kind::Word if rng.chance(60) => rng.pick(&corpus.keywords).clone(),
                    Kind::Str => {
                        let s = [
                            "\"\"",
                            "\"colors.inc\"",
                            "\"%s%d\"",
                            "\"\\\"",
                            "\"\\n\\t\\u\"",
                        ];
                        rng.pick(&s).to_string()
                    }
                    _ => rng.pick(SNIPPETS).to_string(),
                };
                ops.push(format!("replace token {at} by {t:?}"));
                pieces[at].tok = Cow::Owned(t);
            }
            // Put in a directive or a piece of scene.
            8 | 9 => {
                let t = rng.pick(SNIPPETS).to_string();
                ops.push(format!("insert {t:?} before token {at}"));
                pieces.insert(at, new(t, Kind::Directive));
            }
            // Put in a token from the corpus.
            10 => {
                let t = corpus.any_token(rng).to_string();
                ops.push(format!("insert corpus token {t:?} before token {at}"));
                pieces.insert(at, new(t, Kind::Word));
            }
            // Move a run elsewhere.
            11 if n > 2 => {
                let end = (at + 1 + rng.below(32)).min(n);
                let run: Vec<Piece> = pieces.drain(at..end).collect();
                let to = rng.below(pieces.len() + 1);
                ops.push(format!("move tokens {at}..{end} to {to}"));
                pieces.splice(to..to, run);
            }
            // Splice in a run of another seed.
            12 => {
                let other = rng.pick(&corpus.seeds);
                let from = rng.below(other.tokens.len());
                let end = (from + 1 + rng.below(64)).min(other.tokens.len());
                let t = &other.text
                    [other.tokens[from].start as usize..other.tokens[end - 1].end as usize];
                ops.push(format!(
                    "insert tokens {from}..{end} of {} before token {at}",
                    other.path.display()
                ));
                pieces.insert(at, new(t.to_string(), Kind::Word));
            }
            // Nest deeply, closing every opening; or not so deeply, closing none.
            _ => {
                let &(open, inner, close) = rng.pick(NESTERS);
                // Directives and comments nest only as deep as unclosed openings may.
                let shallow = open.starts_with('#') || open == "/*";
                let text = if close.is_empty() || rng.chance(50) {
                    let times = if shallow {
                        1 + rng.below(corpus.unbalanced_max.max(1))
                    } else {
                        [10, 100, 1000, 5000][rng.below(4)]
                    };
                    ops.push(format!(
                        "nest {open:?} {inner:?} {close:?} {times} deep before token {at}"
                    ));
                    format!(
                        "{}{inner} {}",
                        format!("{open} ").repeat(times),
                        format!("{close} ").repeat(times)
                    )
                } else {
                    let times = 1 + rng.below(corpus.unbalanced_max.max(1));
                    ops.push(format!("insert {open:?} {times}x before token {at}"));
                    format!("{open} ").repeat(times)
                };
                pieces.insert(at, new(text, Kind::Punct));
            }
        }
        if pieces.is_empty() {
            pieces.push(new(String::new(), Kind::Punct));
        }
    }
    let mut out = String::with_capacity(text.len() + 64);
    out.push_str(head);
    for p in &pieces {
        out.push_str(&p.tok);
        // Two tokens that were apart stay apart.
        out.push_str(if p.ws.is_empty() && !matches!(p.tok, Cow::Borrowed(_)) {
            " "
        } else {
            p.ws
        });
    }
    out.into_bytes()
}

fn byte_mutations(bytes: &mut Vec<u8>, rng: &mut Rng, ops: &mut Vec<String>) {
    for _ in 0..rng.small(6) {
        let n = bytes.len();
        let at = rng.below(n + 1);
        match rng.below(9) {
            0 if n > 0 => {
                let at = at.min(n - 1);
                let bit = rng.below(8);
                ops.push(format!("flip bit {bit} of byte {at}"));
                bytes[at] ^= 1 << bit;
            }
            1 if n > 0 => {
                let at = at.min(n - 1);
                let v = rng.next() as u8;
                ops.push(format!("set byte {at} to {v:#04x}"));
                bytes[at] = v;
            }
            2 => {
                let len = rng.small(8);
                let ascii = rng.chance(50);
                let new: Vec<u8> = (0..len)
                    .map(|_| {
                        let v = rng.next() as u8;
                        if ascii { 0x20 + v % 0x5F } else { v }
                    })
                    .collect();
                ops.push(format!("insert bytes {new:02x?} at {at}"));
                bytes.splice(at..at, new);
            }
            3 if n > 0 => {
                let long = rng.chance(30);
                let end = (at + 1 + rng.below(if long { 256 } else { 4 })).min(n);
                ops.push(format!("delete bytes {at}..{end}"));
                bytes.drain(at.min(end)..end);
            }
            4 => {
                ops.push(format!("truncate at byte {at}"));
                bytes.truncate(at);
            }
            5 | 6 => {
                let odd = rng.pick(ODD_BYTES);
                ops.push(format!("insert odd bytes {odd:02x?} at {at}"));
                bytes.splice(at..at, odd.iter().copied());
            }
            7 if n > 0 => {
                let end = (at + 1 + rng.below(128)).min(n);
                let at = at.min(end);
                let copy = bytes[at..end].to_vec();
                let to = rng.below(n + 1);
                ops.push(format!("copy bytes {at}..{end} to {to}"));
                bytes.splice(to..to, copy);
            }
            _ => {
                // Cut a multi-byte character in two, if there is one.
                let from = at.min(n);
                if let Some(off) = bytes[from..].iter().position(|&b| b >= 0x80) {
                    let p = from + off;
                    ops.push(format!("delete byte {p} (in a multi-byte character)"));
                    bytes.remove(p);
                } else {
                    ops.push(format!("insert byte 0xff at {at}"));
                    bytes.insert(at, 0xFF);
                }
            }
        }
    }
}

// ---------------------------------------------------------------------------------------------
// One input's check
// ---------------------------------------------------------------------------------------------

/// What one input did.
#[derive(Clone, Debug, PartialEq)]
pub enum Outcome {
    /// A scene.
    Loaded,
    /// Diagnostics from the evaluator, as a bad scene should get.
    Rejected,
    /// Syntax errors: the scene was not evaluated.
    Unparsed,
    /// The interpreter (or the report's drawing) panicked.
    Panic(PanicReport),
    /// A `prism::internal` diagnostic without a panic (say, the interpreter's thread could not
    /// start).
    Internal(String),
}

#[derive(Clone, Debug, PartialEq)]
pub struct PanicReport {
    pub message: String,
    /// Where the panic was raised.
    pub location: String,
    /// The innermost frame in Prism's own source, from the backtrace (the same as `location` when
    /// the panic was raised there).
    pub frame: String,
    pub backtrace: String,
}

static PANICS: Mutex<Vec<PanicReport>> = Mutex::new(Vec::new());

/// Records every panic (with a backtrace) instead of printing it, so that `check` can tell which
/// input panicked and where. Call once, before any `check`.
pub fn install_panic_hook() {
    std::panic::set_hook(Box::new(|info| {
        let payload = info.payload();
        let message = payload
            .downcast_ref::<&str>()
            .map(|s| s.to_string())
            .or_else(|| payload.downcast_ref::<String>().cloned())
            .unwrap_or_else(|| "(a panic without a message)".into());
        let location = info.location().map_or(String::new(), |l| {
            format!("{}:{}:{}", l.file(), l.line(), l.column())
        });
        let backtrace = std::backtrace::Backtrace::force_capture().to_string();
        let frame = own_frame(&location, &backtrace);
        if let Ok(mut p) = PANICS.lock() {
            p.push(PanicReport {
                message,
                location,
                frame,
                backtrace,
            });
        }
    }));
}

/// The first panic recorded by the hook since the last call, if any (and forgets the others).
pub fn take_panic() -> Option<PanicReport> {
    PANICS.lock().ok().and_then(|mut p| p.drain(..).next())
}

/// The first place in Prism's source (`src/...`) on the panic's path.
fn own_frame(location: &str, backtrace: &str) -> String {
    let ours = |l: &str| {
        (l.starts_with("src/") || l.contains("/src/"))
            && !l.contains("/rustc/")
            && !l.contains("/.cargo/")
            && !l.contains("/library/")
            && !l.contains("tests/common/fuzz.rs")
    };
    if ours(location) {
        return location.to_string();
    }
    backtrace
        .lines()
        .filter_map(|l| l.trim().strip_prefix("at "))
        .find(|l| ours(l))
        .map_or_else(|| location.to_string(), str::to_string)
}

/// The parser's errors: a scene with one in its own file is not evaluated.
const PARSE_ERRORS: &[&str] = &[
    "prism::parse::syntax",
    "prism::parse::too_deep",
    "prism::parse::too_long",
    "prism::parse::vector_too_long",
    "prism::parse::unknown_block",
];

/// Loads `bytes` as `prism check` loads a scene file (named `name`, in folder `dir`): decoded as
/// Prism decodes files, interpreted, and every diagnostic drawn as the command draws it.
pub fn check(name: &str, bytes: &[u8], dir: &Path, options: &LoadOptions) -> Outcome {
    let _ = take_panic();
    let text = String::from_utf8_lossy(bytes);
    let result = std::panic::catch_unwind(|| {
        let input = Input::Text {
            name,
            text: &text,
            dir,
        };
        let (loaded, diagnostics, sources) = match prism::load(input, options) {
            Ok(l) => (true, l.warnings, l.sources),
            Err(f) => (false, f.diagnostics, f.sources),
        };
        let mut drawn = String::new();
        let handler =
            miette::GraphicalReportHandler::new_themed(miette::GraphicalTheme::unicode_nocolor());
        for d in &diagnostics {
            let report = prism::Report::new(d, &sources);
            let _ = handler.render_report(&mut drawn, &report);
            drawn.clear();
        }
        let _ = prism::diag::unsupported_features(&diagnostics);
        let internal = diagnostics
            .iter()
            .find(|d| d.code == "prism::internal")
            .map(|d| d.message.clone());
        // A syntax error in an include ends that include, not the scene's evaluation.
        let unparsed = diagnostics
            .iter()
            .any(|d| PARSE_ERRORS.contains(&d.code.as_str()) && d.span.is_none_or(|s| s.file == 0));
        (loaded, unparsed, internal)
    });
    let panic = take_panic();
    match (result, panic) {
        (_, Some(p)) => Outcome::Panic(p),
        (Err(_), None) => Outcome::Panic(PanicReport {
            message: "(a panic the hook did not see)".into(),
            location: String::new(),
            frame: String::new(),
            backtrace: String::new(),
        }),
        (Ok((_, _, Some(internal))), None) => Outcome::Internal(internal),
        (Ok((true, _, None)), None) => Outcome::Loaded,
        (Ok((false, true, None)), None) => Outcome::Unparsed,
        (Ok((false, false, None)), None) => Outcome::Rejected,
    }
}

/// A failure's key for telling distinct failures apart: its kind, where it happened and its
/// message with the numbers taken out.
pub fn signature(kind: &str, message: &str, place: &str) -> String {
    let mut m: String = message
        .lines()
        .next()
        .unwrap_or("")
        .chars()
        .map(|c| if c.is_ascii_digit() { '#' } else { c })
        .collect();
    // Runs of digits are one number.
    while m.contains("##") {
        m = m.replace("##", "#");
    }
    m.truncate(m.char_indices().nth(120).map_or(m.len(), |(i, _)| i));
    format!("{kind} | {place} | {m}")
}

/// A short stable hash (FNV-1a), for file names.
pub fn short_hash(s: &str) -> String {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for b in s.bytes() {
        h ^= b as u64;
        h = h.wrapping_mul(0x0100_0000_01b3);
    }
    format!("{:08x}", h as u32)
}
