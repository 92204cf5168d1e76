//! The raw serde layer: a scene file exactly as written, before any check.
//!
//! Every field is an optional `toml::Value` and unknown keys are kept, so that
//! validation can report every problem at once instead of stopping at the
//! first one serde meets.

use std::collections::BTreeMap;

use serde::Deserialize;
use toml::Value;

/// A scene file's top level, as written.
#[derive(Debug, Deserialize)]
pub struct RawScene {
    /// `name`: the scene's name (a string once valid).
    pub name: Option<Value>,
    /// `until`: the horizon (an exact number once valid).
    pub until: Option<Value>,
    /// The `[[segment]]` tables.
    #[serde(default)]
    pub segment: Vec<RawSegment>,
    /// The `[[node]]` tables.
    #[serde(default)]
    pub node: Vec<RawNode>,
    /// Every other key, reported as unknown.
    #[serde(flatten)]
    pub unknown: BTreeMap<String, Value>,
}

/// One `[[segment]]` table, as written (P-000, Segments).
#[derive(Debug, Deserialize)]
pub struct RawSegment {
    /// `name`: unique among the segments.
    pub name: Option<Value>,
    /// `length` `L` (required, > 0).
    pub length: Option<Value>,
    /// `area` `A` (required, > 0).
    pub area: Option<Value>,
    /// `modulus` `E` (default 1, > 0).
    pub modulus: Option<Value>,
    /// `wave_speed` `c` (default 1, > 0).
    pub wave_speed: Option<Value>,
    /// `velocity`: the initial uniform particle velocity (default 0).
    pub velocity: Option<Value>,
    /// `strain`: the initial uniform strain, compression < 0 (default 0).
    pub strain: Option<Value>,
    /// `initial`: a piecewise-constant initial state instead of `velocity`
    /// and `strain`, as `[[segment.initial]]` tables with `from`, `to`,
    /// `velocity` and `strain` (P-015).
    pub initial: Option<Value>,
    /// Every other key, reported as unknown.
    #[serde(flatten)]
    pub unknown: BTreeMap<String, Value>,
}

/// One `[[node]]` table, as written (P-000, Nodes).
#[derive(Debug, Deserialize)]
pub struct RawNode {
    /// `name`: unique among the nodes.
    pub name: Option<Value>,
    /// `kind`: `free`, `fixed`, `weld`, `contact`, `barrier`, `dashpot`,
    /// `absorbing`, `force` or `velocity`.
    pub kind: Option<Value>,
    /// `ends`: the segment ends it joins, `"SEGMENT.left"` or `"SEGMENT.right"`.
    pub ends: Option<Value>,
    /// `gap` of a contact or barrier (default 0, >= 0).
    pub gap: Option<Value>,
    /// `damping` `C` of a dashpot end (required, >= 0, P-014).
    pub damping: Option<Value>,
    /// `history` of a force or velocity end: `[["TIME", "VALUE"], …]`
    /// steps in increasing time (required, P-016).
    pub history: Option<Value>,
    /// Every other key, reported as unknown.
    #[serde(flatten)]
    pub unknown: BTreeMap<String, Value>,
}

/// The keys of the top level (each table's known keys serve the "did you
/// mean" hints).
pub const SCENE_KEYS: &[&str] = &["name", "until", "segment", "node"];
/// The keys of a `[[segment]]` table.
pub const SEGMENT_KEYS: &[&str] = &[
    "name",
    "length",
    "area",
    "modulus",
    "wave_speed",
    "velocity",
    "strain",
    "initial",
];
/// The keys of a `[[segment.initial]]` piece.
pub const PIECE_KEYS: &[&str] = &["from", "to", "velocity", "strain"];
/// The keys of a `[[node]]` table.
pub const NODE_KEYS: &[&str] = &["name", "kind", "ends", "gap", "damping", "history"];
