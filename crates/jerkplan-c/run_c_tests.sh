#!/usr/bin/env bash
# Builds libjerkplan (release) through its CMake project, installs it into a
# scratch prefix, and runs against that install:
#   1. tests/c/test_errors.c, test_motion.c, test_through.c, test_tube.c and test_tube_stream.c via CMake find_package, static and shared
#      (and, under memcheck, tests/c/memcheck_canary.c: it must fail);
#   2. the same test via pkg-config and plain cc (the .pc file);
#   3. examples/c/01_segment.cpp and 02_path.cpp via CMake find_package (the README's two
#      lines), run, and its CSV checked;
#   4. examples/c/03_stream.cpp (same build), run with two lead times,
#      its CSV, summary and exit status checked;
#   5. examples/c/06_through.cpp (same build): its CSV (the norm limits at
#      every row) and the streamed summary checked.
# All C and C++ is compiled with -Wall -Wextra -Wpedantic -Werror. Exits
# non-zero on any failure.
#
# Environment: CARGO_TARGET_DIR (cargo's target directory; default: the
# workspace's target/), JERKPLAN_C_BUILD (scratch directory; default:
# $CARGO_TARGET_DIR/jerkplan-c-cmake), JERKPLAN_MEMCHECK=1 (run every C and
# C++ program under valgrind memcheck; any memory error or definite or
# indirect leak fails the run).
set -euo pipefail
crate="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$crate/../.." && pwd)"
export CARGO_TARGET_DIR="${CARGO_TARGET_DIR:-$root/target}"
build="${JERKPLAN_C_BUILD:-$CARGO_TARGET_DIR/jerkplan-c-cmake}"
prefix="$build/prefix"
rm -rf "$build/lib" "$build/tests" "$build/example" "$prefix"
mkdir -p "$build"

# Every program this script runs goes through `run`. Under memcheck, no
# suppression file: the library and its Rust std free everything they
# allocate (valgrind reports "All heap blocks were freed" for every
# program), so any report is a real one. Valgrind writes to its own log
# (some programs' stderr is checked below), shown when it finds something;
# its exit code 99 tells a memcheck finding from a test's own failure.
memcheck=()
if [ "${JERKPLAN_MEMCHECK:-0}" = 1 ]; then
  command -v valgrind >/dev/null || {
    echo "JERKPLAN_MEMCHECK=1 but valgrind is not installed" >&2
    exit 1
  }
  # One suppression, explained in the file: an optimiser artefact in
  # Stream::next at opt-level 3 (0 errors at opt-level 0).
  memcheck=(valgrind --error-exitcode=99 --leak-check=full
    --errors-for-leak-kinds=definite,indirect --show-leak-kinds=definite,indirect
    --suppressions="$crate/tests/c/memcheck.supp")
  echo "== every program below runs under: ${memcheck[*]}"
fi
run() {
  if [ ${#memcheck[@]} -eq 0 ]; then
    "$@"
    return
  fi
  local log="$build/memcheck-$(basename "$1")-$#.log" rc=0
  "${memcheck[@]}" --log-file="$log" "$@" || rc=$?
  if [ "$rc" -ne 0 ]; then
    [ "$rc" -eq 99 ] && echo "memcheck: errors in $*" >&2
    cat "$log" >&2
    return "$rc"
  fi
  # To the script's own stdout (fd 3): the program's may be a checked file.
  grep -h "ERROR SUMMARY" "$log" | sed "s|^==[0-9]*== |memcheck $(basename "$1"): |" >&3
}
exec 3>&1

echo "== libjerkplan: cargo build --release via CMake, install to $prefix"
cmake -S "$crate" -B "$build/lib" -DCMAKE_BUILD_TYPE=Release \
  -DJERKPLAN_CARGO_TARGET_DIR="$CARGO_TARGET_DIR" >/dev/null
cmake --build "$build/lib"
cmake --install "$build/lib" --prefix "$prefix" >/dev/null

echo "== C test (CMake find_package; static and shared)"
cmake -S "$crate/tests/c" -B "$build/tests" -DCMAKE_PREFIX_PATH="$prefix" >/dev/null
cmake --build "$build/tests"
(cd "$build/tests" && ctest --output-on-failure)
if [ ${#memcheck[@]} -gt 0 ]; then
  run "$build/tests/test_errors_static"
  run "$build/tests/test_errors_shared"
  run "$build/tests/test_motion_static"
  run "$build/tests/test_motion_shared"
  run "$build/tests/test_through_static"
  run "$build/tests/test_through_shared"
  run "$build/tests/test_tube_static"
  run "$build/tests/test_tube_shared"
  run "$build/tests/test_tube_stream_static"
  run "$build/tests/test_tube_stream_shared"
  # The negative control: memcheck must find both of its defects.
  "$build/tests/memcheck_canary" >/dev/null
  canary="$build/memcheck-canary.log" rc=0
  "${memcheck[@]}" --log-file="$canary" "$build/tests/memcheck_canary" >/dev/null || rc=$?
  if [ "$rc" -ne 99 ] || ! grep -q "definitely lost" "$canary" ||
    ! grep -q "uninitialised value" "$canary"; then
    echo "memcheck missed the canary's leak or uninitialised read (exit $rc):" >&2
    cat "$canary" >&2
    exit 1
  fi
  echo "memcheck canary: the deliberate leak and uninitialised read are found (exit 99)"
fi

echo "== C test (pkg-config, plain cc)"
pc_dir="$(dirname "$(find "$prefix" -name jerkplan.pc | head -n 1)")"
cc -std=c11 -Wall -Wextra -Wpedantic -Werror "$crate/tests/c/test_errors.c" \
  $(PKG_CONFIG_PATH="$pc_dir" pkg-config --cflags jerkplan) \
  $(PKG_CONFIG_PATH="$pc_dir" pkg-config --libs --static jerkplan) -lm \
  -Wl,-rpath,"$(PKG_CONFIG_PATH="$pc_dir" pkg-config --variable=libdir jerkplan)" \
  -o "$build/test_errors_pkgconfig"
run "$build/test_errors_pkgconfig"

echo "== C++ examples 01_segment, 02_path (CMake find_package, jerkplan::jerkplan)"
cmake -S "$root/examples/c" -B "$build/example" -DCMAKE_PREFIX_PATH="$prefix" >/dev/null
cmake --build "$build/example"
run "$build/example/01_segment" >"$build/01_segment.txt"
grep -q "^control points (8):$" "$build/01_segment.txt"
run "$build/example/02_path" >"$build/02_path.csv" 2>"$build/02_path.log"
# Header, one row per millisecond, the final instant last at (100, 10).
rows="$(wc -l <"$build/02_path.csv")"
head -n 1 "$build/02_path.csv" | grep -qx 't,x,y,vx,vy,ax,ay,jx,jy'
tail -n 1 "$build/02_path.csv" | awk -F, '{ exit !($2 == 100 && $3 == 10 && $4 == 0 && $5 == 0) }'
duration="$(sed -n 's/^duration \([0-9.]*\) s.*/\1/p' "$build/02_path.log")"
awk -v r="$rows" -v d="$duration" 'BEGIN { n = int(d * 1000); if (n < d * 1000) n++; exit !(r == n + 2) }'
echo "02_path: $((rows - 1)) set-points over ${duration} s, ends at rest at (100, 10)"

echo "== C++ example 03_stream (same build): way points pushed 50 ms before the end, then 1 s"
# The example itself fails (exit 1) on a limit broken by more than 1e-9
# relative or an end away from rest at (100, 10); here also the CSV and the
# outcomes: 50 ms is inside every last deceleration (the arm stops at each
# way point), 1 s lets two corners blend.
run "$build/example/03_stream" >"$build/03_stream.csv" 2>"$build/03_stream.log"
cat "$build/03_stream.log"
head -n 1 "$build/03_stream.csv" | grep -qx 't,p0,p1,v0,v1,a0,a1,j0,j1'
tail -n 1 "$build/03_stream.csv" | awk -F, '{ exit !($2 == 100 && $3 == 10 && $4 == 0 && $5 == 0) }'
rows="$(wc -l <"$build/03_stream.csv")"
grep -q "^03_stream: lead 0.05 s, $((rows - 1)) set-points; pushes: 1 from rest, 0 blended, 3 stop (decelerating), 0 stop (cannot reach blend), 0 stop (as planned);.* at rest$" \
  "$build/03_stream.log"
run "$build/example/03_stream" 1 >/dev/null 2>"$build/03_stream_1s.log"
cat "$build/03_stream_1s.log"
grep -q "pushes: 1 from rest, 3 blended, .* at rest$" "$build/03_stream_1s.log"

echo "== C++ example 06_through (same build): the §5.2 way points passed exactly, then streamed"
run "$build/example/06_through" >"$build/06_through.csv" 2>"$build/06_through.log"
cat "$build/06_through.log"
head -n 1 "$build/06_through.csv" | grep -qx 't,x,y,vx,vy,ax,ay,jx,jy'
tail -n 1 "$build/06_through.csv" | awk -F, '{ exit !($2 == 100 && $3 == 10 && $4 == 0 && $5 == 0) }'
# Under the norm limits at every row (printed to 9 digits: 1e-8 relative).
awk -F, 'NR > 1 { if (sqrt($4 * $4 + $5 * $5) > 259 * (1 + 1e-8) ||
  sqrt($6 * $6 + $7 * $7) > 890 * (1 + 1e-8) || sqrt($8 * $8 + $9 * $9) > 8900 * (1 + 1e-8)) bad = 1 }
  END { exit bad }' "$build/06_through.csv"
grep -q "^streamed: [1-4] of 4 pushes pass the previous way point, at rest at (100, 10) at " \
  "$build/06_through.log"
echo "C ABI tests passed"
