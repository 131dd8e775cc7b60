#!/usr/bin/env bash
# Runs every fuzz target of fuzz/ for SECONDS each (default 20), after
# replaying fuzz/regressions/<target>/ (inputs that once failed, since
# fixed). Any crash, panic, failed design §7 check, leak or timeout fails the
# run; libFuzzer then names the input it saved under
# fuzz/artifacts/<target>/. The corpus grows in fuzz/corpus/<target>/ and
# is reused by the next run. Prints executions per target.
#
# Usage: scripts/fuzz.sh [SECONDS [TARGET...]]
# Environment: JERKPLAN_FUZZ_TARGET_DIR (cargo's target directory for the
# fuzz build, which has its own flags and toolchain: default fuzz/target,
# whatever CARGO_TARGET_DIR says), JERKPLAN_FUZZ_ARGS (more libFuzzer
# flags), JERKPLAN_FUZZ_SEED (libFuzzer's -seed: default 1, so that a run
# from the same corpus explores the same inputs in the same order and CI's
# fresh-corpus run can be replayed, and run longer, on any machine; 0 draws
# a new seed per run, for exploring).
set -euo pipefail
cd "$(dirname "$0")/../fuzz"
export CARGO_TARGET_DIR="${JERKPLAN_FUZZ_TARGET_DIR:-$PWD/target}"
seconds="${1:-20}"
shift || true
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(segment path stream modes c_abi)

for t in "${targets[@]}"; do
  cargo +nightly fuzz build "$t"
done
for t in "${targets[@]}"; do
  mkdir -p "corpus/$t"
  seeds=()
  [ -d "regressions/$t" ] && seeds=("regressions/$t")
  log="$(mktemp)"
  # -timeout: one input may take at most 10 s (bounded work, design §7);
  # the modes target 30 s: a through plan under norm limits is bounded but
  # large work (design §12: up to ~0.5 s of CPU natively for its small
  # inputs), which the fuzzer's instrumentation and a loaded machine
  # stretch past 10 s of wall clock (fuzz/regressions/modes).
  # -rss_limit_mb: the planners allocate nothing per input in the core.
  limit=10
  [ "$t" = modes ] && limit=30
  if ! cargo +nightly fuzz run "$t" "corpus/$t" "${seeds[@]}" -- \
    -max_total_time="$seconds" -timeout="$limit" -rss_limit_mb=2048 -print_final_stats=1 \
    -seed="${JERKPLAN_FUZZ_SEED:-1}" \
    ${JERKPLAN_FUZZ_ARGS:-} >"$log" 2>&1; then
    tail -n 60 "$log" >&2
    echo "fuzz target $t FAILED (input saved under fuzz/artifacts/$t/; docs/fuzzing.md)" >&2
    rm -f "$log"
    exit 1
  fi
  runs="$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -n 1)"
  cov="$(grep -o 'cov: [0-9]*' "$log" | tail -n 1)"
  echo "fuzz $t: ${runs:-?} executions in ${seconds} s, ${cov:-cov: ?}, corpus $(ls "corpus/$t" | wc -l) inputs, no failure"
  rm -f "$log"
done
