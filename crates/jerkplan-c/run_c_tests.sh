#!/usr/bin/env bash
# Builds libjerkplan (release) through its CMake project, installs it into a
# scratch prefix, and runs against that install:
#   1. tests/c/test_errors.c via CMake find_package, static and shared;
#   2. the same test via pkg-config and plain cc (the .pc file);
#   3. examples/c/01_path.cpp via CMake find_package (the README's two
#      lines), run, and its CSV checked.
# All C and C++ is compiled with -Wall -Wextra -Wpedantic -Werror. Exits
# non-zero on any failure.
#
# Environment: CARGO_TARGET_DIR (cargo's target directory; default: the
# workspace's target/), JERKPLAN_C_BUILD (scratch directory; default:
# $CARGO_TARGET_DIR/jerkplan-c-cmake).
set -euo pipefail
crate="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$crate/../.." && pwd)"
export CARGO_TARGET_DIR="${CARGO_TARGET_DIR:-$root/target}"
build="${JERKPLAN_C_BUILD:-$CARGO_TARGET_DIR/jerkplan-c-cmake}"
prefix="$build/prefix"
rm -rf "$build/lib" "$build/tests" "$build/example" "$prefix"
mkdir -p "$build"

echo "== libjerkplan: cargo build --release via CMake, install to $prefix"
cmake -S "$crate" -B "$build/lib" -DCMAKE_BUILD_TYPE=Release \
  -DJERKPLAN_CARGO_TARGET_DIR="$CARGO_TARGET_DIR" >/dev/null
cmake --build "$build/lib"
cmake --install "$build/lib" --prefix "$prefix" >/dev/null

echo "== C test (CMake find_package; static and shared)"
cmake -S "$crate/tests/c" -B "$build/tests" -DCMAKE_PREFIX_PATH="$prefix" >/dev/null
cmake --build "$build/tests"
(cd "$build/tests" && ctest --output-on-failure)

echo "== C test (pkg-config, plain cc)"
pc_dir="$(dirname "$(find "$prefix" -name jerkplan.pc | head -n 1)")"
cc -std=c11 -Wall -Wextra -Wpedantic -Werror "$crate/tests/c/test_errors.c" \
  $(PKG_CONFIG_PATH="$pc_dir" pkg-config --cflags jerkplan) \
  $(PKG_CONFIG_PATH="$pc_dir" pkg-config --libs --static jerkplan) -lm \
  -Wl,-rpath,"$(PKG_CONFIG_PATH="$pc_dir" pkg-config --variable=libdir jerkplan)" \
  -o "$build/test_errors_pkgconfig"
"$build/test_errors_pkgconfig"

echo "== C++ example 01_path (CMake find_package, jerkplan::jerkplan)"
cmake -S "$root/examples/c" -B "$build/example" -DCMAKE_PREFIX_PATH="$prefix" >/dev/null
cmake --build "$build/example"
"$build/example/01_path" >"$build/01_path.csv" 2>"$build/01_path.log"
# Header, one row per millisecond, the final instant last at (100, 10).
rows="$(wc -l <"$build/01_path.csv")"
head -n 1 "$build/01_path.csv" | grep -qx 't,x,y,vx,vy,ax,ay,jx,jy'
tail -n 1 "$build/01_path.csv" | awk -F, '{ exit !($2 == 100 && $3 == 10 && $4 == 0 && $5 == 0) }'
duration="$(sed -n 's/^duration \([0-9.]*\) s.*/\1/p' "$build/01_path.log")"
awk -v r="$rows" -v d="$duration" 'BEGIN { n = int(d * 1000); if (n < d * 1000) n++; exit !(r == n + 2) }'
echo "01_path: $((rows - 1)) set-points over ${duration} s, ends at rest at (100, 10)"
echo "C ABI tests passed"
