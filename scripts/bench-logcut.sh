#!/usr/bin/env bash
# ssl-logcut bars (issue #4), on a synthetic log of >= 1 GB generated here, in a
# temporary directory that is deleted afterwards (never committed):
#   1. time cut of a raw log: throughput >= 0.8 x `cat LOG > /dev/null` (page cache warm)
#   2. time cut of a .log.gz: time <= 1.1 x `zcat LOG > /dev/null`
#   3. peak RSS <= 64 MiB whatever the input size
# Usage: scripts/bench-logcut.sh [BUILD_DIR]   (env: LOGCUT_BENCH_MB=1100, GZIP_LEVEL=6, RUNS=5)
set -euo pipefail
build=$(cd "${1:-build}" && pwd)
tool="$build/bin/ssl-logcut"
gen="$build/bench/logcut_gen"
mb=${LOGCUT_BENCH_MB:-1100}
level=${GZIP_LEVEL:-6}
runs=${RUNS:-5}
for b in "$tool" "$gen"; do
  [ -x "$b" ] || { echo "bench-logcut: missing $b (build the ssl-logcut and logcut_gen targets)" >&2; exit 1; }
done

tmp=$(mktemp -d "${TMPDIR:-/tmp}/logcut-bench.XXXXXX")
trap 'rm -rf "$tmp"' EXIT
# raw + gzip + outputs: about 2.5 x the log size.
need_kb=$((mb * 1024 * 5 / 2))
free_kb=$(df -Pk "$tmp" | awk 'NR == 2 { print $4 }')
if [ "$free_kb" -lt "$need_kb" ]; then
  echo "bench-logcut: need $((need_kb / 1024)) MiB free in $tmp, have $((free_kb / 1024)) MiB" >&2
  exit 1
fi

echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //'), load $(cut -d' ' -f1-3 /proc/loadavg)"
log="$tmp/big.log"
"$gen" "$log" "$mb"
"$gen" "$tmp/small.log" 100 2>/dev/null
gzip -"$level" -c "$log" > "$log.gz"
dur=$("$tool" info "$log" --json | sed -n 's/.*"duration_s": \([0-9.]*\).*/\1/p')
from="+$(awk -v d="$dur" 'BEGIN { printf "%d", d - 20 }')s"   # the last 20 s: every byte is read
echo "log: $(stat -c %s "$log") bytes raw, $(stat -c %s "$log.gz") bytes gzip -$level, ${dur} s of play; cut --from $from"

# Wall time [s] of a command over $runs runs (after one warm-up run): prints the
# minimum on stdout, and min/mean wall plus min CPU (user + sys) on stderr. On a
# shared machine the CPU time is the steadier figure; both are reported.
time_it() {
  local label=$1; shift
  "$@" > /dev/null 2>&1 || true
  local rows=()
  for _ in $(seq "$runs"); do
    /usr/bin/time -o "$tmp/time.txt" -f '%e %U %S' "$@" > /dev/null 2>&1 || true
    rows+=("$(tail -1 "$tmp/time.txt")")
  done
  printf '%s\n' "${rows[@]}" | awk -v l="$label" '
    { w = $1; c = $2 + $3; sum += w; if (NR == 1 || w < mw) mw = w; if (NR == 1 || c < mc) mc = c }
    END { printf "%-36s wall min %.3f s mean %.3f s, cpu min %.3f s (%d runs)\n", l, mw, sum / NR, mc, NR }' >&2
  printf '%s\n' "${rows[@]}" | awk '{ if (NR == 1 || $1 < m) m = $1 } END { printf "%.3f\n", m }'
}
# Minimum CPU time (user + sys) [s] over $runs runs.
cpu_it() {
  local rows=()
  for _ in $(seq "$runs"); do
    /usr/bin/time -o "$tmp/time.txt" -f '%U %S' "$@" > /dev/null 2>&1 || true
    rows+=("$(tail -1 "$tmp/time.txt")")
  done
  printf '%s\n' "${rows[@]}" | awk '{ c = $1 + $2; if (NR == 1 || c < m) m = c } END { printf "%.3f\n", m }'
}
rss_kb() {
  /usr/bin/time -o "$tmp/time.txt" -f '%M' "$@" > /dev/null 2>&1 || true
  tail -1 "$tmp/time.txt"
}

cat "$log" > /dev/null  # page cache warm
t_cat=$(time_it "cat big.log > /dev/null" cat "$log")
t_cut=$(time_it "ssl-logcut cut big.log --from" "$tool" cut "$log" --from "$from" -o "$tmp/out.log")
t_cmd=$(time_it "ssl-logcut cut --command (30% out)" "$tool" cut "$log" --command DIRECT_FREE_YELLOW --before 1s --until STOP -o "$tmp/cmd.log")
t_zcat=$(time_it "zcat big.log.gz > /dev/null" zcat "$log.gz")
t_gz=$(time_it "ssl-logcut cut big.log.gz --from" "$tool" cut "$log.gz" --from "$from" -o "$tmp/outgz.log")
rss_raw=$(rss_kb "$tool" cut "$log" --from "$from" -o "$tmp/out.log")
rss_gz=$(rss_kb "$tool" cut "$log.gz" --from "$from" -o "$tmp/out.log")
rss_cmd=$(rss_kb "$tool" cut "$log" --command DIRECT_FREE_YELLOW --before 60s --until STOP -o "$tmp/cmd.log")
rss_all=$(rss_kb "$tool" cut "$log" -o "$tmp/copy.log.gz" --gzip-level 1)
rss_small=$(rss_kb "$tool" cut "$tmp/small.log" -o "$tmp/copy-small.log.gz" --gzip-level 1)
rss_info=$(rss_kb "$tool" info "$log")
"$tool" index "$log" 2>/dev/null
t_seek=$(time_it "ssl-logcut cut --from (indexed)" "$tool" cut "$log" --from "$from" -o "$tmp/seek.log")
cmp -s "$tmp/seek.log" "$tmp/out.log" && same=yes || same=NO

c_cat=$(cpu_it cat "$log")
c_cut=$(cpu_it "$tool" cut "$log" --from "$from" -o "$tmp/out.log")
c_zcat=$(cpu_it zcat "$log.gz")
c_gz=$(cpu_it "$tool" cut "$log.gz" --from "$from" -o "$tmp/outgz.log")
cpu_raw=$(awk -v c="$c_cat" -v x="$c_cut" 'BEGIN { printf "%.2f", c / x }')
cpu_gz=$(awk -v z="$c_zcat" -v x="$c_gz" 'BEGIN { printf "%.2f", x / z }')
ratio_raw=$(awk -v c="$t_cat" -v x="$t_cut" 'BEGIN { printf "%.2f", c / x }')
ratio_gz=$(awk -v z="$t_zcat" -v x="$t_gz" 'BEGIN { printf "%.2f", x / z }')
pass() { awk -v v="$1" -v b="$2" -v op="$3" 'BEGIN { ok = op == ">=" ? v >= b : v <= b; print ok ? "PASS" : "FAIL" }'; }
max_rss=$(printf '%s\n' "$rss_raw" "$rss_gz" "$rss_cmd" "$rss_all" "$rss_small" "$rss_info" | sort -n | tail -1)
echo "bar 1  raw cut throughput / cat throughput = $ratio_raw wall (>= 0.8: $(pass "$ratio_raw" 0.8 '>=')); by CPU time $cpu_raw ($c_cat s / $c_cut s: $(pass "$cpu_raw" 0.8 '>='))"
echo "bar 2  gz cut time / zcat time            = $ratio_gz wall (<= 1.1: $(pass "$ratio_gz" 1.1 '<=')); by CPU time $cpu_gz ($c_gz s / $c_zcat s: $(pass "$cpu_gz" 1.1 '<='))"
echo "bar 3  peak RSS [KiB]: raw $rss_raw, gz $rss_gz, --before 60s $rss_cmd, full copy to gz $rss_all" \
     "(100 MB input: $rss_small), info $rss_info; max $max_rss (<= 65536: $(pass "$max_rss" 65536 '<='))"
echo "info   indexed --from cut: $t_seek s (same bytes as the unindexed cut: $same); --command cut $t_cmd s"
