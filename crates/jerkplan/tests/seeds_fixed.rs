//! Every random test in the workspace meets the same cases on every run
//! (CI's too): each proptest's configuration names a fixed seed
//! (`RngSeed::Fixed`, `JERKPLAN_SEED` to change it), and each hand-built
//! runner starts from a seeded generator (`TestRng::from_seed`). The tube
//! proptest had none, so every CI run drew new paths.

use std::path::{Path, PathBuf};

/// Every `.rs` file under `dir`.
fn rust_files(dir: &Path, out: &mut Vec<PathBuf>) {
    let Ok(entries) = std::fs::read_dir(dir) else {
        return;
    };
    for entry in entries.flatten() {
        let path = entry.path();
        if path.is_dir() {
            if path.file_name().is_some_and(|n| n == "target") {
                continue;
            }
            rust_files(&path, out);
        } else if path.extension().is_some_and(|e| e == "rs") {
            out.push(path);
        }
    }
}

#[test]
fn every_proptest_has_a_fixed_seed() {
    let crates = Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    let mut files = Vec::new();
    rust_files(&crates, &mut files);
    let mut unseeded = Vec::new();
    let mut runners = 0;
    for path in &files {
        let text = std::fs::read_to_string(path).unwrap();
        // This file names the patterns it looks for.
        if path.ends_with("seeds_fixed.rs") {
            continue;
        }
        // A `proptest!` block's configuration, or a runner made from a
        // configuration (`TestRunner::new`, whose generator is seeded by
        // `rng_seed`, random by default).
        let configured =
            text.matches("proptest_config(").count() + text.matches("TestRunner::new(").count();
        let fixed = text.matches("RngSeed::Fixed(").count();
        // A runner from its own generator: seeded when made from a seed.
        let with_rng = text.matches("TestRunner::new_with_rng(").count();
        let seeded_rng = text.matches("TestRng::from_seed(").count();
        runners += configured + with_rng;
        if fixed < configured || seeded_rng < with_rng {
            unseeded.push(format!(
                "{}: {configured} configured runners, {fixed} fixed seeds; {with_rng} runners with their own generator, {seeded_rng} seeded",
                path.display()
            ));
        }
        // `proptest!` without a configuration draws from a random seed.
        let blocks = text.matches("proptest! {").count();
        let configs = text.matches("#![proptest_config(").count();
        if blocks > configs {
            unseeded.push(format!(
                "{}: {blocks} proptest! blocks, {configs} configured",
                path.display()
            ));
        }
    }
    assert!(runners >= 10, "found only {runners} random runners");
    assert!(unseeded.is_empty(), "{unseeded:#?}");
}
