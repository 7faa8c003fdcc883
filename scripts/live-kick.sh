#!/usr/bin/env bash
# One live free kick through the real shell pipeline on loopback:
#   ssl-evaluate serve --free-kick blue   (vision, referee out; RobotControl in)
#   ssl-vision-fuse | ssl-plan-freekick --team blue | ssl-radio --out simctl://...
# Prints serve's outcome line; exits non-zero if none came back in time.
# Usage: scripts/live-kick.sh BUILD_DIR [--seed S] [--ball X,Y] [--timeout SEC] [--records FILE]
# Ports: non-default loopback ports from a base (LIVE_KICK_PORT_BASE, default 41000 + PID % 500 * 10),
# so it runs next to a real grSim / game controller. Multicast stays on 127.0.0.1 (TTL 0).
set -u
usage() { echo "usage: $0 BUILD_DIR [--seed S] [--ball X,Y] [--timeout SEC] [--records FILE]" >&2; exit 2; }
[ $# -ge 1 ] || usage
build=$1; shift
seed=1 ball=1,1 timeout=60 records=
while [ $# -gt 0 ]; do
  case $1 in
    --seed) seed=$2; shift 2 ;;
    --ball) ball=$2; shift 2 ;;
    --timeout) timeout=$2; shift 2 ;;
    --records) records=$2; shift 2 ;;
    *) usage ;;
  esac
done
bin=$build/bin
for t in ssl-evaluate ssl-vision-fuse ssl-plan-freekick ssl-radio; do
  [ -x "$bin/$t" ] || { echo "live-kick: error: $bin/$t not built" >&2; exit 2; }
done
base=${LIVE_KICK_PORT_BASE:-$((41000 + ($$ % 500) * 10))}
vision=$((base)) referee=$((base + 1)) grsim=$((base + 2)) control=$((base + 3)) blue=$((base + 4)) yellow=$((base + 5))
tmp=$(mktemp -d) || exit 1
[ -n "$records" ] || records=$tmp/plan.jsonl
serve_pid= pipe_pids=()
cleanup() {
  # Stop the pipeline first (SIGTERM: each tool stops cleanly; ssl-radio sends its stop cycles).
  for p in "${pipe_pids[@]}"; do kill -TERM "$p" 2>/dev/null; done
  [ -n "$serve_pid" ] && kill -TERM "$serve_pid" 2>/dev/null
  wait 2>/dev/null
  rm -rf "$tmp"
}
trap cleanup EXIT
trap 'exit 130' INT TERM

"$bin/ssl-evaluate" serve --free-kick blue --seed "$seed" --ball "$ball" --speed 1 \
  --vision "udp://224.5.23.2:$vision" --referee "udp://224.5.23.1:$referee" \
  --grsim-port "udp://127.0.0.1:$grsim" --control-port "udp://127.0.0.1:$control" \
  --blue-port "udp://127.0.0.1:$blue" --yellow-port "udp://127.0.0.1:$yellow" \
  --duration "$timeout" -v >"$tmp/outcome" 2>"$tmp/serve.err" &
serve_pid=$!

# The pipeline: each stage in the background so its pid can be stopped by id.
mkfifo "$tmp/world" "$tmp/plan" "$tmp/cmds"
"$bin/ssl-vision-fuse" --in "udp://224.5.23.2:$vision" --referee "udp://224.5.23.1:$referee" \
  >"$tmp/world" 2>"$tmp/fuse.err" &
pipe_pids+=($!)
"$bin/ssl-plan-freekick" --team blue --seed "$seed" <"$tmp/world" >"$tmp/plan" 2>"$tmp/plan.err" &
pipe_pids+=($!)
tee "$records" <"$tmp/plan" >"$tmp/cmds" &  # the plan records, kept for inspection
pipe_pids+=($!)
"$bin/ssl-radio" --out "simctl://127.0.0.1:$blue" --team blue <"$tmp/cmds" >/dev/null 2>"$tmp/radio.err" &
pipe_pids+=($!)

deadline=$((SECONDS + timeout + 5))
while kill -0 "$serve_pid" 2>/dev/null && [ $SECONDS -lt $deadline ]; do sleep 0.2; done
if kill -0 "$serve_pid" 2>/dev/null; then
  echo "live-kick: error: no outcome within ${timeout} s" >&2
  exit 1
fi
wait "$serve_pid"; rc=$?
serve_pid=
line=$(grep '^outcome=' "$tmp/outcome")
if [ $rc -ne 0 ] || [ -z "$line" ]; then
  echo "live-kick: error: serve exited $rc without an outcome" >&2
  cat "$tmp/serve.err" "$tmp/fuse.err" "$tmp/plan.err" "$tmp/radio.err" >&2
  exit 1
fi
echo "$line"
sed 's/^/live-kick: serve: /' "$tmp/serve.err" >&2
