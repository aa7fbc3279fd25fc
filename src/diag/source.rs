//! The source map: every file the scene loaded (the scene itself and its includes), and spans that
//! point into them. Spans are small and `Copy`; turning one into a file name, a line and a column
//! happens only when something must be reported.

use std::path::{Path, PathBuf};
use std::sync::Arc;

/// A byte range in one loaded file.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct Span {
    pub file: u32,
    pub start: u32,
    pub end: u32,
}

impl Span {
    pub fn new(file: u32, start: usize, end: usize) -> Span {
        Span {
            file,
            start: start as u32,
            end: end as u32,
        }
    }

    /// The smallest span covering both; `self` alone when they are in different files (a value
    /// whose tokens came from a macro in another file).
    pub fn to(self, other: Span) -> Span {
        if self.file != other.file {
            return self;
        }
        Span {
            file: self.file,
            start: self.start.min(other.start),
            end: self.end.max(other.end),
        }
    }

    pub fn len(self) -> usize {
        (self.end - self.start) as usize
    }

    pub fn is_empty(self) -> bool {
        self.end == self.start
    }
}

/// One loaded file.
#[derive(Debug)]
pub struct SourceFile {
    pub path: PathBuf,
    /// The name shown in reports (the path as the user or the `#include` wrote it).
    pub name: String,
    pub text: Arc<str>,
    line_starts: Vec<u32>,
    /// Whether a `\r` not followed by `\n` is in the text (a break miette counts as a line).
    lone_cr: bool,
}

impl SourceFile {
    /// 1-based line and column (in characters) of a byte offset.
    pub fn line_col(&self, offset: u32) -> (usize, usize) {
        let line = match self.line_starts.binary_search(&offset) {
            Ok(i) => i,
            Err(i) => i - 1,
        };
        let start = self.line_starts[line] as usize;
        let end = (offset as usize).min(self.text.len());
        let col = self
            .text
            .get(start..end)
            .map_or(end - start, |s| s.chars().count());
        (line + 1, col + 1)
    }

    pub fn has_lone_cr(&self) -> bool {
        self.lone_cr
    }
}

/// All files of one scene load.
#[derive(Debug, Default)]
pub struct SourceMap {
    files: Vec<SourceFile>,
}

impl SourceMap {
    pub fn new() -> SourceMap {
        SourceMap::default()
    }

    pub fn add(&mut self, path: &Path, name: String, text: Arc<str>) -> u32 {
        let mut line_starts = vec![0u32];
        line_starts.extend(
            text.bytes()
                .enumerate()
                .filter(|&(_, b)| b == b'\n')
                .map(|(i, _)| i as u32 + 1),
        );
        let b = text.as_bytes();
        let lone_cr = text.contains('\r')
            && (0..b.len()).any(|i| b[i] == b'\r' && b.get(i + 1) != Some(&b'\n'));
        self.files.push(SourceFile {
            path: path.to_path_buf(),
            name,
            text,
            line_starts,
            lone_cr,
        });
        (self.files.len() - 1) as u32
    }

    pub fn file(&self, id: u32) -> &SourceFile {
        &self.files[id as usize]
    }

    pub fn files(&self) -> &[SourceFile] {
        &self.files
    }

    /// `name:line:col` of the start of a span.
    pub fn location(&self, span: Span) -> String {
        let file = self.file(span.file);
        let (line, col) = file.line_col(span.start);
        format!("{}:{}:{}", file.name, line, col)
    }

    /// The text a span covers.
    pub fn text(&self, span: Span) -> &str {
        let file = self.file(span.file);
        file.text
            .get(span.start as usize..span.end as usize)
            .unwrap_or("")
    }
}

/// Where a scene item came from, kept by scene types that a later stage may need to report on.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct SourceRef(pub Span);

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn line_and_column_count_characters_from_one() {
        let mut map = SourceMap::new();
        let id = map.add(Path::new("a.scn"), "a.scn".into(), "ab\ncdé f\n".into());
        let f = map.file(id);
        assert_eq!(f.line_col(0), (1, 1));
        assert_eq!(f.line_col(3), (2, 1));
        // 'é' is two bytes: the 'f' after it is the sixth character of line 2.
        assert_eq!(f.line_col(9), (2, 6));
        assert_eq!(map.location(Span::new(id, 4, 5)), "a.scn:2:2");
    }
}
