//! Reading a block's arguments (a float, a vector, a flag) and the errors for an element a block
//! does not take, which name what it does take.

use std::rc::Rc;

use glam::DVec3;

use super::super::value::Value;
use super::super::{EResult, Evaluator};
use super::table::Table;
use super::unsupported::{UNSUPPORTED, unsupported};
use crate::diag::Span;
use crate::diag::{Code, Diagnostic};
use crate::lang::ast::{Element, Expr};
use crate::scene::Rgbft;

impl Evaluator<'_> {
    pub(super) fn expect_expr(&mut self, what: &str, example: &str) -> EResult<Rc<Expr>> {
        match self.next()? {
            Some(Element::Expr(e)) => Ok(e),
            Some(other) => Err(Diagnostic::error(
                Code::EvalExpectedValue,
                format!("expected {what}, found {}", describe(&other)),
            )
            .at(other.span(), format!("{what} is expected here"))
            .help(format!("write {what} like {example}"))),
            None => Err(Diagnostic::error(
                Code::EvalExpectedValue,
                format!("expected {what}, found the end of the block"),
            )
            .at(self.end_span(), format!("{what} is missing"))
            .help(format!("write {what} like {example}"))),
        }
    }

    pub(super) fn expect_float(&mut self, what: &str) -> EResult<f64> {
        let e = self.expect_expr(what, "0.5")?;
        self.float(&e, what)
    }

    pub(super) fn expect_vector(&mut self, what: &str) -> EResult<DVec3> {
        let e = self.expect_expr(what, "<1, 2, 3>")?;
        self.vector(&e, what)
    }

    pub(super) fn expect_colour(&mut self, what: &str) -> EResult<Rgbft> {
        let e = self.expect_expr(what, "rgb <1, 0.5, 0>")?;
        self.colour(&e)
    }

    /// Takes a bare flag keyword (`open`) if it comes next.
    pub(super) fn take_flag(&mut self, name: &str) -> EResult<bool> {
        if let Some(Element::Keyword(k)) = self.peek()?
            && k.name == name
        {
            self.advance();
            return Ok(true);
        }
        Ok(false)
    }

    /// A keyword's optional value: `metallic` alone or `metallic 0.5`.
    pub(super) fn optional_float(&mut self, default: f64) -> EResult<f64> {
        if let Some(Element::Expr(e)) = self.peek()? {
            self.advance();
            return self.float(&e, "this value");
        }
        Ok(default)
    }

    /// A float if one comes next (`[2, gradient x]`), else `default` (`[gradient x]`); what
    /// follows may be any other value, which is left to be read.
    pub(super) fn optional_weight(&mut self, default: f64) -> EResult<f64> {
        if let Some(Element::Expr(e)) = self.peek()?
            && let Value::Float(f) = self.eval(&e)?
        {
            self.advance();
            return Ok(f);
        }
        Ok(default)
    }

    pub(super) fn expect_end(&mut self, block: &str) -> EResult<()> {
        match self.peek()? {
            None => Ok(()),
            Some(el) => Err(Diagnostic::error(
                Code::EvalUnexpected,
                format!("{} is not expected in `{block}`", describe(&el)),
            )
            .at(el.span(), "nothing more is expected here")),
        }
    }

    /// A bare name that nothing declared: most likely a misspelt keyword.
    pub(super) fn is_undeclared(&self, e: &Expr) -> bool {
        matches!(e, Expr::Ident(name, _, _) if !self.scopes.is_defined(&name.text))
    }

    /// `unexpected` for a block with a keyword table.
    pub(super) fn unexpected_in<T>(&self, el: &Element, table: &Table<T>) -> Diagnostic {
        self.unexpected(el, table.block, &table.takes())
    }

    /// An element a block's builder does not accept: names the likely intent.
    pub(super) fn unexpected(&self, el: &Element, block: &str, valid: &[&str]) -> Diagnostic {
        match el {
            Element::Keyword(k) if UNSUPPORTED.contains(&k.name) => unsupported(k),
            Element::Keyword(k) => {
                let mut d = Diagnostic::error(
                    Code::EvalUnexpectedKeyword,
                    format!("`{}` is not valid in `{block}`", k.name),
                )
                .at(k.span, format!("not valid in {block}"));
                if let Some(s) = crate::diag::suggest(k.name, valid.iter().copied()) {
                    d = d.help(format!("did you mean `{s}`?"));
                } else {
                    d = d.help(format!("`{block}` takes: {}", valid.join(", ")));
                }
                d
            }
            Element::Expr(e) => match &**e {
                Expr::Ident(name, _, _) if !self.scopes.is_defined(&name.text) => {
                    let mut d = Diagnostic::error(
                        Code::EvalUnknownKeyword,
                        format!("unknown keyword `{}` in `{block}`", name.text),
                    )
                    .at(name.span, "neither a keyword nor a declared name");
                    let candidates = valid.iter().copied().chain(self.scopes.names());
                    if let Some(s) = crate::diag::suggest(&name.text, candidates) {
                        d = d.help(format!("did you mean `{s}`?"));
                    } else {
                        d = d.help(format!("`{block}` takes: {}", valid.join(", ")));
                    }
                    d
                }
                _ => Diagnostic::error(
                    Code::EvalUnexpectedValue,
                    format!("unexpected value in `{block}`"),
                )
                .at(e.span(), "a value where a keyword is expected")
                .help(format!(
                    "a value follows a keyword here, as in `translate <1, 0, 0>`; `{block}` takes: {}",
                    valid.join(", ")
                )),
            },
            other => Diagnostic::error(
                Code::EvalUnexpected,
                format!("{} is not expected in `{block}`", describe(other)),
            )
            .at(other.span(), "not expected here")
            .help(format!("`{block}` takes: {}", valid.join(", "))),
        }
    }

    pub(super) fn unexpected_value_in(
        &self,
        v: &Value,
        span: Span,
        block: &str,
        valid: &[&str],
    ) -> Diagnostic {
        Diagnostic::error(
            Code::EvalUnexpectedValue,
            format!("unexpected {} in `{block}`", v.kind()),
        )
        .at(span, format!("this is {}", v.kind()))
        .help(format!("`{block}` takes: {}", valid.join(", ")))
    }
}

pub(in crate::lang::eval) fn describe(el: &Element) -> String {
    match el {
        Element::Block(b) => format!("a `{}` block", b.keyword.name),
        Element::Keyword(k) => format!("`{}`", k.name),
        Element::Expr(_) => "a value".into(),
        Element::Comma(_) => "`,`".into(),
        Element::Semicolon(_) => "`;`".into(),
        Element::Bracket(_) => "a `[ ... ]` entry".into(),
        Element::Numbers(_) => "a list of vectors".into(),
    }
}
