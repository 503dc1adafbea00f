#!/usr/bin/env python3
"""Interleaved benchmark rounds: on a machine whose speed drifts, compare binaries one after the
other, round by round, and keep each one's minimum and median real time.

  scripts/bench_interleaved.py FILTER ROUNDS BENCH_BINARY...
  scripts/bench_interleaved.py '(VerletArtificial/dr0_1e-5m:1000|WavesSolitarySlope)/threads:2' 3 old/overtop_bench build/bench/overtop_bench

The binaries run as `overtop` runs (OMP_WAIT_POLICY=passive GOMP_SPINCOUNT=10000) unless the
environment already sets those.
"""
import collections
import os
import re
import statistics
import subprocess
import sys

UNITS = {"ns": 1e-6, "us": 1e-3, "ms": 1.0, "s": 1e3}


def main():
    if len(sys.argv) < 4:
        sys.exit(__doc__)
    pattern, rounds, binaries = sys.argv[1], int(sys.argv[2]), sys.argv[3:]
    env = dict(os.environ)
    if "OMP_WAIT_POLICY" not in env:
        env["OMP_WAIT_POLICY"] = "passive"
        env.setdefault("GOMP_SPINCOUNT", "10000")
    times = collections.defaultdict(list)
    for _ in range(rounds):
        for binary in binaries:
            out = subprocess.run([binary, "--benchmark_filter=" + pattern, "--benchmark_min_time=0.5"],
                                 capture_output=True, text=True, env=env, check=True).stdout
            for line in out.splitlines():
                if not line.startswith("BM_"):
                    continue
                fields = line.split()
                name = re.sub(r"/min_time.*", "", fields[0])
                times[(name, binary)].append(float(fields[1]) * UNITS[fields[2]])
    for (name, binary), ts in sorted(times.items()):
        print(f"{name:60s} {binary:40s} min {min(ts):9.3f} ms  median {statistics.median(ts):9.3f} ms  ({len(ts)} rounds)")


if __name__ == "__main__":
    main()
