//! The lists of a big mesh include, read by hand: a mesh2 list is mostly plain numbers and
//! vectors, and reading them as tokens and expressions would cost most of the load time.

use std::rc::Rc;

use super::ast::*;
use super::lexer::parse_number;
use crate::diag::Span;

/// `scan_list`'s fast path: `None` unless `text` is a sequence of unsigned numbers, commas
/// and literal vectors of one to five signed numbers, each vector followed by a comma or the
/// end (so none is an operand of an expression).
pub fn scan_list(text: &str, file: u32, at: usize) -> Option<Vec<Element>> {
    let b = text.as_bytes();
    let ws = |i: &mut usize| {
        while *i < b.len() && matches!(b[*i], b' ' | b'\t'..=b'\r') {
            *i += 1;
        }
    };
    // The end of the number starting at `i`, by the grammar's `number` rule.
    let number = |mut i: usize| -> Option<usize> {
        let digits = |i: &mut usize| {
            let s = *i;
            while *i < b.len() && b[*i].is_ascii_digit() {
                *i += 1;
            }
            *i > s
        };
        let int = digits(&mut i);
        if i < b.len() && b[i] == b'.' {
            i += 1;
            if !digits(&mut i) && !int {
                return None;
            }
        } else if !int {
            return None;
        }
        if i < b.len() && matches!(b[i], b'e' | b'E') {
            i += 1;
            if i < b.len() && matches!(b[i], b'+' | b'-') {
                i += 1;
            }
            if !digits(&mut i) {
                return None;
            }
        }
        Some(i)
    };
    // The end of the vector starting at the `<` at `i`.
    let vector = |mut i: usize| -> Option<usize> {
        i += 1;
        for k in 0..5 {
            ws(&mut i);
            if i < b.len() && b[i] == b'-' {
                i += 1;
            }
            i = number(i)?;
            ws(&mut i);
            match b.get(i) {
                Some(b'>') => return Some(i + 1),
                Some(b',') if k < 4 => i += 1,
                _ => return None,
            }
        }
        None
    };
    // After a number or a vector: only a comma or the end may follow.
    let follows_ok = |mut i: usize| {
        ws(&mut i);
        i == b.len() || b[i] == b','
    };
    let mut out = Vec::new();
    let mut i = 0;
    loop {
        ws(&mut i);
        let Some(&c) = b.get(i) else { break };
        match c {
            b',' => {
                out.push(Element::Comma(Span::new(file, at + i, at + i + 1)));
                i += 1;
            }
            b'<' => {
                let start = i;
                let mut end = vector(i)?;
                loop {
                    if !follows_ok(end) {
                        return None;
                    }
                    let mut j = end;
                    ws(&mut j);
                    if j == b.len() {
                        break;
                    }
                    j += 1;
                    ws(&mut j);
                    match b.get(j) {
                        Some(b'<') => end = vector(j)?,
                        _ => break,
                    }
                }
                let span = Span::new(file, at + start, at + end);
                let run = number_run(&text[start..end], span);
                out.push(Element::Numbers(Rc::new(run)));
                i = end;
            }
            b'0'..=b'9' | b'.' => {
                let end = number(i)?;
                if !follows_ok(end) {
                    return None;
                }
                let span = Span::new(file, at + i, at + end);
                let value = parse_number(&text[i..end]);
                out.push(Element::Expr(Rc::new(Expr::Number(value, span))));
                i = end;
            }
            _ => return None,
        }
    }
    Some(out)
}

/// The vectors of a `number_run` token: the grammar has checked its text is `<n, n, ...>`
/// runs separated by commas, with whitespace and comments between; this reads the numbers.
pub fn number_run(text: &str, span: Span) -> NumberRun {
    let bytes = text.as_bytes();
    let mut vectors = Vec::new();
    let mut spans = Vec::new();
    let mut i = 0;
    let skip = |i: &mut usize| {
        while *i < bytes.len() {
            match bytes[*i] {
                b' ' | b'\t'..=b'\r' | b',' => *i += 1,
                b'/' if bytes.get(*i + 1) == Some(&b'/') => {
                    while *i < bytes.len() && bytes[*i] != b'\n' {
                        *i += 1;
                    }
                }
                b'/' if bytes.get(*i + 1) == Some(&b'*') => {
                    let mut depth = 0usize;
                    while *i < bytes.len() {
                        if bytes[*i] == b'/' && bytes.get(*i + 1) == Some(&b'*') {
                            depth += 1;
                            *i += 2;
                        } else if bytes[*i] == b'*' && bytes.get(*i + 1) == Some(&b'/') {
                            depth -= 1;
                            *i += 2;
                            if depth == 0 {
                                break;
                            }
                        } else {
                            *i += 1;
                        }
                    }
                }
                _ if text.is_char_boundary(*i) && text[*i..].starts_with('\u{FEFF}') => *i += 3,
                _ => break,
            }
        }
    };
    while i < bytes.len() {
        skip(&mut i);
        if i >= bytes.len() {
            break;
        }
        // At a `<`.
        let start = i;
        i += 1;
        let mut v = LiteralVector {
            len: 0,
            values: [0.0; 5],
        };
        loop {
            skip(&mut i);
            if i >= bytes.len() || bytes[i] == b'>' {
                i += 1;
                break;
            }
            let n0 = i;
            while i < bytes.len()
                && matches!(bytes[i], b'0'..=b'9' | b'.' | b'-' | b'+' | b'e' | b'E')
            {
                i += 1;
            }
            if (v.len as usize) < 5 {
                v.values[v.len as usize] = parse_number(&text[n0..i]);
                v.len += 1;
            }
        }
        vectors.push(v);
        spans.push(Span::new(
            span.file,
            span.start as usize + start,
            span.start as usize + i,
        ));
    }
    NumberRun {
        vectors,
        spans,
        span,
    }
}
