//! The seed's Table 2 configurations and the exact values P-008 established
//! for them (checked once against its independent solver), shared by
//! `tests/seed_paper.rs` and `tests/sweep.rs`.

#![allow(dead_code)]

/// A configuration (l1, l2, l3).
pub type Config = (&'static str, &'static str, &'static str);

/// Table 2's rows: (l1, l2, l3).
pub const CONFIGS: [(&str, &str, &str); 6] = [
    ("0.2", "0.2", "0.6"),
    ("0.2", "0.4", "0.4"),
    ("0.2", "0.6", "0.2"),
    ("0.4", "0.2", "0.4"),
    ("0.4", "0.4", "0.2"),
    ("0.6", "0.2", "0.2"),
];
/// Table 2's columns (0.33 read as 1/3 by the scene files).
pub const LAMBDAS: [&str; 4] = ["2", "3", "0.5", "0.33"];

/// Table 2's exact counts: rows as in the paper; columns lambda = 2, 3,
/// 1/2, 1/3.
pub const TABLE_2_EXACT: [[usize; 4]; 6] = [
    [1, 3, 0, 0],  // paper 1 2 0 0
    [3, 2, 0, 0],  // paper 2 2 0 0
    [2, 5, 0, 0],  // paper 2 3 0 0
    [6, 17, 0, 0], // paper 3 1 0 0
    [4, 5, 1, 0],  // paper 3 2 2 0
    [0, 0, 0, 0],  // paper 0 1 0 0
];

/// Table 2 as printed in the seed paper (P-008), same layout.
pub const TABLE_2_PAPER: [[usize; 4]; 6] = [
    [1, 2, 0, 0],
    [2, 2, 0, 0],
    [2, 3, 0, 0],
    [3, 1, 0, 0],
    [3, 2, 2, 0],
    [0, 1, 0, 0],
];

/// Fig. 6 as read off the seed paper (P-008): (figure, config, lambda,
/// T_I, T_II).
pub const FIG_6_PAPER: [(&str, Config, &str, &str, &str); 6] = [
    ("a", ("0.2", "0.6", "0.2"), "2", "1.2", "6.0"),
    ("b", ("0.2", "0.6", "0.2"), "3", "1.2", "6.0"),
    ("c", ("0.4", "0.2", "0.4"), "3", "3.0", "0.5"),
    ("d", ("0.2", "0.4", "0.4"), "3", "0.5", "2.6"),
    ("e", ("0.2", "0.6", "0.2"), "2", "0.85", "1.41"),
    ("f", ("0.4", "0.4", "0.2"), "0.5", "0.75", "1.5"),
];

/// Fig. 6 (P-008): (config, lambda, T_I = first contact separation,
/// T_II = last separation of either constraint).
pub const FIG_6_EXACT: [(Config, &str, &str, &str); 5] = [
    (("0.2", "0.6", "0.2"), "2", "6/5", "428/145"),
    (("0.2", "0.6", "0.2"), "3", "6/5", "56/13"),
    (("0.4", "0.2", "0.4"), "3", "4/5", "2893213/624995"),
    (("0.2", "0.4", "0.4"), "3", "4/5", "17/4"),
    (("0.4", "0.4", "0.2"), "0.5", "4/5", "8/5"),
];
