#!/usr/bin/env bash
# The bare lockstep exchange (BENCHMARKS.md, issue 7): three processes that play the suite's
# critical chain, state -> wind -> wrench -> state, with no model (bench/lockstep_exchange.cpp),
# with the callbacks on a spinner and inline on roscpp's poll thread; exchanges per second,
# RUNS times each, alternating. Then the cost of the system calls that each message takes in
# roscpp's TCP transport on this machine (bench_transport, Google Benchmark).
#   usage: [RUNS=3] [STEPS=20000] scripts/benchmark_exchange.sh   (after scripts/setup.sh)
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/bench_ros_env.sh"
runs="${RUNS:-3}"
steps="${STEPS:-20000}"
bin="$here/_build/devel/lib/catamaran_sim"
[ -x "$bin/lockstep_exchange" ] && [ -x "$bin/bench_transport" ] ||
  "$here/scripts/build.sh" --target lockstep_exchange bench_transport >/dev/null
new_ros_home
start_roscore
machine_line

exchange() {  # $1: '' or --inline
  "$bin/lockstep_exchange" wind $1 >/dev/null 2>&1 &
  local wind=$!
  "$bin/lockstep_exchange" wrench $1 >/dev/null 2>&1 &
  local wrench=$!
  timeout 120 "$bin/lockstep_exchange" state --steps "$steps" $1 2>/dev/null || echo "state role failed"
  kill -INT $wind $wrench 2>/dev/null || true
  wait $wind $wrench 2>/dev/null || true
}
echo "== bare lockstep exchange, three processes, $steps exchanges (three hops each)"
for _ in $(seq "$runs"); do
  for mode in "" --inline; do echo -n "  "; exchange "$mode"; done
done
echo "== system calls of roscpp's per-message path (bench_transport)"
"$bin/bench_transport" --benchmark_repetitions=3 --benchmark_report_aggregates_only=true 2>&1 |
  grep -E "^(BM_|---|Benchmark)" | grep -v "_stddev\|_cv\|_mean"
