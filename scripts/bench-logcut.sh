#!/usr/bin/env bash
# ssl-logcut bars (issue #4), on a synthetic log of >= 1 GB generated here, in a
# temporary directory that is deleted afterwards (never committed):
#   1. time cut of a raw log: throughput >= 0.8 x `cat LOG > /dev/null` (page cache warm)
#   2. time cut of a .log.gz: time <= 1.1 x `zcat LOG > /dev/null`
#   3. peak RSS <= 64 MiB whatever the input size
# Usage: scripts/bench-logcut.sh [BUILD_DIR]   (env: LOGCUT_BENCH_MB=1100, GZIP_LEVEL=6, RUNS=5)
# Needs python3 (timing through wait4) and GNU time (peak RSS), both from scripts/setup.sh.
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

# Timing: the commands of one comparison run in alternation (cat, cut, cat, cut, ...)
# after one warm-up run each, so that a change in the machine's load hits both alike.
# Wall and CPU time (user + sys, from wait4: microseconds, not /usr/bin/time's
# 10 ms steps, which are 7 % of cat's 0.14 s) are recorded per run. (Peak RSS is
# taken with GNU time below: a forked child's ru_maxrss includes python's own pages.)
# Usage: compare ROUNDS LABEL1 CMD1 -- LABEL2 CMD2 [-- ...]; prints one line per
# command on stderr and "LABEL wall_min wall_median cpu_min cpu_median" on stdout.
cat > "$tmp/compare.py" <<'EOF'
import os, statistics, sys, time
def run(cmd):
    t0 = time.perf_counter()
    pid = os.fork()
    if pid == 0:
        null = os.open(os.devnull, os.O_WRONLY)
        os.dup2(null, 1)
        os.dup2(null, 2)
        try:
            os.execvp(cmd[0], cmd)
        finally:
            os._exit(127)
    _, _, ru = os.wait4(pid, 0)
    return time.perf_counter() - t0, ru.ru_utime + ru.ru_stime
rounds, args = int(sys.argv[1]), sys.argv[2:]
groups, cur = [], []
for a in args + ["--"]:
    if a == "--":
        groups.append((cur[0], cur[1:]))
        cur = []
    else:
        cur.append(a)
for _, cmd in groups:
    run(cmd)  # warm-up
res = {label: [] for label, _ in groups}
for _ in range(rounds):
    for label, cmd in groups:
        res[label].append(run(cmd))
for label, _ in groups:
    w = [r[0] for r in res[label]]
    c = [r[1] for r in res[label]]
    sys.stderr.write("%-8s wall min %.3f median %.3f s, CPU min %.3f median %.3f s (%d runs)\n"
                     % (label, min(w), statistics.median(w), min(c), statistics.median(c), len(w)))
    print(label, "%.4f %.4f %.4f %.4f" % (min(w), statistics.median(w), min(c), statistics.median(c)))
EOF
compare() { python3 "$tmp/compare.py" "$@"; }
# Field N (2 wall min, 3 wall median, 4 cpu min, 5 cpu median) of LABEL in compare output.
field() { awk -v l="$1" -v f="$2" '$1 == l { print $f }' <<< "$3"; }
rss_kb() {
  /usr/bin/time -o "$tmp/time.txt" -f '%M' "$@" > /dev/null 2>&1 || true
  tail -1 "$tmp/time.txt"
}
# Ratio a / b with two decimals.
ratio() { awk -v a="$1" -v b="$2" 'BEGIN { printf "%.2f", a / b }'; }

cat "$log" > /dev/null  # page cache warm
echo "cat = cat big.log > /dev/null; cut = ssl-logcut cut big.log --from $from -o out.log;" \
     "zcat = zcat big.log.gz > /dev/null; cutgz = the same cut of big.log.gz; command = cut --command" \
     "DIRECT_FREE_YELLOW --before 1s --until STOP (30% of the log written); indexed = the --from cut after" \
     "ssl-logcut index big.log"
raw=$(compare "$runs" cat cat "$log" -- cut "$tool" cut "$log" --from "$from" -o "$tmp/out.log")
gz=$(compare "$runs" zcat zcat "$log.gz" -- cutgz "$tool" cut "$log.gz" --from "$from" -o "$tmp/outgz.log")
cmdcut=$(compare "$runs" command "$tool" cut "$log" --command DIRECT_FREE_YELLOW --before 1s --until STOP -o "$tmp/cmd.log")
rss_raw=$(rss_kb "$tool" cut "$log" --from "$from" -o "$tmp/out.log")
rss_gz=$(rss_kb "$tool" cut "$log.gz" --from "$from" -o "$tmp/out.log")
rss_cmd=$(rss_kb "$tool" cut "$log" --command DIRECT_FREE_YELLOW --before 60s --until STOP -o "$tmp/cmd.log")
rss_all=$(rss_kb "$tool" cut "$log" -o "$tmp/copy.log.gz" --gzip-level 1)
rss_small=$(rss_kb "$tool" cut "$tmp/small.log" -o "$tmp/copy-small.log.gz" --gzip-level 1)
rss_info=$(rss_kb "$tool" info "$log")
"$tool" index "$log" 2>/dev/null
seek=$(compare "$runs" indexed "$tool" cut "$log" --from "$from" -o "$tmp/seek.log")
# The index's offsets are held in memory (8 bytes per record: 12 MiB for this log).
rss_idx=$(rss_kb "$tool" cut "$log" --from "$from" -o "$tmp/seek.log")
cmp -s "$tmp/seek.log" "$tmp/out.log" && same=yes || same=NO

# Bar 1 is about throughput (bytes per second), and both read the same bytes, so
# cut throughput / cat throughput = cat time / cut time: cat's time on top.
# Bar 2 is about time: cut time / zcat time.
t_cat=$(field cat 3 "$raw"); t_cut=$(field cut 3 "$raw")
c_cat=$(field cat 5 "$raw"); c_cut=$(field cut 5 "$raw")
t_zcat=$(field zcat 3 "$gz"); t_gz=$(field cutgz 3 "$gz")
c_zcat=$(field zcat 5 "$gz"); c_gz=$(field cutgz 5 "$gz")
ratio_raw=$(ratio "$t_cat" "$t_cut"); cpu_raw=$(ratio "$c_cat" "$c_cut")
ratio_gz=$(ratio "$t_gz" "$t_zcat"); cpu_gz=$(ratio "$c_gz" "$c_zcat")
pass() { awk -v v="$1" -v b="$2" -v op="$3" 'BEGIN { ok = op == ">=" ? v >= b : v <= b; print ok ? "PASS" : "FAIL" }'; }
max_rss=$(printf '%s\n' "$rss_raw" "$rss_gz" "$rss_cmd" "$rss_all" "$rss_small" "$rss_info" "$rss_idx" | sort -n | tail -1)
echo "(medians of $runs alternating runs; wall = elapsed, CPU = user + sys)"
echo "bar 1  raw cut throughput / cat throughput = cat time / cut time:" \
     "wall $t_cat s / $t_cut s = $ratio_raw (>= 0.8: $(pass "$ratio_raw" 0.8 '>='));" \
     "CPU $c_cat s / $c_cut s = $cpu_raw (>= 0.8: $(pass "$cpu_raw" 0.8 '>='))"
echo "bar 2  gz cut time / zcat time:" \
     "wall $t_gz s / $t_zcat s = $ratio_gz (<= 1.1: $(pass "$ratio_gz" 1.1 '<='));" \
     "CPU $c_gz s / $c_zcat s = $cpu_gz (<= 1.1: $(pass "$cpu_gz" 1.1 '<='))"
echo "bar 3  peak RSS [KiB]: raw $rss_raw, gz $rss_gz, --before 60s $rss_cmd, full copy to gz $rss_all" \
     "(100 MB input: $rss_small), info $rss_info, indexed cut $rss_idx; max $max_rss (<= 65536: $(pass "$max_rss" 65536 '<='))"
echo "info   indexed --from cut: wall $(field indexed 3 "$seek") s, CPU $(field indexed 5 "$seek") s" \
     "(same bytes as the unindexed cut: $same); --command cut (30% written): wall $(field command 3 "$cmdcut") s," \
     "CPU $(field command 5 "$cmdcut") s"
