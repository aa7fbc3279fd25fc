//! POV-Ray's internal functions, `function { internal(N) }`, by the numbers `functions.inc`
//! declares them with: each takes x, y, z and its own parameters.

/// One of POV-Ray's internal functions.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Internal(u16);

/// What an internal function is: its name in `functions.inc`, how many parameters it takes
/// after x, y, z, and how it computes its value from all of them.
struct Entry {
    number: u16,
    name: &'static str,
    extra: usize,
    eval: fn(&[f64]) -> f64,
}

const TABLE: &[Entry] = &[];

fn entry(i: Internal) -> &'static Entry {
    &TABLE[i.0 as usize]
}

impl Internal {
    /// The internal function POV-Ray numbers `n`, if Prism has it.
    pub fn new(n: f64) -> Option<Internal> {
        TABLE
            .iter()
            .position(|e| e.number as f64 == n)
            .map(|i| Internal(i as u16))
    }

    /// Its name in `functions.inc`.
    pub fn name(self) -> &'static str {
        entry(self).name
    }

    /// How many parameters it takes after x, y, z.
    pub fn extra_params(self) -> usize {
        entry(self).extra
    }

    /// Its value for x, y, z and its parameters, in that order.
    pub fn eval(self, args: &[f64]) -> f64 {
        (entry(self).eval)(args)
    }
}
