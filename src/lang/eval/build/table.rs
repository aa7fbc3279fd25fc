//! The keywords a block takes, each with what reading it does: one table per block, which the
//! block's reader dispatches on and its "did you mean" and "takes:" lists come from, so that what
//! a block reads and what its errors say it reads cannot drift apart.

use super::super::expr::type_error;
use super::super::value::Value;
use super::super::{EResult, Evaluator};
use crate::lang::ast::{Element, Keyword};

/// Reads a keyword's arguments into the value the block builds.
pub(super) type Reader<T> = fn(&mut Evaluator<'_>, &Keyword, &mut T) -> EResult<()>;

/// One keyword of a block.
pub(super) struct Entry<T: 'static> {
    pub name: &'static str,
    pub read: Reader<T>,
    /// A POV-Ray feature Prism lacks: read and reported, named in no list of what the block
    /// takes.
    pub reported: bool,
}

impl<T> Entry<T> {
    /// A keyword the block takes (used, or ignored with a warning).
    pub(super) const fn takes(name: &'static str, read: Reader<T>) -> Self {
        Entry {
            name,
            read,
            reported: false,
        }
    }

    /// A keyword read only to report that Prism lacks the feature it belongs to.
    pub(super) const fn reported(name: &'static str, read: Reader<T>) -> Self {
        Entry {
            name,
            read,
            reported: true,
        }
    }
}

/// Every keyword of one block.
pub(super) struct Table<T: 'static> {
    /// The block's keyword, as errors name it.
    pub block: &'static str,
    pub entries: &'static [Entry<T>],
    /// Whether the block also takes `translate`, `rotate`, ... (read by `transform_modifier`).
    pub transforms: bool,
}

impl<T> Table<T> {
    /// The reader of `name`, if the block has it.
    pub(super) fn get(&self, name: &str) -> Option<Reader<T>> {
        self.entries.iter().find(|e| e.name == name).map(|e| e.read)
    }

    /// What the block takes, in the table's order: for suggestions and help.
    pub(super) fn takes(&self) -> Vec<&'static str> {
        let own = self.entries.iter().filter(|e| !e.reported).map(|e| e.name);
        let transforms = self.transforms.then(super::transform::transform_names);
        own.chain(transforms.into_iter().flatten()).collect()
    }
}

/// A value a block may start from: what to call it in errors, and how to take it from a value.
pub(super) type Declared<T> = (&'static str, fn(Value) -> Result<T, Value>);

impl Evaluator<'_> {
    /// Reads a block's elements by its table, to the end of the block: a declared value may come
    /// first (`finish { F ... }`); `other` reads what the table does not (blocks, transforms)
    /// and returns false for what the block does not take.
    pub(super) fn read_by_table<T>(
        &mut self,
        table: &Table<T>,
        value: &mut T,
        declared: Declared<T>,
        mut other: impl FnMut(&mut Self, &Element, &mut T) -> EResult<bool>,
    ) -> EResult<()> {
        let mut first = true;
        while let Some(el) = self.next()? {
            let was_first = std::mem::replace(&mut first, false);
            match &el {
                Element::Expr(e) if self.is_undeclared(e) => {
                    return Err(self.unexpected_in(&el, table));
                }
                Element::Expr(e) if was_first => match (declared.1)(self.eval(e)?) {
                    Ok(v) => *value = v,
                    Err(v) => return Err(type_error(declared.0, &v, e.span())),
                },
                Element::Keyword(k) if let Some(read) = table.get(k.name) => read(self, k, value)?,
                _ => {
                    if !other(self, &el, value)? {
                        return Err(self.unexpected_in(&el, table));
                    }
                }
            }
        }
        Ok(())
    }
}

/// The words of every block table, by block: (word, reported), for the registry's tests.
#[cfg(test)]
pub(super) fn block_words() -> Vec<(&'static str, Vec<(&'static str, bool)>)> {
    fn words<T>(t: &Table<T>) -> (&'static str, Vec<(&'static str, bool)>) {
        (
            t.block,
            t.entries.iter().map(|e| (e.name, e.reported)).collect(),
        )
    }
    vec![
        words(&super::camera::CAMERA),
        words(&super::light::LIGHT),
        words(&super::finish::FINISH),
        words(&super::finish::REFLECTION),
        words(&super::interior::INTERIOR),
        words(&super::global_settings::GLOBAL_SETTINGS),
    ]
}
