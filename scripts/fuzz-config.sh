#!/usr/bin/env bash
# The full fuzz sweep of the config reader (issue 14, section 4); CI runs a 240-config sample
# (tests/cli/config_fuzz_test.py).
#   1. the mutation sweep: RUNS mutated example configs for each of SEEDS through srlv vehicle, cost,
#      flight and a tiny optimize (exit 0 or 2, the error at the mutated line, no NaN or inf out);
#   2. libFuzzer (when clang++ with libFuzzer is installed): the whole project built in FUZZ_BUILD with
#      -fsanitize=fuzzer-no-link,address,undefined, then fuzz_config for FUZZ_SECONDS, seeded with the
#      examples; crashes are written to FUZZ_BUILD/crashes.
# Usage: scripts/fuzz-config.sh [BUILD_DIR]   (the build with srlv; default build)
# Environment: RUNS (2000), SEEDS ("1 2 3"), FUZZ_SECONDS (600), FUZZ_BUILD (BUILD_DIR/fuzz), CLANGXX (clang++).
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
runs=${RUNS:-2000}
fuzz_build=${FUZZ_BUILD:-$build/fuzz}
clangxx=${CLANGXX:-clang++}
status=0
for seed in ${SEEDS:-1 2 3}; do
  python3 tests/cli/config_fuzz_test.py "$build/bin/srlv" examples "$runs" "$seed" || status=1
done
if command -v "$clangxx" >/dev/null; then
  clangc=${CLANGC:-${clangxx/clang++/clang}}
  flags="-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer -g"
  cmake -S . -B "$fuzz_build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER="$clangxx" -DCMAKE_C_COMPILER="$clangc" \
    -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_C_FLAGS="$flags" >/dev/null
  cmake --build "$fuzz_build" -j"$(nproc)" --target fuzz_config
  corpus="$fuzz_build/corpus"
  mkdir -p "$corpus" "$fuzz_build/crashes"
  cp examples/*.pbtxt tests/data/*.pbtxt "$corpus/"
  "$fuzz_build/bin/fuzz_config" -max_total_time="${FUZZ_SECONDS:-600}" -max_len=65536 -timeout=10 \
    -artifact_prefix="$fuzz_build/crashes/" "$corpus" || status=1
else
  echo "fuzz-config: no $clangxx: libFuzzer skipped (the mutation sweep ran)"
fi
exit $status
