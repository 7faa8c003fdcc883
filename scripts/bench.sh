#!/usr/bin/env bash
# Runs every benchmark of the build tree (Release) and the whole-tool benchmarks.
# Usage: scripts/bench.sh BUILD_DIR. Results go to BUILD_DIR/bench/*.json and stdout.
set -euo pipefail
build=${1:-build}
out="$build/bench-results"
mkdir -p "$out"
echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //')"
shopt -s nullglob
for b in "$build"/bench/bench_*; do
  [ -x "$b" ] || continue
  name=$(basename "$b")
  echo "== $name"
  "$b" --benchmark_out="$out/$name.json" --benchmark_out_format=json
done
for s in scripts/bench-*.sh; do
  echo "== $s"
  bash "$s" "$build"
done
