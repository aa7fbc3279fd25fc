//! POV-Ray's directives: the one table of `#` words, from which the lexer (the words POV-Ray 2
//! wrote without `#`), the token skipper (what opens a stretch that `#end` closes), the
//! directive engine (its dispatch), "did you mean" and the unsupported report all read. Says
//! what each word is, not how it runs: that is `eval::directive`.

/// A directive Prism runs.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Directive {
    Declare,
    Local,
    Undef,
    If,
    Ifdef,
    Ifndef,
    Elseif,
    Else,
    End,
    While,
    For,
    Switch,
    Case,
    Range,
    Break,
    Macro,
    Include,
    Version,
    Debug,
    Warning,
    Error,
    Default,
    Fopen,
    Fclose,
    Read,
    Write,
}

/// How a directive stands to `#end`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Nesting {
    /// Opens a stretch that `#end` closes: `#if`, `#while`, `#macro`, ...
    Opens,
    /// Goes on with the open conditional: `#else`, `#elseif`, `#case`, `#range`.
    Continues,
    /// `#end`.
    Closes,
    /// Stands alone.
    Alone,
}

/// One `#` word.
#[derive(Clone, Copy, Debug)]
pub struct Entry {
    pub word: &'static str,
    /// What Prism runs for it; `None` for a POV-Ray directive Prism does not support.
    pub runs: Option<Directive>,
    pub nesting: Nesting,
    /// POV-Ray 3.7 still reads it without its `#` (POV-Ray 2's syntax), with a warning.
    pub without_hash: bool,
}

const fn runs(word: &'static str, d: Directive, nesting: Nesting) -> Entry {
    Entry {
        word,
        runs: Some(d),
        nesting,
        without_hash: false,
    }
}

const fn old(word: &'static str, d: Directive) -> Entry {
    Entry {
        without_hash: true,
        ..runs(word, d, Nesting::Alone)
    }
}

const fn unsupported(word: &'static str) -> Entry {
    Entry {
        word,
        runs: None,
        nesting: Nesting::Alone,
        without_hash: false,
    }
}

use Directive as D;
use Nesting::*;

/// Every directive word, supported or not.
pub const DIRECTIVES: &[Entry] = &[
    old("declare", D::Declare),
    runs("local", D::Local, Alone),
    runs("undef", D::Undef, Alone),
    runs("if", D::If, Opens),
    runs("ifdef", D::Ifdef, Opens),
    runs("ifndef", D::Ifndef, Opens),
    runs("elseif", D::Elseif, Continues),
    runs("else", D::Else, Continues),
    runs("end", D::End, Closes),
    runs("while", D::While, Opens),
    runs("for", D::For, Opens),
    runs("switch", D::Switch, Opens),
    runs("case", D::Case, Continues),
    runs("range", D::Range, Continues),
    runs("break", D::Break, Alone),
    runs("macro", D::Macro, Opens),
    old("include", D::Include),
    runs("version", D::Version, Alone),
    runs("debug", D::Debug, Alone),
    runs("warning", D::Warning, Alone),
    runs("error", D::Error, Alone),
    old("default", D::Default),
    runs("fopen", D::Fopen, Alone),
    runs("fclose", D::Fclose, Alone),
    runs("read", D::Read, Alone),
    runs("write", D::Write, Alone),
    unsupported("statistics"),
    unsupported("render"),
];

pub fn lookup(word: &str) -> Option<&'static Entry> {
    DIRECTIVES.iter().find(|e| e.word == word)
}

/// Whether `#word` opens a stretch that `#end` closes.
pub fn opens(word: &str) -> bool {
    lookup(word).is_some_and(|e| e.nesting == Nesting::Opens)
}

/// Whether `word` is a directive POV-Ray 2 wrote without `#`. Asked of every reserved word the
/// lexer meets: the flag is tested before the text.
pub fn without_hash(word: &str) -> bool {
    DIRECTIVES.iter().any(|e| e.without_hash && e.word == word)
}

/// Whether `#word` is POV-Ray's but not Prism's.
pub fn is_unsupported(word: &str) -> bool {
    lookup(word).is_some_and(|e| e.runs.is_none())
}

/// The directives Prism runs, for "did you mean".
pub fn supported_words() -> impl Iterator<Item = &'static str> {
    DIRECTIVES
        .iter()
        .filter(|e| e.runs.is_some())
        .map(|e| e.word)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::lang::keywords;

    #[test]
    fn every_directive_is_a_reserved_word_once() {
        for (i, e) in DIRECTIVES.iter().enumerate() {
            assert_eq!(keywords::reserved(e.word), Some(e.word), "{}", e.word);
            assert!(
                DIRECTIVES[..i].iter().all(|o| o.word != e.word),
                "{} twice",
                e.word
            );
        }
    }

    #[test]
    fn each_directive_runs_from_one_word() {
        let mut seen = Vec::new();
        for e in DIRECTIVES {
            if let Some(d) = e.runs {
                assert!(!seen.contains(&d), "{d:?} twice");
                seen.push(d);
            }
        }
    }

    #[test]
    fn unsupported_directives_stand_alone_and_need_their_hash() {
        for e in DIRECTIVES.iter().filter(|e| e.runs.is_none()) {
            assert_eq!(e.nesting, Nesting::Alone, "{}", e.word);
            assert!(!e.without_hash, "{}", e.word);
        }
    }

    #[test]
    fn only_end_closes_and_what_opens_can_be_closed() {
        let closes: Vec<_> = DIRECTIVES
            .iter()
            .filter(|e| e.nesting == Nesting::Closes)
            .map(|e| e.word)
            .collect();
        assert_eq!(closes, ["end"]);
        assert!(opens("if") && opens("macro") && !opens("end") && !opens("else"));
    }
}
