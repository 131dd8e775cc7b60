//! `include/jerkplan.h` is generated from the sources by cbindgen and
//! committed; this test fails when it is out of date (rustls-ffi's
//! `ensure-header-updated`). `JERKPLAN_BLESS_HEADER=1` rewrites it.

use std::path::Path;

#[test]
fn committed_header_is_up_to_date() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR"));
    let config = cbindgen::Config::from_file(dir.join("cbindgen.toml"))
        .unwrap_or_else(|e| panic!("cbindgen.toml: {e}"));
    // `with_src` follows the `mod` declarations from lib.rs without running
    // `cargo metadata` (the CLI does the same for a file argument).
    let bindings = cbindgen::Builder::new()
        .with_config(config)
        .with_src(dir.join("src/lib.rs"))
        .generate()
        .unwrap_or_else(|e| panic!("cbindgen: {e}"));
    let mut generated = Vec::new();
    bindings.write(&mut generated);
    let path = dir.join("include/jerkplan.h");
    if std::env::var_os("JERKPLAN_BLESS_HEADER").is_some_and(|v| v == "1") {
        std::fs::write(&path, &generated).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        return;
    }
    let committed = std::fs::read(&path).unwrap_or_default();
    if committed != generated {
        let tmp = std::env::temp_dir().join("jerkplan.generated.h");
        let _ = std::fs::write(&tmp, &generated);
        panic!(
            "{} is out of date: the sources generate {} (diff them). Regenerate with \
             `JERKPLAN_BLESS_HEADER=1 cargo test -p jerkplan-c --test header` and commit it.",
            path.display(),
            tmp.display()
        );
    }
}
