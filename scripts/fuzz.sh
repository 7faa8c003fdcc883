#!/usr/bin/env bash
# Fuzzes every external-input reader (fuzz/targets.cpp).
#   scripts/fuzz.sh BUILD [short|long]      (`make fuzz` runs: scripts/fuzz.sh build long)
# With clang: builds libFuzzer binaries (-fsanitize=fuzzer,address,undefined) in
# BUILD/fuzz-clang and runs each target for FUZZ_SECONDS (long: 300, short: 20),
# starting from small generated seed corpora. Without clang: runs the seeded
# mutation driver from the normal build for the same time.
# Any crash, sanitizer report, hang (> 10 s per input) or allocation over 512 MiB
# fails the run; reproducers land in BUILD/fuzz-artifacts/.
set -euo pipefail

build=${1:-build}
mode=${2:-short}
case "$mode" in
  long) seconds=${FUZZ_SECONDS:-300} ;;
  short) seconds=${FUZZ_SECONDS:-20} ;;
  *) echo "usage: scripts/fuzz.sh BUILD [short|long]" >&2; exit 2 ;;
esac
src=$(cd "$(dirname "$0")/.." && pwd)
build=$(cd "$build" && pwd)
jobs=${JOBS:-$(nproc)}
artifacts="$build/fuzz-artifacts"
mkdir -p "$artifacts"
artifacts=$(cd "$artifacts" && pwd)

# The seed corpora come from the normal build's driver (no data files in git).
if [ ! -x "$build/bin/fuzz_driver" ]; then
  cmake --build "$build" --target fuzz_driver -j "$jobs"
fi
corpus="$build/fuzz-corpus"
"$build/bin/fuzz_driver" --write-seeds "$corpus"
targets=$("$build/bin/fuzz_driver" --list)

failed=0
if command -v clang++ >/dev/null 2>&1; then
  fb="$build/fuzz-clang"
  flags="-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g"
  if [ ! -f "$fb/build.ninja" ]; then
    cmake -S "$src" -B "$fb" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
      -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
      -DCMAKE_C_FLAGS="$flags" -DCMAKE_CXX_FLAGS="$flags" \
      -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" \
      -DSSLKIT_LIBFUZZER=ON -DSSLKIT_FIRMWARE=OFF >/dev/null
  fi
  cmake --build "$fb" --target fuzzers -j "$jobs"
  for t in $targets; do
    echo "fuzz: $t for ${seconds}s (libFuzzer + ASan + UBSan)"
    work="$build/fuzz-work/$t"
    mkdir -p "$work"
    # The working corpus grows; the seeds are only the starting point.
    if ! UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 \
        "$fb/fuzz-bin/fuzz_$t" "$work" "$corpus/$t" \
        -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -malloc_limit_mb=512 \
        -max_len=65536 -artifact_prefix="$artifacts/$t-" -print_final_stats=1 \
        >"$build/fuzz-work/$t.log" 2>&1; then
      echo "fuzz: $t FAILED (see $build/fuzz-work/$t.log, reproducer in $artifacts/)" >&2
      tail -n 30 "$build/fuzz-work/$t.log" >&2
      failed=1
    else
      grep -E "stat::number_of_executed_units|Done [0-9]+ runs" "$build/fuzz-work/$t.log" | tail -n 1 || true
    fi
  done
else
  echo "fuzz: clang++ not found; using the seeded mutation driver for ${seconds}s per target"
  for t in $targets; do
    (cd "$artifacts" && "$build/bin/fuzz_driver" "$t" --seconds "$seconds" --seed "${FUZZ_SEED:-$RANDOM}") || failed=1
  done
fi
exit $failed
