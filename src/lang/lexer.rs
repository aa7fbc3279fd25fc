//! Text to tokens: pest over `grammar/tokens.pest`. Every token has its span; bad input
//! (an unterminated string or comment, a character no token starts with) is a token too, so
//! lexing never stops and the reader reports it where it stands.

use std::rc::Rc;

use pest::Parser as _;

use super::directives;
use super::keywords;
use crate::diag::Span;

#[derive(pest_derive::Parser)]
#[grammar = "../grammar/tokens.pest"]
struct TokenParser;

/// What a token is.
#[derive(Clone, Debug, PartialEq)]
pub enum Tok {
    Number(f64),
    /// A string's text with its escapes resolved.
    Str(Rc<str>),
    /// A reserved word.
    Reserved(&'static str),
    /// Any other word: a name.
    Ident(Rc<str>),
    /// `#word`: the word.
    Directive(Rc<str>),
    /// An operator or bracket: `{`, `<=`, `,` ...
    Op(&'static str),
    /// The whole text of a mesh2 list (its span), up to its `}`, with no comment or directive.
    ListText,
    UnterminatedString,
    UnterminatedComment,
    /// A character no token starts with.
    Stray(char),
}

#[derive(Clone, Debug, PartialEq)]
pub struct Token {
    pub tok: Tok,
    pub span: Span,
}

impl Token {
    pub fn is_op(&self, op: &str) -> bool {
        matches!(&self.tok, Tok::Op(o) if *o == op)
    }

    pub fn is_reserved(&self, word: &str) -> bool {
        matches!(&self.tok, Tok::Reserved(w) if *w == word)
    }

    pub fn is_directive(&self, word: &str) -> bool {
        matches!(&self.tok, Tok::Directive(w) if &**w == word)
    }
}

/// The tokens of one file's text; `file` is its id in the source map.
pub fn lex(text: &str, file: u32) -> Vec<Token> {
    lex_at(text, file, 0)
}

/// The tokens of a stretch of a file that starts at byte `base` of it.
pub fn lex_at(text: &str, file: u32, base: usize) -> Vec<Token> {
    let mut out = Vec::with_capacity(text.len() / 4);
    // The grammar accepts any text (bad characters are tokens), so this cannot fail; should it,
    // the rest of the text is one stray token.
    let pairs = match TokenParser::parse(Rule::file, text) {
        Ok(mut p) => p.next().map(|f| f.into_inner()),
        Err(_) => None,
    };
    let Some(pairs) = pairs else {
        if let Some(c) = text.chars().next() {
            out.push(Token {
                tok: Tok::Stray(c),
                span: Span::new(file, base, base + text.len()),
            });
        }
        return out;
    };
    for p in pairs {
        let s = p.as_span();
        let span = Span::new(file, base + s.start(), base + s.end());
        let tok = match p.as_rule() {
            Rule::number => Tok::Number(parse_number(p.as_str())),
            Rule::string => {
                let inner = p.into_inner().next().map_or("", |q| q.as_str());
                Tok::Str(unescape(inner).into())
            }
            Rule::word => word(p.as_str()),
            Rule::directive => {
                let w = p.into_inner().next().map_or("", |q| q.as_str());
                match keywords::reserved(w) {
                    // `# pigment`: POV-Ray reads the `#` as nothing.
                    Some(r) if directives::lookup(r).is_none() => Tok::Reserved(r),
                    _ => Tok::Directive(w.into()),
                }
            }
            // POV-Ray drops a `#` that no word follows (`look_at <0, 2, 0>#`).
            Rule::operator if p.as_str() == "#" => continue,
            Rule::operator => Tok::Op(operator(p.as_str())),
            Rule::list_block => {
                for q in p.into_inner() {
                    let qs = q.as_span();
                    let qspan = Span::new(file, base + qs.start(), base + qs.end());
                    let tok = match q.as_rule() {
                        Rule::list_keyword => word(q.as_str()),
                        Rule::list_open => Tok::Op("{"),
                        _ => Tok::ListText,
                    };
                    out.push(Token { tok, span: qspan });
                }
                continue;
            }
            Rule::unterminated_comment => Tok::UnterminatedComment,
            Rule::unterminated_string => Tok::UnterminatedString,
            Rule::EOI => break,
            _ => Tok::Stray(p.as_str().chars().next().unwrap_or(' ')),
        };
        out.push(Token { tok, span });
    }
    out
}

fn word(w: &str) -> Tok {
    match keywords::reserved(w) {
        // POV-Ray 2's directives, which 3.7 still reads without their `#` (with a warning).
        Some(r) if directives::without_hash(r) => Tok::Directive(r.into()),
        Some(r) => Tok::Reserved(r),
        None => Tok::Ident(w.into()),
    }
}

fn operator(s: &str) -> &'static str {
    const OPS: &[&str] = &[
        "<=", ">=", "!=", "{", "}", "(", ")", "[", "]", "<", ">", ",", ";", "+", "-", "*", "/",
        "^", "!", "=", ".", "?", ":", "&", "|", "#",
    ];
    OPS.iter().find(|&&o| o == s).copied().unwrap_or("#")
}

/// A number as the grammar's `number` rule wrote it.
pub fn parse_number(s: &str) -> f64 {
    s.parse().unwrap_or(f64::NAN)
}

/// POV-Ray's string escapes: `\n`, `\t`, `\\`, `\"`, `\r`, `\a`, `\b`, `\f`, `\v`, `\'`, `\0`..;
/// an unknown escape keeps its backslash.
pub fn unescape(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    let mut chars = s.chars();
    while let Some(c) = chars.next() {
        if c != '\\' {
            out.push(c);
            continue;
        }
        match chars.next() {
            Some('n') => out.push('\n'),
            Some('t') => out.push('\t'),
            Some('r') => out.push('\r'),
            Some('a') => out.push('\u{7}'),
            Some('b') => out.push('\u{8}'),
            Some('f') => out.push('\u{c}'),
            Some('v') => out.push('\u{b}'),
            Some('\\') => out.push('\\'),
            Some('"') => out.push('"'),
            Some('\'') => out.push('\''),
            Some(other) => {
                out.push('\\');
                out.push(other);
            }
            None => out.push('\\'),
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn toks(s: &str) -> Vec<Tok> {
        lex(s, 0).into_iter().map(|t| t.tok).collect()
    }

    #[test]
    fn words_numbers_operators_and_directives() {
        assert_eq!(
            toks("#declare R = sphere { <1, .5, 2e3>, 1.5 } // c\n# if (a<=b)"),
            vec![
                Tok::Directive("declare".into()),
                Tok::Ident("R".into()),
                Tok::Op("="),
                Tok::Reserved("sphere"),
                Tok::Op("{"),
                Tok::Op("<"),
                Tok::Number(1.0),
                Tok::Op(","),
                Tok::Number(0.5),
                Tok::Op(","),
                Tok::Number(2000.0),
                Tok::Op(">"),
                Tok::Op(","),
                Tok::Number(1.5),
                Tok::Op("}"),
                Tok::Directive("if".into()),
                Tok::Op("("),
                Tok::Ident("a".into()),
                Tok::Op("<="),
                Tok::Ident("b".into()),
                Tok::Op(")"),
            ]
        );
    }

    #[test]
    fn block_comments_nest_and_strings_unescape() {
        assert_eq!(
            toks("/* a /* b */ c */ \"x\\n\\\"y\\q\" V.x"),
            vec![
                Tok::Str("x\n\"y\\q".into()),
                Tok::Ident("V".into()),
                Tok::Op("."),
                Tok::Reserved("x"),
            ]
        );
    }

    #[test]
    fn spans_point_at_the_text() {
        let text = "  box {0,1}";
        let t = lex(text, 3);
        assert_eq!(t[0].span, Span::new(3, 2, 5));
        assert_eq!(&text[t[1].span.start as usize..t[1].span.end as usize], "{");
    }

    #[test]
    fn bad_input_is_tokens_not_a_failure() {
        assert_eq!(
            toks("a \"open\nb /* never closed"),
            vec![
                Tok::Ident("a".into()),
                Tok::UnterminatedString,
                Tok::Ident("b".into()),
                Tok::UnterminatedComment,
            ]
        );
        assert_eq!(toks("@"), vec![Tok::Stray('@')]);
        // 5,000 nested comments that never close: one token (a grammar that tried every way of
        // reading them took seconds for 22, and would not end here).
        assert_eq!(toks(&"/* ".repeat(5000)), vec![Tok::UnterminatedComment]);
        assert_eq!(toks(""), vec![]);
    }

    #[test]
    fn a_plain_mesh_list_is_one_token_and_one_with_a_comment_is_not() {
        assert_eq!(
            toks("vertex_vectors { 2, <0,0,0>, <1,1,1> }"),
            vec![
                Tok::Reserved("vertex_vectors"),
                Tok::Op("{"),
                Tok::ListText,
                Tok::Op("}"),
            ]
        );
        let t = toks("face_indices { 1, // one\n <0,1,2> }");
        assert_eq!(t[2], Tok::Number(1.0));
    }
}
