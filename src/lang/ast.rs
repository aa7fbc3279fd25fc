//! What the interpreter reads from the token stream: *elements* (a keyword, an expression, the
//! opening of a block, a comma, ...) and the expression trees inside them, each with its span.
//! A block is read where it stands (`Evaluator::in_block` reads its items up to the matching
//! `}`, wherever that token comes from), so an element never holds a block's contents. It holds
//! no scene types and no values: the evaluator gives it meaning.

use std::rc::Rc;

use super::eval::value::Value;
use super::lexer::Token;
use crate::diag::Span;

/// Elements read ahead of time: a function's body, a mesh list's numbers.
pub type Body = Rc<[Element]>;

/// One item of a file or block, in the order written.
#[derive(Clone, Debug)]
pub enum Element {
    /// `keyword { ... }`
    Block(Rc<Block>),
    /// A bare reserved word: `phong`, `translate`, `shadowless`.
    Keyword(Keyword),
    Expr(Rc<Expr>),
    Comma(Span),
    Semicolon(Span),
    /// `[`: the entries of colour maps and similar lists, read with `in_block` up to `]`.
    Bracket(Rc<Bracket>),
    /// `<1, 2, 3>, <4, 5, 6>, ...`: a run of plain number vectors in a mesh2 list.
    Numbers(Rc<NumberRun>),
}

/// Vectors of plain numbers, with the span of each.
#[derive(Debug)]
pub struct NumberRun {
    pub vectors: Vec<LiteralVector>,
    pub spans: Vec<Span>,
    pub span: Span,
}

impl Element {
    pub fn span(&self) -> Span {
        match self {
            Element::Numbers(n) => n.span,
            Element::Block(b) => b.span,
            Element::Keyword(k) => k.span,
            Element::Expr(e) => e.span(),
            Element::Comma(s) | Element::Semicolon(s) => *s,
            Element::Bracket(b) => b.span,
        }
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Keyword {
    /// The reserved word as written (interned: comparing two is comparing text).
    pub name: &'static str,
    pub span: Span,
}

/// `keyword {`: a block whose items follow in the token stream.
#[derive(Debug)]
pub struct Block {
    pub keyword: Keyword,
    /// The keyword and the `{`.
    pub span: Span,
}

/// `[`: a bracketed list whose items follow in the token stream.
#[derive(Debug)]
pub struct Bracket {
    pub span: Span,
}

/// A macro: its body is a stretch of tokens, read again wherever it is called.
#[derive(Debug)]
pub struct MacroDef {
    pub name: Name,
    pub params: Vec<MacroParam>,
    pub body: TokenRange,
    pub span: Span,
}

/// Tokens `start..end` of a file's tokens.
#[derive(Clone, Debug)]
pub struct TokenRange {
    pub tokens: Rc<[Token]>,
    pub start: usize,
    pub end: usize,
}

#[derive(Debug)]
pub struct MacroParam {
    pub name: Name,
    pub optional: bool,
}

/// A name as written, with its span. `reserved` marks a reserved word used as a name.
#[derive(Clone, Debug)]
pub struct Name {
    pub text: Rc<str>,
    pub span: Span,
    pub reserved: bool,
}

/// The target of `#declare`: a name, possibly indexed (`A[i][j]`).
#[derive(Debug)]
pub struct LValue {
    pub name: Name,
    pub indices: Vec<Expr>,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum UnaryOp {
    Neg,
    Plus,
    Not,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum BinaryOp {
    Add,
    Sub,
    Mul,
    Div,
    Lt,
    Le,
    Gt,
    Ge,
    Eq,
    Ne,
    And,
    Or,
    /// `^`, POV-Ray's power operator of function bodies.
    Pow,
}

impl BinaryOp {
    pub fn symbol(self) -> &'static str {
        match self {
            BinaryOp::Add => "+",
            BinaryOp::Sub => "-",
            BinaryOp::Mul => "*",
            BinaryOp::Div => "/",
            BinaryOp::Lt => "<",
            BinaryOp::Le => "<=",
            BinaryOp::Gt => ">",
            BinaryOp::Ge => ">=",
            BinaryOp::Eq => "=",
            BinaryOp::Ne => "!=",
            BinaryOp::And => "&",
            BinaryOp::Or => "|",
            BinaryOp::Pow => "^",
        }
    }
}

/// The colour keywords: `rgb`, `rgbf`, ... and their `srgb` variants.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct RgbKind {
    pub filter: bool,
    pub transmit: bool,
    pub srgb: bool,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Component {
    Red,
    Green,
    Blue,
    Filter,
    Transmit,
}

#[derive(Debug)]
pub enum ColourPart {
    /// `rgb <..>` and friends.
    Spec(RgbKind, Expr, Span),
    /// `red 0.5`, `filter 0.3`.
    Component(Component, Expr, Span),
    /// `color Ident` or `color <..>`: the starting value.
    Base(Expr),
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Constant {
    Pi,
    Tau,
    True,
    False,
    X,
    Y,
    Z,
    T,
    U,
    V,
    Clock,
    ClockDelta,
    ClockOn,
    FrameNumber,
    InitialClock,
    FinalClock,
    InitialFrame,
    FinalFrame,
    ImageWidth,
    ImageHeight,
    Version,
    /// Days since 2000-01-01 00:00:00 UTC.
    Now,
}

#[derive(Debug)]
pub enum Expr {
    Number(f64, Span),
    Str(Rc<str>, Span),
    /// `<a, b, c>` of expressions.
    Vector(Vec<Expr>, Span),
    /// `<1, 2, 3>` of plain numbers (2 to 5 of them).
    Literal(LiteralVector, Span),
    Colour(Vec<ColourPart>, Span),
    Const(Constant, Span),
    /// A name not declared where it was read (or a function's parameter), possibly indexed.
    Ident(Name, Vec<Expr>, Span),
    /// A declared name, with the value it had where it was read: POV-Ray evaluates a name as
    /// it reads it, so a macro's local, read as the macro's last token, keeps its value after
    /// the macro's scope ends.
    Value(Name, Rc<Value>, Vec<Expr>, Span),
    /// A built-in function: `sin(x)`.
    Builtin(&'static str, Vec<Arg>, Span),
    /// A call of a declared function: `F(1, 2)`, with the name's value where it was read (as
    /// `Value` has it: `F` may be a macro's parameter). (Macro calls are expanded where they
    /// stand.)
    Call(Name, Option<Rc<Value>>, Vec<Arg>, Span),
    Unary(UnaryOp, Box<Expr>, Span),
    Binary(BinaryOp, Box<Expr>, Box<Expr>, Span),
    Ternary(Box<Expr>, Box<Expr>, Box<Expr>, Span),
    /// `.x`, `.red`, ...
    Member(Box<Expr>, Name, Span),
}

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LiteralVector {
    pub len: u8,
    pub values: [f64; 5],
}

/// An argument of a built-in or a declared function.
#[derive(Debug)]
pub enum Arg {
    Expr(Expr),
}

impl Arg {
    pub fn span(&self) -> Span {
        match self {
            Arg::Expr(e) => e.span(),
        }
    }
}

impl Expr {
    pub fn span(&self) -> Span {
        match self {
            Expr::Number(_, s)
            | Expr::Str(_, s)
            | Expr::Vector(_, s)
            | Expr::Literal(_, s)
            | Expr::Colour(_, s)
            | Expr::Const(_, s)
            | Expr::Ident(_, _, s)
            | Expr::Value(_, _, _, s)
            | Expr::Builtin(_, _, s)
            | Expr::Call(_, _, _, s)
            | Expr::Unary(_, _, s)
            | Expr::Binary(_, _, _, s)
            | Expr::Ternary(_, _, _, s)
            | Expr::Member(_, _, s) => *s,
        }
    }
}
