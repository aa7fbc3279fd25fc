//! User-defined functions as POV-Ray has them: float functions of up to 56 parameters, compiled
//! once (by `lang::eval::function`) into a short list of stack operations and evaluated with no
//! allocation and no look at the syntax they came from. Patterns, isosurfaces, height fields and
//! parse-time calls all evaluate the same `Function`.
//!
//! The code is a stack machine: each operation pops its operands and pushes its result; a
//! frame's first slots are its parameters, then the counters of `sum` and `prod` and the
//! temporaries of `select`. A call runs the callee in a frame of its own. POV-Ray forbids a
//! function to call itself (it is not declared until its body is read), so calls nest only as
//! deep as the scene wrote them.

pub mod internal;

use std::sync::Arc;

use glam::DVec3;

use super::colour::grey;
use super::pattern::{Pattern, Warps};
use super::texture::Pigment;
pub use internal::Internal;

/// A compiled float function.
#[derive(Debug)]
pub struct Function {
    /// How many arguments it takes.
    pub params: usize,
    code: Box<[Op]>,
    /// Parameters plus locals.
    slots: usize,
    /// The frame a call needs, the frames of what it calls included (they run in the part of
    /// its stack above their arguments).
    frame: usize,
}

/// Functions compare as the same compiled code.
impl PartialEq for Function {
    fn eq(&self, other: &Function) -> bool {
        std::ptr::eq(self, other)
    }
}

/// A pattern read as a function: `function { pattern { ... } }`, its value with its warps.
#[derive(Clone, Debug, PartialEq)]
pub struct PatternFn {
    pub warps: Warps,
    pub pattern: Pattern,
}

impl PatternFn {
    pub fn value(&self, p: DVec3) -> f64 {
        self.pattern.value(self.warps.apply(p))
    }
}

/// What a pigment function's call reads of the colour.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Channel {
    Red,
    Green,
    Blue,
    Filter,
    Transmit,
    Gray,
}

impl Channel {
    /// The channel a member name (`.red`, `.x`, `.gray`, ...) reads.
    pub fn from_member(name: &str) -> Option<Channel> {
        Some(match name {
            "red" | "x" | "u" => Channel::Red,
            "green" | "y" | "v" => Channel::Green,
            "blue" | "z" => Channel::Blue,
            "filter" | "t" => Channel::Filter,
            "transmit" => Channel::Transmit,
            "gray" | "grey" => Channel::Gray,
            _ => return None,
        })
    }
}

/// One-operand operations.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Math1 {
    Neg,
    Not,
    Abs,
    Acos,
    Acosh,
    Asin,
    Asinh,
    Atan,
    Atanh,
    Ceil,
    Cos,
    Cosh,
    Degrees,
    Exp,
    Floor,
    Int,
    Ln,
    Log,
    Radians,
    Sin,
    Sinh,
    Sqrt,
    Tan,
    Tanh,
}

impl Math1 {
    /// The built-in function of this name, if it is one of these.
    pub fn from_name(name: &str) -> Option<Math1> {
        Some(match name {
            "abs" => Math1::Abs,
            "acos" => Math1::Acos,
            "acosh" => Math1::Acosh,
            "asin" => Math1::Asin,
            "asinh" => Math1::Asinh,
            "atan" => Math1::Atan,
            "atanh" => Math1::Atanh,
            "ceil" => Math1::Ceil,
            "cos" => Math1::Cos,
            "cosh" => Math1::Cosh,
            "degrees" => Math1::Degrees,
            "exp" => Math1::Exp,
            "floor" => Math1::Floor,
            "int" => Math1::Int,
            "ln" => Math1::Ln,
            "log" => Math1::Log,
            "radians" => Math1::Radians,
            "sin" => Math1::Sin,
            "sinh" => Math1::Sinh,
            "sqrt" => Math1::Sqrt,
            "tan" => Math1::Tan,
            "tanh" => Math1::Tanh,
            _ => return None,
        })
    }

    #[inline]
    pub fn apply(self, a: f64) -> f64 {
        match self {
            Math1::Neg => -a,
            Math1::Not => truth(a == 0.0),
            Math1::Abs => a.abs(),
            Math1::Acos => a.acos(),
            Math1::Acosh => a.acosh(),
            Math1::Asin => a.asin(),
            Math1::Asinh => a.asinh(),
            Math1::Atan => a.atan(),
            Math1::Atanh => a.atanh(),
            Math1::Ceil => a.ceil(),
            Math1::Cos => a.cos(),
            Math1::Cosh => a.cosh(),
            Math1::Degrees => a.to_degrees(),
            Math1::Exp => a.exp(),
            Math1::Floor => a.floor(),
            Math1::Int => a.trunc(),
            Math1::Ln => a.ln(),
            Math1::Log => a.log10(),
            Math1::Radians => a.to_radians(),
            Math1::Sin => a.sin(),
            Math1::Sinh => a.sinh(),
            Math1::Sqrt => a.sqrt(),
            Math1::Tan => a.tan(),
            Math1::Tanh => a.tanh(),
        }
    }
}

/// Two-operand operations.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Math2 {
    Add,
    Sub,
    Mul,
    Div,
    Pow,
    Lt,
    Le,
    Gt,
    Ge,
    Eq,
    Ne,
    And,
    Or,
    Atan2,
    Mod,
    Min,
    Max,
}

impl Math2 {
    #[inline]
    pub fn apply(self, a: f64, b: f64) -> f64 {
        match self {
            Math2::Add => a + b,
            Math2::Sub => a - b,
            Math2::Mul => a * b,
            Math2::Div => a / b,
            Math2::Pow => a.powf(b),
            Math2::Lt => truth(a < b),
            Math2::Le => truth(a <= b),
            Math2::Gt => truth(a > b),
            Math2::Ge => truth(a >= b),
            Math2::Eq => truth(a == b),
            Math2::Ne => truth(a != b),
            Math2::And => truth(a != 0.0 && b != 0.0),
            Math2::Or => truth(a != 0.0 || b != 0.0),
            Math2::Atan2 => a.atan2(b),
            Math2::Mod => a % b,
            Math2::Min => a.min(b),
            Math2::Max => a.max(b),
        }
    }
}

fn truth(b: bool) -> f64 {
    if b { 1.0 } else { 0.0 }
}

/// One operation of a function's code.
#[derive(Clone, Debug)]
pub enum Op {
    Const(f64),
    /// Push slot `n` (a parameter or a local).
    Load(u16),
    /// Pop into slot `n`.
    Store(u16),
    Unary(Math1),
    Binary(Math2),
    /// `a op c` with the constant on the right: the commonest shape of a term.
    BinaryConst(Math2, f64),
    /// `a op slot`: the right operand a parameter or local, not pushed first.
    BinarySlot(Math2, u16),
    /// Pop; jump to the operation at this index if it was zero.
    JumpIfZero(u32),
    /// Pop; jump if it was less than zero (`select`'s test).
    JumpIfNegative(u32),
    Jump(u32),
    /// Pop the callee's arguments, push its value.
    Call(Arc<Function>),
    /// Pop x, y, z and the internal function's parameters.
    Internal(Internal),
    /// Pop x, y, z; push the pattern's value there.
    Pattern(Arc<PatternFn>),
    /// Pop x, y, z; push a channel of the pigment's colour there.
    Pigment(Arc<Pigment>, Channel),
}

/// Where a function's code is being assembled: operations, with the stack depth tracked.
#[derive(Default)]
pub struct Assembler {
    code: Vec<Op>,
    depth: usize,
    max_depth: usize,
    slots: usize,
    /// The last operation a jump lands on: nothing before it may be folded into what follows.
    fence: Option<u32>,
}

impl Assembler {
    pub fn new(params: usize) -> Assembler {
        Assembler {
            slots: params,
            ..Assembler::default()
        }
    }

    /// A new local slot (a `sum` counter, a `select` test).
    pub fn local(&mut self) -> u16 {
        self.slots += 1;
        (self.slots - 1) as u16
    }

    /// Where the next operation goes.
    pub fn here(&self) -> u32 {
        self.code.len() as u32
    }

    /// Appends `op`, which pops `pops` values and pushes `pushes`.
    pub fn push(&mut self, op: Op) {
        let (pops, pushes) = match &op {
            Op::Const(_) | Op::Load(_) => (0, 1),
            Op::Store(_) | Op::JumpIfZero(_) | Op::JumpIfNegative(_) => (1, 0),
            Op::Unary(_) | Op::BinaryConst(..) | Op::BinarySlot(..) => (1, 1),
            Op::Binary(_) => (2, 1),
            Op::Jump(_) => (0, 0),
            Op::Call(f) => (f.params, 1),
            Op::Internal(i) => (3 + i.extra_params(), 1),
            Op::Pattern(_) | Op::Pigment(..) => (3, 1),
        };
        // Folding the commonest pair: a constant, then an operation on it.
        if let (Op::Binary(m), Some(Op::Const(c))) = (&op, self.code.last())
            && self
                .fence
                .is_none_or(|f| (f as usize) + 1 < self.code.len())
        {
            let c = *c;
            self.code.pop();
            self.code.push(Op::BinaryConst(*m, c));
            self.depth -= 1;
            return;
        }
        debug_assert!(self.depth >= pops, "stack underflow assembling {op:?}");
        self.depth = self.depth + pushes - pops;
        self.max_depth = self.max_depth.max(self.depth);
        self.code.push(op);
    }

    /// Where the next operation goes, as the target of a jump back to it (a loop's head).
    pub fn label(&mut self) -> u32 {
        self.fence = Some(self.here());
        self.here()
    }

    /// Sets the target of the jump at `at` to the next operation.
    pub fn land(&mut self, at: u32) {
        let here = self.label();
        match &mut self.code[at as usize] {
            Op::Jump(t) | Op::JumpIfZero(t) | Op::JumpIfNegative(t) => *t = here,
            _ => unreachable!("only jumps land"),
        }
    }

    /// The stack depth now; after one branch of a choice, set back for the other.
    pub fn depth(&self) -> usize {
        self.depth
    }

    pub fn set_depth(&mut self, d: usize) {
        self.depth = d;
    }

    pub fn finish(self, params: usize) -> Function {
        debug_assert_eq!(self.depth, 1, "a function leaves one value");
        let callees = self
            .code
            .iter()
            .filter_map(|op| match op {
                Op::Call(f) => Some(f.frame),
                _ => None,
            })
            .max()
            .unwrap_or(0);
        Function {
            params,
            code: self.code.into_boxed_slice(),
            slots: self.slots,
            frame: self.slots + self.max_depth + callees,
        }
    }
}

impl Function {
    /// The function of `args` (as many as it takes; missing ones are 0, extra ones unread).
    pub fn eval(&self, args: &[f64]) -> f64 {
        // A frame of the smallest of a few sizes that holds it, on the machine stack.
        match self.frame {
            0..=16 => self.eval_in::<16>(args),
            17..=64 => self.eval_in::<64>(args),
            65..=256 => self.eval_in::<256>(args),
            _ => {
                let mut frame = vec![0.0; self.frame];
                self.run(args, &mut frame)
            }
        }
    }

    fn eval_in<const N: usize>(&self, args: &[f64]) -> f64 {
        let mut frame = [0.0; N];
        self.run(args, &mut frame)
    }

    /// The function of a point, for the patterns and shapes that read x, y, z.
    pub fn at(&self, p: DVec3) -> f64 {
        self.eval(&[p.x, p.y, p.z])
    }

    fn run(&self, args: &[f64], frame: &mut [f64]) -> f64 {
        let n = args.len().min(self.params);
        frame[..n].copy_from_slice(&args[..n]);
        frame[n..self.params].fill(0.0);
        self.run_frame(frame)
    }

    /// Runs in `frame`, whose first slots hold the arguments already.
    fn run_frame(&self, frame: &mut [f64]) -> f64 {
        let (slots, stack) = frame.split_at_mut(self.slots);
        let mut sp = 0usize;
        let mut pc = 0usize;
        let code = &self.code[..];
        while pc < code.len() {
            match &code[pc] {
                Op::Const(c) => {
                    stack[sp] = *c;
                    sp += 1;
                }
                Op::Load(i) => {
                    stack[sp] = slots[*i as usize];
                    sp += 1;
                }
                Op::Store(i) => {
                    sp -= 1;
                    slots[*i as usize] = stack[sp];
                }
                Op::Unary(m) => stack[sp - 1] = m.apply(stack[sp - 1]),
                // The four arithmetic operations have their own arms, clear of the generic
                // operation's second dispatch.
                Op::Binary(Math2::Add) => {
                    sp -= 1;
                    stack[sp - 1] += stack[sp];
                }
                Op::Binary(Math2::Mul) => {
                    sp -= 1;
                    stack[sp - 1] *= stack[sp];
                }
                Op::Binary(m) => {
                    sp -= 1;
                    stack[sp - 1] = m.apply(stack[sp - 1], stack[sp]);
                }
                Op::BinaryConst(Math2::Add, c) => stack[sp - 1] += *c,
                Op::BinaryConst(Math2::Sub, c) => stack[sp - 1] -= *c,
                Op::BinaryConst(Math2::Mul, c) => stack[sp - 1] *= *c,
                Op::BinaryConst(m, c) => stack[sp - 1] = m.apply(stack[sp - 1], *c),
                Op::BinarySlot(Math2::Add, i) => stack[sp - 1] += slots[*i as usize],
                Op::BinarySlot(Math2::Sub, i) => stack[sp - 1] -= slots[*i as usize],
                Op::BinarySlot(Math2::Mul, i) => stack[sp - 1] *= slots[*i as usize],
                Op::BinarySlot(m, i) => stack[sp - 1] = m.apply(stack[sp - 1], slots[*i as usize]),
                Op::JumpIfZero(t) => {
                    sp -= 1;
                    if stack[sp] == 0.0 {
                        pc = *t as usize;
                        continue;
                    }
                }
                Op::JumpIfNegative(t) => {
                    sp -= 1;
                    if stack[sp] < 0.0 {
                        pc = *t as usize;
                        continue;
                    }
                }
                Op::Jump(t) => {
                    pc = *t as usize;
                    continue;
                }
                Op::Call(f) => {
                    // The callee's frame starts at its arguments, on this stack.
                    sp -= f.params;
                    stack[sp] = f.run_frame(&mut stack[sp..]);
                    sp += 1;
                }
                Op::Internal(i) => {
                    let n = 3 + i.extra_params();
                    sp -= n;
                    stack[sp] = i.eval(&stack[sp..sp + n]);
                    sp += 1;
                }
                Op::Pattern(p) => {
                    sp -= 3;
                    stack[sp] = p.value(point(&stack[sp..]));
                    sp += 1;
                }
                Op::Pigment(p, c) => {
                    sp -= 3;
                    stack[sp] = channel(p.eval(point(&stack[sp..])), *c);
                    sp += 1;
                }
            }
            pc += 1;
        }
        stack[0]
    }
}

fn point(s: &[f64]) -> DVec3 {
    DVec3::new(s[0], s[1], s[2])
}

/// A channel of a pigment function's colour: single precision, as POV-Ray keeps colours.
pub fn channel(c: super::colour::Rgbft, ch: Channel) -> f64 {
    let v = match ch {
        Channel::Red => c.rgb.x,
        Channel::Green => c.rgb.y,
        Channel::Blue => c.rgb.z,
        Channel::Filter => c.filter,
        Channel::Transmit => c.transmit,
        Channel::Gray => grey(c.rgb),
    };
    v as f32 as f64
}

#[cfg(test)]
mod tests {
    use super::*;

    /// x*x + 2 with a select on y: select(y, -1, x*x + 2).
    fn sample() -> Function {
        let mut a = Assembler::new(3);
        let t = a.local();
        a.push(Op::Load(1));
        a.push(Op::Store(t));
        a.push(Op::Load(t));
        let to_else = a.here();
        a.push(Op::JumpIfNegative(0));
        let d = a.depth();
        a.push(Op::Load(0));
        a.push(Op::Load(0));
        a.push(Op::Binary(Math2::Mul));
        a.push(Op::Const(2.0));
        a.push(Op::Binary(Math2::Add));
        let to_end = a.here();
        a.push(Op::Jump(0));
        a.land(to_else);
        a.set_depth(d);
        a.push(Op::Const(-1.0));
        a.land(to_end);
        a.finish(3)
    }

    #[test]
    fn the_machine_computes_what_the_code_says() {
        let f = sample();
        assert_eq!(f.eval(&[3.0, 1.0, 0.0]), 11.0);
        assert_eq!(f.eval(&[3.0, -1.0, 0.0]), -1.0);
        // A constant after an operand folds into the operation.
        assert!(
            f.code
                .iter()
                .any(|op| matches!(op, Op::BinaryConst(Math2::Add, _)))
        );
    }

    #[test]
    fn calls_run_in_their_own_frame() {
        let inner = Arc::new(sample());
        let mut a = Assembler::new(1);
        a.push(Op::Load(0));
        a.push(Op::Const(1.0));
        a.push(Op::Const(0.0));
        a.push(Op::Call(inner));
        a.push(Op::Const(1.0));
        a.push(Op::Binary(Math2::Add));
        let f = a.finish(1);
        assert_eq!(f.eval(&[2.0]), 7.0);
    }
}
