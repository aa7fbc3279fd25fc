//! The tokens of the include files lexed so far in this process, kept by path with the text they
//! came from: a file included again with the same text (`colors.inc` by a scene and by
//! `textures.inc`, an include inside a loop, the same includes in every scene a test suite or a
//! fuzz run loads) is not lexed again. Lexing is a pure function of the text, so a hit gives
//! exactly the tokens lexing would; the cache holds no scene state and changes no meaning.
//!
//! Tokens share their names through `Rc`, which threads cannot share, and every load interprets
//! on a thread of its own; so the cache keeps a thread-free form of them, with each distinct
//! name once, and makes the tokens of a load from it.

use std::collections::HashMap;
use std::path::{Path, PathBuf};
use std::rc::Rc;
use std::sync::{Arc, Mutex};

use super::lexer::{self, Tok, Token};
use crate::diag::Span;

/// Text the cache may hold, in bytes; past that it starts again empty (a bound for a
/// long-lived process that loads many different files).
const MAX_BYTES: usize = 64 << 20;

/// A token without its file, in a form threads may share: names and strings are indices into
/// `Lexed::strings`.
#[derive(Clone, Copy, Debug)]
enum Lexeme {
    Number(f64),
    Str(u32),
    Reserved(&'static str),
    Ident(u32),
    Directive(u32),
    Op(&'static str),
    ListText,
    UnterminatedString,
    UnterminatedComment,
    Stray(char),
}

/// One file's tokens: what they are and where (byte offsets in the file).
struct Lexed {
    strings: Vec<Box<str>>,
    lexemes: Vec<(Lexeme, u32, u32)>,
}

impl Lexed {
    fn new<'a>(tokens: &'a [Token]) -> Lexed {
        let mut index: HashMap<&'a str, u32> = HashMap::new();
        let mut strings: Vec<Box<str>> = Vec::new();
        let mut lexemes = Vec::with_capacity(tokens.len());
        for t in tokens {
            let mut intern = |s: &'a Rc<str>| -> u32 {
                *index.entry(&**s).or_insert_with(|| {
                    strings.push(Box::from(&**s));
                    strings.len() as u32 - 1
                })
            };
            let l = match &t.tok {
                Tok::Number(n) => Lexeme::Number(*n),
                Tok::Str(s) => Lexeme::Str(intern(s)),
                Tok::Reserved(w) => Lexeme::Reserved(w),
                Tok::Ident(w) => Lexeme::Ident(intern(w)),
                Tok::Directive(w) => Lexeme::Directive(intern(w)),
                Tok::Op(o) => Lexeme::Op(o),
                Tok::ListText => Lexeme::ListText,
                Tok::UnterminatedString => Lexeme::UnterminatedString,
                Tok::UnterminatedComment => Lexeme::UnterminatedComment,
                Tok::Stray(c) => Lexeme::Stray(*c),
            };
            lexemes.push((l, t.span.start, t.span.end));
        }
        Lexed { strings, lexemes }
    }

    /// The tokens, in file `file` of a load.
    fn tokens(&self, file: u32) -> Vec<Token> {
        let strings: Vec<Rc<str>> = self.strings.iter().map(|s| Rc::from(&**s)).collect();
        let s = |i: u32| strings[i as usize].clone();
        self.lexemes
            .iter()
            .map(|&(l, start, end)| Token {
                tok: match l {
                    Lexeme::Number(n) => Tok::Number(n),
                    Lexeme::Str(i) => Tok::Str(s(i)),
                    Lexeme::Reserved(w) => Tok::Reserved(w),
                    Lexeme::Ident(i) => Tok::Ident(s(i)),
                    Lexeme::Directive(i) => Tok::Directive(s(i)),
                    Lexeme::Op(o) => Tok::Op(o),
                    Lexeme::ListText => Tok::ListText,
                    Lexeme::UnterminatedString => Tok::UnterminatedString,
                    Lexeme::UnterminatedComment => Tok::UnterminatedComment,
                    Lexeme::Stray(c) => Tok::Stray(c),
                },
                span: Span { file, start, end },
            })
            .collect()
    }
}

struct Entry {
    text: Arc<str>,
    lexed: Arc<Lexed>,
}

#[derive(Default)]
struct Cache {
    files: HashMap<PathBuf, Entry>,
    bytes: usize,
}

static CACHE: Mutex<Option<Cache>> = Mutex::new(None);

/// The tokens of `text`, the text of the file at `path`, as file `file` of a load: lexed, or
/// made from the tokens of the last time the same text was lexed for that path.
pub fn lex_file(path: &Path, text: &Arc<str>, file: u32) -> Vec<Token> {
    let hit = {
        let cache = CACHE.lock().unwrap_or_else(|e| e.into_inner());
        cache
            .as_ref()
            .and_then(|c| c.files.get(path))
            .filter(|e| e.text == *text)
            .map(|e| e.lexed.clone())
    };
    if let Some(lexed) = hit {
        return lexed.tokens(file);
    }
    let tokens = lexer::lex(text, file);
    if text.len() <= MAX_BYTES {
        let lexed = Arc::new(Lexed::new(&tokens));
        let mut cache = CACHE.lock().unwrap_or_else(|e| e.into_inner());
        let c = cache.get_or_insert_with(Cache::default);
        if c.bytes + text.len() > MAX_BYTES {
            *c = Cache::default();
        }
        c.bytes += text.len();
        if let Some(old) = c.files.insert(
            path.to_path_buf(),
            Entry {
                text: text.clone(),
                lexed,
            },
        ) {
            c.bytes -= old.text.len();
        }
    }
    tokens
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tokens_made_from_the_cache_are_the_tokens_lexing_makes() {
        let text: Arc<str> = "#declare Gold = texture { pigment { rgb <1, .8, 0> } }\n\
             #macro M(A) #debug \"x\\n\" A #end /* never closed"
            .into();
        let path = Path::new("/nowhere/token_cache_test.inc");
        let first = lex_file(path, &text, 3);
        let again = lex_file(path, &text, 7);
        assert_eq!(first, lexer::lex(&text, 3));
        assert_eq!(again, lexer::lex(&text, 7));
    }

    #[test]
    fn a_changed_file_is_lexed_again() {
        let path = Path::new("/nowhere/token_cache_changed.inc");
        let a: Arc<str> = "sphere { 0, 1 }".into();
        let b: Arc<str> = "box { 0, 1 }".into();
        assert_eq!(lex_file(path, &a, 1), lexer::lex(&a, 1));
        assert_eq!(lex_file(path, &b, 1), lexer::lex(&b, 1));
    }
}
