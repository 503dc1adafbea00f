#!/usr/bin/env bash
# Builds the libFuzzer targets (fuzz/, Debian's clang) and runs each for SECONDS (default 25)
# from a seed corpus of the shipped presets, the tests' presets, CSVs and gui scripts.
#   scripts/fuzz.sh            CI's short run (scripts/test.sh stage "fuzz")
#   scripts/fuzz.sh 600        the 10-minute run per target (README: Fuzzing)
# A finding stops its target with the crashing input in build-fuzz/findings/ and a non-zero exit.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-25}
CXX=${CXX:-$(command -v clang++ || command -v clang++-14)} cmake -S fuzz -B build-fuzz -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build-fuzz -j"$(nproc)"

seeds() {  # seeds TARGET: the seed folder of a target, filled from the repository
  local dir=build-fuzz/seeds/$1
  rm -rf "$dir" && mkdir -p "$dir"
  case $1 in
    preset_loader) cp cases/*.json tests/app/data/*.json "$dir"/ ;;
    set_override) printf 'dr0=0.005\nduration=0.2\nsolver.scheme="isph"\n' >"$dir/a"
                  printf 'output.fps=1e400\nfluid.0.box.max=[0.3,0.3]\n' >"$dir/b"
                  printf 'walls=[{"points":[[0,0],[1,0]]}]\nprobes.0.position=[0.1,0.1]\n' >"$dir/c" ;;
    csv_reader) cp cases/data/*.csv "$dir"/; find tests -name '*.csv' -size -200k -exec cp {} "$dir"/ \; ;;
    gui_script) cp scripts/gui_demo.txt "$dir"/ ;;
  esac
  echo "$dir"
}

mkdir -p build-fuzz/findings
status=0
for target in preset_loader set_override csv_reader gui_script; do
  corpus=build-fuzz/corpus/$target
  mkdir -p "$corpus"
  echo "== fuzz_${target}: ${seconds} s"
  # -rss_limit_mb: the loader's own limits (64 MiB CSVs, 5e6 particles) keep far below it.
  if ! build-fuzz/fuzz_${target} "$corpus" "$(seeds "$target")" -max_total_time="$seconds" -timeout=10 \
       -rss_limit_mb=2048 -max_len=65536 -print_final_stats=1 -artifact_prefix=build-fuzz/findings/${target}- \
       2>build-fuzz/${target}.log; then
    echo "fuzz_${target}: FOUND a crash, hang or leak; see build-fuzz/${target}.log and build-fuzz/findings/"
    tail -40 build-fuzz/${target}.log
    status=1
  else
    grep -E "^stat::number_of_executed_units|^stat::peak_rss_mb" build-fuzz/${target}.log | tr '\n' ' '
    echo
  fi
done
exit $status
