#!/usr/bin/env bash
# Installs, builds (warnings as errors) and runs the test labels CI runs: unit, render, e2e,
# physics; then the unit tests again under AddressSanitizer + UndefinedBehaviorSanitizer, and a
# short libFuzzer run of the input parsers.
# Every test stage runs even when an earlier one failed; the script says which failed and
# exits non-zero at the end. Install and build failures stop it at once (nothing to test).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
scripts/build.sh -DOVERTOP_WERROR=ON -DOVERTOP_BUILD_BENCH=OFF

failed=()
stage() {  # stage NAME COMMAND...: run it, remember a failure, go on
  local name=$1
  shift
  echo "== test stage: ${name}"
  if "$@"; then echo "== ${name}: passed"; else echo "== ${name}: FAILED (exit $?)"; failed+=("${name}"); fi
}

stage ctest bash -c "cd build && ctest -L 'unit|render|e2e|physics' --output-on-failure --timeout 900"

# The solver's unit tests only: a second build of the whole tree would double CI's time.
# Leak checking is off: LeakSanitizer needs ptrace, which sandboxed CI machines may not allow.
sanitizer_unit_tests() {
  cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DOVERTOP_SANITIZE=ON \
        -DOVERTOP_BUILD_BENCH=OFF &&
  cmake --build build-asan -j"$(nproc)" --target overtop_unit_tests &&
  ASAN_OPTIONS=detect_leaks=0 build-asan/tests/overtop_unit_tests
}
stage sanitizers sanitizer_unit_tests

# libFuzzer on the preset loader + checker, --set, the CSV reader and the gui script parser
# (fuzz/, clang): 25 s per target here, about 3 min with clang's build of the sources they
# reach (4 min on 2 shared cores), against the issue's 60 s per target, to keep CI's added time
# within 3 min; the 10-minute run per target is `scripts/fuzz.sh 600` (README: Fuzzing).
# Leak checking off for the reason given above; the 10-minute run keeps it.
stage fuzz env ASAN_OPTIONS=detect_leaks=0 scripts/fuzz.sh 25

if ((${#failed[@]})); then
  echo "test stages failed: ${failed[*]}"
  exit 1
fi
echo "all test stages passed"
