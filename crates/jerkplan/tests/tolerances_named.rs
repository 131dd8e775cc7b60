//! `tolerance.rs` promises that every slack in the crate is named there.
//! This keeps the promise: outside it, no code (comments and unit-test
//! modules aside) writes a small literal such as `1e-12` or uses
//! `f64::EPSILON` directly.

use std::path::Path;

/// Files whose small literals are not slacks: `shape.rs` holds measured
/// constants of the sine quintic (its overshoots), pinned by the unit test
/// `sine_overshoot_constants`.
const NOT_SLACKS: [&str; 2] = ["tolerance.rs", "shape.rs"];

/// Whether `code` (one line, comments removed) holds a literal with a
/// negative exponent (`1e-9`, `4.5E-3`) or `EPSILON`.
fn has_slack(code: &str) -> bool {
    let b = code.as_bytes();
    let exponent = (1..b.len().saturating_sub(2)).any(|i| {
        (b[i] == b'e' || b[i] == b'E')
            && b[i - 1].is_ascii_digit()
            && b[i + 1] == b'-'
            && b[i + 2].is_ascii_digit()
    });
    exponent || code.contains("EPSILON")
}

#[test]
fn every_slack_is_named_in_tolerance_rs() {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let mut found = Vec::new();
    let mut files = 0;
    // Modules may be folders (`stream/`, `path/`): every file below `src`.
    let mut dirs = vec![src.clone()];
    let mut paths = Vec::new();
    while let Some(dir) = dirs.pop() {
        for entry in std::fs::read_dir(&dir).unwrap() {
            let path = entry.unwrap().path();
            if path.is_dir() {
                dirs.push(path);
            } else {
                paths.push(path);
            }
        }
    }
    for path in paths {
        let name = path
            .strip_prefix(&src)
            .unwrap()
            .to_string_lossy()
            .into_owned();
        if !name.ends_with(".rs") || NOT_SLACKS.contains(&name.as_str()) {
            continue;
        }
        files += 1;
        let text = std::fs::read_to_string(&path).unwrap();
        for (n, line) in text.lines().enumerate() {
            // Unit tests come last in every file and may use literals; a
            // unit-test file (`stream/clock_tests.rs`) says so on its
            // first attribute, `#![cfg(test)]`.
            if line.trim_start().starts_with("#[cfg(test)]")
                || line.trim_start().starts_with("#![cfg(test)]")
            {
                break;
            }
            let code = line.split("//").next().unwrap_or("");
            if has_slack(code) {
                found.push(format!("{name}:{}: {}", n + 1, line.trim()));
            }
        }
    }
    assert!(files >= 10, "read {files} files from {}", src.display());
    assert!(
        found.is_empty(),
        "slacks not named in tolerance.rs:\n{}",
        found.join("\n")
    );
    // The scanner itself finds what it must.
    assert!(has_slack("x <= 1e-12 * y") && has_slack("4.0 * f64::EPSILON"));
    assert!(!has_slack("let e = 1.0; x - e") && !has_slack("1e3"));
}
