//! Files a scene reads and writes: `#fopen Name "file" read|write|append`, `#read (Name, Var,
//! ...)`, `#write (Name, item, ...)` and `#fclose Name`.
//!
//! As in POV-Ray 3.7:
//! - `#read` takes literals only, separated by commas: floats (with a sign), vectors of two to
//!   five of them, strings (with their escapes). Each lands in its variable as `#declare` would
//!   put it there. Once the last item is read the file closes and its name is undefined, so
//!   `#while (defined(In)) #read (In, X) ... #end` reads every item.
//! - `#write` prints strings as they are, floats as C's `"%g"`, vectors as `<x,y,z> `.
//! - `#fclose` of a name that is not defined (a file that closed at its end) does nothing.
//!
//! Confined as includes are: a file is read only below the folders a scene may read (its own,
//! the include paths, `--allow-path`); a file is written only below an `--allow-path` folder,
//! so `prism check` of a downloaded scene writes nothing. What is written is kept until the
//! file closes (`#fclose`, or the end of the scene) and then replaces the file at once: no
//! half-written file is left.

use std::cell::RefCell;
use std::path::{Path, PathBuf};
use std::rc::Rc;

use super::cfmt::format_g;
use super::cursor::describe_token;
use super::value::{Value, VecN};
use super::{EResult, Evaluator};
use crate::diag::Span;
use crate::diag::{Code, Diagnostic};
use crate::lang::ast::{LValue, Name};
use crate::lang::lexer::{Tok, Token};

/// An open file, as the value of its name.
#[derive(Debug)]
pub struct DataFile {
    /// The file name as the scene wrote it.
    pub name: String,
    /// The `#fopen` that opened it.
    pub opened: Span,
    state: RefCell<State>,
}

#[derive(Debug)]
enum State {
    Reading { tokens: Rc<[Token]>, pos: usize },
    Writing { path: PathBuf, text: String },
    Closed,
}

/// What `#read` takes from a file at a time.
enum Item {
    Value(Value),
    /// The file has nothing more.
    End,
}

impl DataFile {
    fn is_reading(&self) -> bool {
        matches!(&*self.state.borrow(), State::Reading { .. })
    }

    /// Writes what was kept for a file open for writing, at once (through a temporary file
    /// beside it), and closes it.
    fn close(&self) -> std::io::Result<()> {
        let state = std::mem::replace(&mut *self.state.borrow_mut(), State::Closed);
        if let State::Writing { path, text } = state {
            let file_name = path.file_name().unwrap_or_default().to_string_lossy();
            let tmp = path.with_file_name(format!(".{file_name}.prism-partial"));
            std::fs::write(&tmp, text.as_bytes())?;
            if let Err(e) = std::fs::rename(&tmp, &path) {
                let _ = std::fs::remove_file(&tmp);
                return Err(e);
            }
        }
        Ok(())
    }

    /// The next literal of a file open for reading, skipping the comma after it.
    fn read_item(&self) -> EResult<Item> {
        let mut state = self.state.borrow_mut();
        let State::Reading { tokens, pos } = &mut *state else {
            return Ok(Item::End);
        };
        let tokens = tokens.clone();
        let Some(first) = tokens.get(*pos) else {
            return Ok(Item::End);
        };
        let value = if first.is_op("<") {
            *pos += 1;
            let mut parts = Vec::new();
            loop {
                parts.push(signed_number(&tokens, pos, first.span)?);
                match tokens.get(*pos) {
                    Some(t) if t.is_op(",") => *pos += 1,
                    Some(t) if t.is_op(">") => {
                        *pos += 1;
                        break;
                    }
                    t => return Err(bad_item(t, first.span, "`,` or `>` in the vector")),
                }
            }
            if !(2..=5).contains(&parts.len()) {
                return Err(Diagnostic::error(
                    Code::IoReadItem,
                    format!(
                        "a vector in a data file has 2 to 5 components, not {}",
                        parts.len()
                    ),
                )
                .at(first.span, "this vector"));
            }
            Value::Vector(VecN::new(&parts))
        } else if let Tok::Str(s) = &first.tok {
            *pos += 1;
            Value::Str(s.clone())
        } else {
            Value::Float(signed_number(&tokens, pos, first.span)?)
        };
        if tokens.get(*pos).is_some_and(|t| t.is_op(",")) {
            *pos += 1;
        }
        Ok(Item::Value(value))
    }

    fn at_end(&self) -> bool {
        match &*self.state.borrow() {
            State::Reading { tokens, pos } => *pos >= tokens.len(),
            _ => true,
        }
    }
}

/// A float literal with an optional sign.
fn signed_number(tokens: &[Token], pos: &mut usize, near: Span) -> EResult<f64> {
    let mut sign = 1.0;
    if let Some(t) = tokens.get(*pos)
        && (t.is_op("-") || t.is_op("+"))
    {
        if t.is_op("-") {
            sign = -1.0;
        }
        *pos += 1;
    }
    match tokens.get(*pos) {
        Some(Token {
            tok: Tok::Number(n),
            ..
        }) => {
            *pos += 1;
            Ok(sign * n)
        }
        t => Err(bad_item(t, near, "a float, a vector or a string")),
    }
}

fn bad_item(t: Option<&Token>, near: Span, wanted: &str) -> Diagnostic {
    let (found, span) = match t {
        Some(t) => (describe_token(t), t.span),
        None => ("the end of the file".to_string(), near),
    };
    Diagnostic::error(
        Code::IoReadItem,
        format!("expected {wanted} in the data file, found {found}"),
    )
    .at(span, "here")
    .help("#read takes literals separated by commas: 1.5, <1, 2, 3>, \"text\"")
}

impl Evaluator<'_> {
    /// `#fopen Name "file" read|write|append`.
    pub(super) fn fopen(&mut self, head: Span) -> EResult<()> {
        let name = self.directive_name("#fopen")?;
        let r = self.open_as(&name, head);
        if r.is_err() {
            // Its `#read`s and `#write`s do not each report the file again.
            let failed = super::value::UnsupportedDecl::failed(name.span);
            let _ = self.assign_read(&name, failed);
        }
        r
    }

    fn open_as(&mut self, name: &Name, head: Span) -> EResult<()> {
        let e = self.parse_expr()?;
        let file = self.string(&e, "the file name")?;
        let file_span = e.span();
        let mode = match self.raw_next() {
            Some(Token {
                tok: Tok::Reserved(m @ ("read" | "write" | "append")),
                ..
            }) => m,
            Some(t) => {
                return Err(Diagnostic::error(
                    Code::ParseSyntax,
                    format!(
                        "expected `read`, `write` or `append` after the file name, found {}",
                        describe_token(&t)
                    ),
                )
                .at(t.span, "the mode is expected here")
                .help(format!("write `#fopen {} \"{file}\" read`", name.text)));
            }
            None => {
                return Err(Diagnostic::error(
                    Code::ParseSyntax,
                    "expected `read`, `write` or `append` after the file name, found the end of the file",
                )
                .at(self.end_of_input(), "the file ends here"));
            }
        };
        let state = if mode == "read" {
            let resolved = self.resolve_file(&file, file_span)?;
            let tokens = self.load_file(resolved, &file, file_span)?;
            State::Reading { tokens, pos: 0 }
        } else {
            let path = self.writable_path(&file, file_span)?;
            let text = if mode == "append" {
                match std::fs::read(&path) {
                    Ok(bytes) => String::from_utf8_lossy(&bytes).into_owned(),
                    Err(e) if e.kind() == std::io::ErrorKind::NotFound => String::new(),
                    Err(e) => return Err(io_error(&path, &e, file_span)),
                }
            } else {
                String::new()
            };
            State::Writing { path, text }
        };
        // A name that already names an open file closes that one first.
        if let Some(Value::File(old)) = self.scopes.get(&name.text) {
            self.close_file(&old, head)?;
        }
        let f = Rc::new(DataFile {
            name: file,
            opened: head,
            state: RefCell::new(state),
        });
        self.open_files.push(f.clone());
        self.assign_read(name, Value::File(f))
    }

    /// `#fclose Name`.
    pub(super) fn fclose(&mut self, head: Span) -> EResult<()> {
        let name = self.directive_name("#fclose")?;
        match self.scopes.get(&name.text) {
            // A file that closed at its end, or never opened: nothing to do, as in POV-Ray.
            None => Ok(()),
            Some(Value::Unsupported(u)) if u.is_failure() => {
                self.scopes.undef(&name.text);
                Ok(())
            }
            Some(Value::File(f)) => {
                self.close_file(&f, head)?;
                self.scopes.undef(&name.text);
                Ok(())
            }
            Some(v) => Err(not_a_file(&name, &v)),
        }
    }

    /// `#read (Name, Var, ...)`.
    pub(super) fn read_directive(&mut self, head: Span) -> EResult<()> {
        self.expect_op("(", "after `#read`")?;
        let name = self.directive_name("#read (")?;
        let file = self.file_value(&name)?;
        if !file.is_reading() {
            return Err(Diagnostic::error(
                Code::IoMode,
                format!("`{}` is open for writing, not reading", name.text),
            )
            .at(name.span, "this file")
            .help("open it with `#fopen Name \"file\" read` to read it"));
        }
        let mut targets = Vec::new();
        while self.next_is_op(",") {
            self.raw_advance();
            targets.push(self.directive_name("#read (File,")?);
        }
        self.expect_op(")", "to close `#read`")?;
        if targets.is_empty() {
            return Err(Diagnostic::error(
                Code::ParseSyntax,
                "`#read` names no variable to read into",
            )
            .at(head, "this #read")
            .help(format!("write `#read ({}, Var1, Var2)`", name.text)));
        }
        for target in targets {
            match file.read_item()? {
                Item::Value(v) => self.assign_read(&target, v)?,
                Item::End => break,
            }
            if file.at_end() {
                break;
            }
        }
        if file.at_end() {
            // POV-Ray closes a file read to its end and undefines its name.
            self.close_file(&file, head)?;
            self.scopes.undef(&name.text);
        }
        Ok(())
    }

    /// `#write (Name, item, ...)`: strings, floats and vectors.
    pub(super) fn write_directive(&mut self, _head: Span) -> EResult<()> {
        self.expect_op("(", "after `#write`")?;
        let name = self.directive_name("#write (")?;
        let file = self.file_value(&name)?;
        let mut out = String::new();
        loop {
            if self.next_is_op(",") {
                self.raw_advance();
            }
            if self.next_is_op(")") {
                self.raw_advance();
                break;
            }
            let e = self.parse_full_expr(1)?;
            match self.eval(&e)? {
                Value::Str(s) => out.push_str(&s),
                Value::Float(f) => out.push_str(&format_g(f)),
                Value::Vector(v) => {
                    let parts: Vec<String> = v.values().iter().map(|c| format_g(*c)).collect();
                    out.push('<');
                    out.push_str(&parts.join(","));
                    out.push_str("> ");
                }
                other => {
                    return Err(Diagnostic::error(
                        Code::EvalTypeMismatch,
                        format!(
                            "`#write` writes strings, floats and vectors, not {}",
                            other.kind()
                        ),
                    )
                    .at(e.span(), "this value")
                    .help("write its components, or a string made with str() or vstr()"));
                }
            }
        }
        let mut state = file.state.borrow_mut();
        match &mut *state {
            State::Writing { text, .. } => {
                if text.len() + out.len() > MAX_WRITTEN {
                    return Err(Diagnostic::error(
                        Code::LimitFileSize,
                        format!(
                            "the scene writes more than {} MB to `{}`",
                            MAX_WRITTEN >> 20,
                            file.name
                        ),
                    )
                    .at(name.span, "this file"));
                }
                text.push_str(&out);
                Ok(())
            }
            _ => Err(Diagnostic::error(
                Code::IoMode,
                format!("`{}` is open for reading, not writing", name.text),
            )
            .at(name.span, "this file")
            .help("open it with `#fopen Name \"file\" write` (or `append`) to write it")),
        }
    }

    /// Closes every file still open (at the end of the scene), reporting what cannot be written.
    pub(super) fn close_all_files(&mut self) {
        for f in std::mem::take(&mut self.open_files) {
            if let Err(e) = f.close()
                && let Some(path) = self.path_of(&f)
            {
                self.report(io_error(&path, &e, f.opened));
            }
        }
    }

    fn path_of(&self, f: &DataFile) -> Option<PathBuf> {
        Some(self.file_dir(f.opened).join(&f.name))
    }

    fn close_file(&mut self, f: &Rc<DataFile>, at: Span) -> EResult<()> {
        let path = self.path_of(f);
        self.open_files.retain(|o| !Rc::ptr_eq(o, f));
        f.close()
            .map_err(|e| io_error(&path.unwrap_or_default(), &e, at))
    }

    fn file_value(&mut self, name: &Name) -> EResult<Rc<DataFile>> {
        match self.scopes.get(&name.text) {
            Some(Value::File(f)) => Ok(f),
            Some(Value::Unsupported(u)) if u.is_failure() => Err(Diagnostic::error(
                super::expr::FAILED_DECLARATION,
                format!("`{}` did not open", name.text),
            )
            .at(name.span, "this file")),
            Some(v) => Err(not_a_file(name, &v)),
            None => Err(Diagnostic::error(
                Code::IoNotOpen,
                format!("`{}` is not an open file", name.text),
            )
            .at(name.span, "this name")
            .help("open it first with `#fopen Name \"file\" read`; a file read to its end closes by itself (test `defined(Name)`)")),
        }
    }

    /// Sets a variable as `#declare` does (`#read` and `#fopen` make their names so).
    fn assign_read(&mut self, name: &Name, v: Value) -> EResult<()> {
        let target = LValue {
            name: name.clone(),
            indices: Vec::new(),
        };
        self.assign(false, &target, v)
    }

    /// The folder of the file a span is in: where a relative file name is taken from.
    fn file_dir(&self, span: Span) -> PathBuf {
        self.sources
            .file(span.file)
            .path
            .parent()
            .map(Path::to_path_buf)
            .unwrap_or_else(|| PathBuf::from("."))
    }

    /// Where `#fopen ... write` may write `name`: below an `--allow-path` folder only.
    fn writable_path(&self, name: &str, span: Span) -> EResult<PathBuf> {
        let path = self.file_dir(span).join(name);
        let dir = path.parent().unwrap_or(Path::new("."));
        let canon_dir = std::fs::canonicalize(if dir.as_os_str().is_empty() {
            Path::new(".")
        } else {
            dir
        })
        .map_err(|e| io_error(&path, &e, span))?;
        let file_name = path.file_name().ok_or_else(|| {
            Diagnostic::error(Code::IoWrite, format!("`{name}` does not name a file"))
                .at(span, "this name")
        })?;
        let target = canon_dir.join(file_name);
        if self.writable.iter().any(|w| target.starts_with(w)) {
            Ok(target)
        } else {
            Err(Diagnostic::error(
                Code::IoRefusedPath,
                format!("the scene may not write `{name}`"),
            )
            .at(span, "refused")
            .help(format!(
                "a scene writes files only below a folder given with --allow-path; to let it write here, add --allow-path with the folder of {}",
                self.sources.file(span.file).name
            )))
        }
    }
}

/// The most a scene may write to one file.
const MAX_WRITTEN: usize = 256 << 20;

fn not_a_file(name: &Name, v: &Value) -> Diagnostic {
    Diagnostic::error(
        Code::EvalTypeMismatch,
        format!("`{}` is {}, not a file", name.text, v.kind()),
    )
    .at(name.span, "this name")
    .help("open a file with `#fopen Name \"file\" read`")
}

fn io_error(path: &Path, e: &std::io::Error, span: Span) -> Diagnostic {
    Diagnostic::error(
        Code::IoWrite,
        format!("cannot write `{}`: {e}", path.display()),
    )
    .at(span, "this file")
}
