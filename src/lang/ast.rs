//! The syntax tree of a scene file: what `grammar/scene.pest` recognised, with the span of every
//! node. It holds no scene types and no values: the evaluator gives it meaning. Bodies are shared
//! (`Rc<[Element]>`) so the evaluator can walk a loop body or a macro many times without copying.

use std::rc::Rc;

use super::source::Span;

/// A sequence of elements: a file, a block's contents, a directive's body.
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
    /// `[ ... ]`, the entries of colour maps and similar lists.
    Bracket(Rc<Bracket>),
    /// `<1, 2, 3>, <4, 5, 6>, ...`: a run of plain number vectors in a mesh2 list.
    Numbers(Rc<NumberRun>),
    Directive(Rc<Directive>),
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
            Element::Directive(d) => d.span,
        }
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Keyword {
    /// The reserved word as written (interned: comparing two is comparing text).
    pub name: &'static str,
    pub span: Span,
}

#[derive(Debug)]
pub struct Block {
    pub keyword: Keyword,
    pub body: Body,
    pub span: Span,
}

#[derive(Debug)]
pub struct Bracket {
    pub body: Body,
    pub span: Span,
}

#[derive(Debug)]
pub struct Directive {
    pub kind: DirectiveKind,
    pub span: Span,
    /// The span of `#name` alone, for errors about the directive itself.
    pub head: Span,
}

#[derive(Debug)]
pub enum DirectiveKind {
    Declare {
        local: bool,
        target: LValue,
        value: DeclValue,
    },
    Undef(Name),
    If {
        branches: Vec<(Expr, Body)>,
        otherwise: Option<Body>,
    },
    IfDef {
        negate: bool,
        name: LValue,
        then: Body,
        otherwise: Option<Body>,
    },
    While {
        cond: Expr,
        body: Body,
    },
    For {
        var: Name,
        from: Expr,
        to: Expr,
        step: Option<Expr>,
        body: Body,
    },
    Switch {
        value: Expr,
        clauses: Vec<SwitchClause>,
        otherwise: Option<Body>,
    },
    Macro(Rc<MacroDef>),
    Include(Expr),
    Version(Expr),
    Message {
        level: MessageLevel,
        text: Expr,
    },
    Default(Body),
    Break,
    /// `#word` that is no directive Prism knows.
    Unknown(Name),
    /// POV-Ray's `#fopen`, `#fclose`, `#read`, `#write`: parsed, refused when run.
    FileIo(Name),
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum MessageLevel {
    Debug,
    Warning,
    Error,
}

#[derive(Debug)]
pub struct SwitchClause {
    pub test: SwitchTest,
    pub body: Body,
    pub span: Span,
}

#[derive(Debug)]
pub enum SwitchTest {
    Case(Expr),
    Range(Expr, Expr),
}

#[derive(Debug)]
pub struct MacroDef {
    pub name: Name,
    pub params: Vec<MacroParam>,
    pub body: Body,
    pub span: Span,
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

#[derive(Debug)]
pub enum DeclValue {
    Block(Rc<Block>),
    Expr(Expr),
    Array(ArrayDecl),
    Function(Rc<FunctionDef>),
}

/// `function(a, b) { body }`; without parameters the body reads `x`, `y`, `z`.
#[derive(Debug)]
pub struct FunctionDef {
    pub params: Vec<Name>,
    pub body: Body,
    pub span: Span,
}

#[derive(Debug)]
pub struct ArrayDecl {
    pub dims: Vec<Expr>,
    pub items: Option<Vec<ArrayItem>>,
    pub span: Span,
}

#[derive(Debug)]
pub enum ArrayItem {
    Nested(Vec<ArrayItem>, Span),
    Block(Rc<Block>),
    Expr(Expr),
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
    /// A declared name, possibly indexed.
    Ident(Name, Vec<Expr>, Span),
    /// A built-in function: `sin(x)`.
    Builtin(&'static str, Vec<Arg>, Span),
    /// A macro call: `Ball(P, 0.5)`.
    Call(Name, Vec<Arg>, Span),
    Unary(UnaryOp, Box<Expr>, Span),
    Binary(BinaryOp, Box<Expr>, Box<Expr>, Span),
    Ternary(Box<Expr>, Box<Expr>, Box<Expr>, Span),
    /// `.x`, `.red`, ...
    Member(Box<Expr>, Name, Span),
    /// A directive where only a value may stand.
    Misplaced(Rc<Directive>),
}

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LiteralVector {
    pub len: u8,
    pub values: [f64; 5],
}

/// An argument of a call: an expression, or a block such as `texture { .. }` (macros only).
#[derive(Debug)]
pub enum Arg {
    Expr(Expr),
    Block(Rc<Block>),
}

impl Arg {
    pub fn span(&self) -> Span {
        match self {
            Arg::Expr(e) => e.span(),
            Arg::Block(b) => b.span,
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
            | Expr::Builtin(_, _, s)
            | Expr::Call(_, _, s)
            | Expr::Unary(_, _, s)
            | Expr::Binary(_, _, _, s)
            | Expr::Ternary(_, _, _, s)
            | Expr::Member(_, _, s) => *s,
            Expr::Misplaced(d) => d.span,
        }
    }
}
