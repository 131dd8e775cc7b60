//! Gives the shared library an SONAME on ELF platforms, so that C and C++
//! programs linked against it record `libjerkplan.so` (not the build path)
//! and CMake's imported target can say so (`IMPORTED_SONAME`).

fn main() {
    println!("cargo:rerun-if-changed=build.rs");
    let os = std::env::var("CARGO_CFG_TARGET_OS").unwrap_or_default();
    if matches!(
        os.as_str(),
        "linux" | "android" | "freebsd" | "netbsd" | "openbsd"
    ) {
        println!("cargo:rustc-cdylib-link-arg=-Wl,-soname,libjerkplan.so");
    }
}
