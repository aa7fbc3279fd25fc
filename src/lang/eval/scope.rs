//! `#declare` and `#local`: POV-Ray's stack of symbol tables. The main file has the global table;
//! every include file and every macro call pushes one of its own. Lookup searches from the
//! innermost table outwards along the *call* stack (POV-Ray's scoping is dynamic).
//!
//! - `#local X`: set X in the innermost table (creating it there if absent).
//! - `#declare X`: set the innermost visible X, even a local one; if none is visible, create X
//!   in the global table.
//!
//! A macro parameter passed as a bare identifier shares the caller's slot, so assigning to it
//! writes through, as in POV-Ray.

use std::cell::RefCell;
use std::collections::HashMap;
use std::hash::{BuildHasherDefault, Hasher};
use std::rc::Rc;

use super::value::Value;

pub type Slot = Rc<RefCell<Value>>;

#[derive(Default)]
struct Table {
    vars: HashMap<Rc<str>, Slot, BuildHasherDefault<NameHasher>>,
}

/// FNV-1a over a name's bytes. Every name a scene reads is looked up, most of them short, and
/// std's SipHash took a fifth of a `#while` loop's time; its defence against chosen colliding
/// keys buys nothing here (a scene that wants to be slow can loop to the iteration limit).
#[derive(Clone, Copy)]
struct NameHasher(u64);

impl Default for NameHasher {
    fn default() -> Self {
        NameHasher(0xcbf2_9ce4_8422_2325)
    }
}

impl Hasher for NameHasher {
    fn write(&mut self, bytes: &[u8]) {
        for &b in bytes {
            self.0 = (self.0 ^ b as u64).wrapping_mul(0x0100_0000_01b3);
        }
    }

    fn finish(&self) -> u64 {
        self.0
    }
}

pub struct Scopes {
    tables: Vec<Table>,
}

impl Default for Scopes {
    fn default() -> Self {
        Scopes {
            tables: vec![Table::default()],
        }
    }
}

impl Scopes {
    pub fn depth(&self) -> usize {
        self.tables.len()
    }

    pub fn push(&mut self) {
        self.tables.push(Table::default());
    }

    /// Drops every table above `depth` (never the global one).
    pub fn truncate(&mut self, depth: usize) {
        self.tables.truncate(depth.max(1));
    }

    pub fn slot(&self, name: &str) -> Option<&Slot> {
        self.tables.iter().rev().find_map(|t| t.vars.get(name))
    }

    pub fn get(&self, name: &str) -> Option<Value> {
        self.slot(name).map(|s| s.borrow().clone())
    }

    pub fn is_defined(&self, name: &str) -> bool {
        self.slot(name).is_some()
    }

    pub fn declare(&mut self, name: &Rc<str>, value: Value) {
        if let Some(slot) = self.slot(name) {
            *slot.borrow_mut() = value;
        } else {
            self.tables[0]
                .vars
                .insert(name.clone(), Rc::new(RefCell::new(value)));
        }
    }

    /// `#declare` as seen from the first `depth` tables: a directive started in a macro's
    /// caller whose value a macro wrote (`#declare X = M();`, the `;` in `M`) declares where it
    /// started.
    pub fn declare_at(&mut self, depth: usize, name: &Rc<str>, value: Value) {
        let depth = depth.clamp(1, self.tables.len());
        match self.tables[..depth]
            .iter()
            .rev()
            .find_map(|t| t.vars.get(name))
        {
            Some(slot) => *slot.borrow_mut() = value,
            None => {
                self.tables[0]
                    .vars
                    .insert(name.clone(), Rc::new(RefCell::new(value)));
            }
        }
    }

    /// `#local` into table `depth - 1`, the innermost when the directive started.
    pub fn local_at(&mut self, depth: usize, name: &Rc<str>, value: Value) {
        let depth = depth.clamp(1, self.tables.len());
        let table = &mut self.tables[depth - 1];
        if let Some(slot) = table.vars.get(name) {
            *slot.borrow_mut() = value;
        } else {
            table
                .vars
                .insert(name.clone(), Rc::new(RefCell::new(value)));
        }
    }

    pub fn local(&mut self, name: &Rc<str>, value: Value) {
        let top = self
            .tables
            .last_mut()
            .expect("the global table is never popped");
        if let Some(slot) = top.vars.get(name) {
            *slot.borrow_mut() = value;
        } else {
            top.vars.insert(name.clone(), Rc::new(RefCell::new(value)));
        }
    }

    /// Binds `name` in the innermost table to an existing slot (a by-reference parameter).
    pub fn bind(&mut self, name: &Rc<str>, slot: Slot) {
        let top = self
            .tables
            .last_mut()
            .expect("the global table is never popped");
        top.vars.insert(name.clone(), slot);
    }

    /// `#undef`: removes the innermost visible binding. Returns whether there was one.
    pub fn undef(&mut self, name: &str) -> bool {
        for t in self.tables.iter_mut().rev() {
            if t.vars.remove(name).is_some() {
                return true;
            }
        }
        false
    }

    /// Every visible name, for "did you mean" suggestions.
    pub fn names(&self) -> impl Iterator<Item = &str> {
        self.tables
            .iter()
            .flat_map(|t| t.vars.keys().map(|k| k.as_ref()))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn f(v: &Option<Value>) -> f64 {
        match v {
            Some(Value::Float(x)) => *x,
            other => panic!("{other:?}"),
        }
    }

    #[test]
    fn declare_in_a_macro_changes_a_visible_local_and_creates_globals() {
        let mut s = Scopes::default();
        let a: Rc<str> = "A".into();
        let g: Rc<str> = "G".into();
        s.declare(&a, Value::Float(1.0));
        s.push();
        s.local(&a, Value::Float(2.0));
        s.declare(&a, Value::Float(3.0));
        s.declare(&g, Value::Float(4.0));
        assert_eq!(f(&s.get("A")), 3.0);
        s.truncate(1);
        assert_eq!(f(&s.get("A")), 1.0);
        assert_eq!(f(&s.get("G")), 4.0);
    }

    #[test]
    fn local_in_the_main_file_is_a_declare() {
        let mut s = Scopes::default();
        let a: Rc<str> = "A".into();
        s.local(&a, Value::Float(1.0));
        s.push();
        assert_eq!(f(&s.get("A")), 1.0);
    }

    #[test]
    fn a_bound_slot_writes_through() {
        let mut s = Scopes::default();
        let v: Rc<str> = "V".into();
        let p: Rc<str> = "P".into();
        s.declare(&v, Value::Float(1.0));
        let slot = s.slot("V").unwrap().clone();
        s.push();
        s.bind(&p, slot);
        s.local(&p, Value::Float(12.0));
        s.truncate(1);
        assert_eq!(f(&s.get("V")), 12.0);
    }
}
