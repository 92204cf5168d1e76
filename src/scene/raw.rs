//! The raw serde layer: a scene file exactly as written, before any check.
//!
//! Every field is an optional `toml::Value` and unknown keys are kept, so that
//! validation can report every problem at once instead of stopping at the
//! first one serde meets.

use std::collections::BTreeMap;

use serde::Deserialize;
use toml::Value;

#[derive(Debug, Deserialize)]
pub struct RawScene {
    pub name: Option<Value>,
    pub until: Option<Value>,
    #[serde(default)]
    pub segment: Vec<RawSegment>,
    #[serde(default)]
    pub node: Vec<RawNode>,
    #[serde(flatten)]
    pub unknown: BTreeMap<String, Value>,
}

#[derive(Debug, Deserialize)]
pub struct RawSegment {
    pub name: Option<Value>,
    pub length: Option<Value>,
    pub area: Option<Value>,
    pub modulus: Option<Value>,
    pub wave_speed: Option<Value>,
    pub velocity: Option<Value>,
    pub strain: Option<Value>,
    #[serde(flatten)]
    pub unknown: BTreeMap<String, Value>,
}

#[derive(Debug, Deserialize)]
pub struct RawNode {
    pub name: Option<Value>,
    pub kind: Option<Value>,
    pub ends: Option<Value>,
    pub gap: Option<Value>,
    #[serde(flatten)]
    pub unknown: BTreeMap<String, Value>,
}

/// The keys each table knows, for "did you mean" hints.
pub const SCENE_KEYS: &[&str] = &["name", "until", "segment", "node"];
pub const SEGMENT_KEYS: &[&str] = &[
    "name",
    "length",
    "area",
    "modulus",
    "wave_speed",
    "velocity",
    "strain",
];
pub const NODE_KEYS: &[&str] = &["name", "kind", "ends", "gap"];
