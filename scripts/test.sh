#!/usr/bin/env bash
# Installs, builds (warnings as errors) and runs the test labels CI runs: unit, render, e2e,
# physics; then the unit tests again under AddressSanitizer + UndefinedBehaviorSanitizer.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
scripts/build.sh -DOVERTOP_WERROR=ON -DOVERTOP_BUILD_BENCH=OFF
(cd build && ctest -L 'unit|render|e2e|physics' --output-on-failure --timeout 900)

# The solver's unit tests only: a second build of the whole tree would double CI's time.
# Leak checking is off: LeakSanitizer needs ptrace, which sandboxed CI machines may not allow.
cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DOVERTOP_SANITIZE=ON \
      -DOVERTOP_BUILD_BENCH=OFF
cmake --build build-asan -j"$(nproc)" --target overtop_unit_tests
ASAN_OPTIONS=detect_leaks=0 build-asan/tests/overtop_unit_tests
