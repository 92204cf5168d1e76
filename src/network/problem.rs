//! A problem found in a scene or a network, with the item and field it names.

use std::fmt;

/// The item a problem is about.
#[derive(Debug, Clone, PartialEq, Eq, PartialOrd, Ord)]
#[non_exhaustive]
pub enum Item {
    /// The scene's top level (`name`, `until`, unknown keys).
    Scene,
    /// A segment, by name when it has one, else by its 1-based position.
    Segment(String),
    /// A node, by name when it has one, else by its 1-based position.
    Node(String),
    /// A command-line option.
    Option(String),
}

impl Item {
    /// A segment or node named by its `name`, or by position when unnamed.
    pub fn named(kind: fn(String) -> Item, name: Option<&str>, index: usize) -> Item {
        kind(match name {
            Some(n) => shown_name(n),
            None => format!("#{}", index + 1),
        })
    }
}

/// How an item's name is shown: quoted, except the `#N` placeholders that
/// stand for unnamed items.
pub(crate) fn shown_name(name: &str) -> String {
    let placeholder = name
        .strip_prefix('#')
        .is_some_and(|n| !n.is_empty() && n.bytes().all(|b| b.is_ascii_digit()));
    if placeholder {
        name.to_string()
    } else {
        format!("{name:?}")
    }
}

impl fmt::Display for Item {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Item::Scene => write!(f, "scene"),
            Item::Segment(s) => write!(f, "segment {s}"),
            Item::Node(s) => write!(f, "node {s}"),
            Item::Option(s) => write!(f, "option {s}"),
        }
    }
}

/// One problem: `segment "rod2": length must be > 0, got -1/5`.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Problem {
    /// The item it is about.
    pub item: Item,
    /// The offending field (`length`, `ends`, …), if the problem has one.
    pub field: Option<String>,
    /// What is wrong, in words that follow the field: `must be > 0, got -1/5`.
    pub message: String,
}

impl Problem {
    /// A problem of `item` (and `field`, if any).
    pub fn new(item: Item, field: Option<&str>, message: impl Into<String>) -> Self {
        Problem {
            item,
            field: field.map(str::to_string),
            message: message.into(),
        }
    }
}

impl fmt::Display for Problem {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match &self.field {
            Some(field) => write!(f, "{}: {} {}", self.item, field, self.message),
            None => write!(f, "{}: {}", self.item, self.message),
        }
    }
}

/// Every problem of one input, in the order they were found.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("{}", render(.0))]
pub struct Problems(pub Vec<Problem>);

fn render(problems: &[Problem]) -> String {
    let lines: Vec<String> = problems.iter().map(|p| p.to_string()).collect();
    lines.join("\n")
}
