#!/usr/bin/env bash
# `make demo`: the Table 1 experiment (SRC 2017 paper) as one command, then a
# defence model fitted from a simulated log cut with ssl-logcut, then one live
# free kick through the real shell pipeline (scripts/live-kick.sh).
# Usage: scripts/demo.sh BUILD_DIR
# It prints plainly what this build cannot run yet; it never fakes output.
set -euo pipefail

BUILD=${1:-build}
BIN="$BUILD/bin"
OUT="$BUILD/demo"
mkdir -p "$OUT"
say() { printf '\n== %s\n' "$*"; }
missing=()

say "1. Table 1 (and the planner with per-opponent knowledge, planner+initial): free kicks against the five built-in opponent defence models (200 kicks each)"
policies="primitive,planner"
if ! "$BIN/ssl-evaluate" run --fast --kicks 1 --policy planner --opponents builtin:zonal -q --no-progress >/dev/null 2>"$OUT/probe.err"; then
  echo "NOT AVAILABLE YET: the planner policy ($(tail -n1 "$OUT/probe.err" | sed 's/^[^:]*: error: //'))."
  echo "Running the primitive routine only; the planner column of Table 1 is missing."
  policies="primitive"
  missing+=("planner policy in ssl-evaluate run")
fi
# Table 1 runs in --fast mode (truth -> policy -> physics) to stay within the demo's time bar;
# step 1b shows the full chain (the default mode of run) on a few kicks.
mode=(--fast)
# What `ssl-evaluate learn-routines` learned per opponent offline (data/learned/: the routine to
# play from each zone; training seeds 4 and 5, never this run's seed 2017) adds the column of the
# planner with per-opponent knowledge, the paper's Table 4 idea: planner+initial.
initial=()
if [ "$policies" != primitive ]; then
  for f in data/learned/*.json; do [ -e "$f" ] && initial+=(--initial-action "$f"); done
fi
start=$(date +%s.%N)
"$BIN/ssl-evaluate" run "${mode[@]}" --kicks 200 --seed 2017 --policy "$policies" "${initial[@]}" --threads 2 \
  --json "$OUT/report.json" --md "$OUT/report.md" --svg "$OUT/report.svg"
end=$(date +%s.%N)
printf 'wall time: %.1f s on %s cores; report.json, report.md, report.svg in %s\n' \
  "$(awk -v a="$start" -v b="$end" 'BEGIN { print b - a }')" "$(nproc)" "$OUT"

say "1b. The full chain (camera model -> fusion -> policy -> radio codec -> physics), 10 kicks against zonal"
"$BIN/ssl-evaluate" run --kicks 10 --seed 2017 --policy "$policies" --opponents builtin:zonal --threads 2 \
  --no-progress --profile

say "2. A defence model fitted from a log: simulate, cut the free kicks with ssl-logcut, fit"
"$BIN/ssl-evaluate" generate --scenario free-kick --rules 2017 --cameras 4 --seed 7 -o "$OUT/kick.log" >/dev/null
"$BIN/ssl-logcut" info "$OUT/kick.log" | head -n 20
"$BIN/ssl-logcut" cut "$OUT/kick.log" --command DIRECT_FREE,INDIRECT_FREE --until STOP,HALT -o "$OUT/kicks.log"
echo "cut: $(stat -c %s "$OUT/kicks.log") bytes of free-kick windows in $OUT/kicks.log"
if "$BIN/ssl-evaluate" fit "$OUT/kicks.log" --team yellow --name sim-yellow -o "$OUT/sim-yellow.json"; then
  "$BIN/ssl-evaluate" run --fast --kicks 50 --seed 1 --policy primitive --opponents "$OUT/sim-yellow.json" --no-progress
fi

say "3. One live free kick through the shell pipeline (loopback, non-default ports)"
echo "ssl-evaluate serve --free-kick blue  +  ssl-vision-fuse | ssl-plan-freekick --team blue | ssl-radio --out simctl://..."
if ! scripts/live-kick.sh "$BUILD" --seed 1 --timeout 60 --records "$OUT/live-plan.jsonl"; then
  echo "the live free kick did not report an outcome (see the messages above)"
  missing+=("a live free-kick outcome")
fi

if [ "${#missing[@]}" -gt 0 ]; then
  say "Not in this build yet"
  printf ' - %s\n' "${missing[@]}"
fi
