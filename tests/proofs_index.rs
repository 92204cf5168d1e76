//! The proofs folder stays honest: every test a proof names exists, every
//! proof is indexed and names at least one test, and every proof id cited
//! in `src/` has its file.

use std::collections::BTreeSet;
use std::path::Path;

fn root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

fn proofs() -> Vec<(String, String)> {
    let mut out: Vec<(String, String)> = std::fs::read_dir(root().join("proofs"))
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.file_name().unwrap().to_string_lossy().starts_with("P-"))
        .map(|p| {
            (
                p.file_stem().unwrap().to_string_lossy().into_owned(),
                std::fs::read_to_string(&p).unwrap(),
            )
        })
        .collect();
    out.sort();
    out
}

/// `tests/x.rs::name` or `src/a/b.rs::tests::name` citations in a text.
fn citations(text: &str) -> Vec<(String, String)> {
    let mut out = Vec::new();
    for chunk in text.split('`') {
        let Some((path, rest)) = chunk.split_once(".rs::") else {
            continue;
        };
        if !(path.starts_with("tests/") || path.starts_with("src/")) || path.contains(' ') {
            continue;
        }
        let name = rest.rsplit("::").next().unwrap_or("");
        if name.is_empty()
            || name.contains('*')
            || !name.chars().all(|c| c.is_alphanumeric() || c == '_')
        {
            continue;
        }
        out.push((format!("{path}.rs"), name.to_string()));
    }
    out
}

#[test]
fn every_cited_test_exists() {
    let mut missing = Vec::new();
    let mut count = 0;
    for (id, text) in proofs() {
        for (path, name) in citations(&text) {
            count += 1;
            let source = std::fs::read_to_string(root().join(&path)).unwrap_or_default();
            if !source.contains(&format!("fn {name}(")) {
                missing.push(format!("{id}: {path}::{name}"));
            }
        }
    }
    assert!(count > 20, "the proofs cite only {count} tests");
    assert!(
        missing.is_empty(),
        "cited tests that do not exist:\n{}",
        missing.join("\n")
    );
}

#[test]
fn every_proof_is_indexed_and_names_a_test() {
    let index = std::fs::read_to_string(root().join("proofs/README.md")).unwrap();
    for (id, text) in proofs() {
        assert!(
            index.contains(&format!("({id}.md)")),
            "{id} is not in proofs/README.md"
        );
        assert!(!citations(&text).is_empty(), "{id} names no test");
    }
}

#[test]
fn every_proof_id_cited_in_src_has_its_file() {
    let ids: BTreeSet<String> = proofs()
        .into_iter()
        .map(|(id, _)| id[..5].to_string())
        .collect();
    let mut stack = vec![root().join("src")];
    let mut cited = BTreeSet::new();
    while let Some(dir) = stack.pop() {
        for entry in std::fs::read_dir(dir).unwrap() {
            let p = entry.unwrap().path();
            if p.is_dir() {
                stack.push(p);
            } else if p.extension().is_some_and(|e| e == "rs") {
                let text = std::fs::read_to_string(&p).unwrap();
                for (i, _) in text.match_indices("P-0") {
                    cited.insert(text[i..i + 5].to_string());
                }
            }
        }
    }
    assert!(!cited.is_empty(), "src cites no proof");
    let unknown: Vec<&String> = cited.difference(&ids).collect();
    assert!(
        unknown.is_empty(),
        "src cites proofs that do not exist: {unknown:?}"
    );
}
