#!/usr/bin/env bash
# Timed runs of the whole node suite (BENCHMARKS.md, issue 7):
#  1. real-time factor of the full suite in lockstep as fast as possible (dynamics, actuator,
#     environment in a steady breeze, sensors, the example autopilot sailing the triangle), as
#     processes and as nodelets, exchanging every step and every 0.05 s; resident memory of each
#     process at the end of the run;
#     and, as processes, the same with cpu_wake_latency_us:=0 (the dynamics node holds a PM QoS
#     request that keeps the CPUs awake: src/ros/cpu_wake_latency.h), and with command_delay:=true
#     (the autopilot's cmd takes effect at the exchange after its tick, as in real time);
#  2. in real time at 100 Hz (no lockstep), the odometry period seen by a C++ subscriber
#     (bench/odom_period_probe.cpp): its deviation from 10 ms, median, 99th percentile and max;
#     at the normal policy, and with realtime_priority:=50 (the dynamics node's stepping and
#     poll threads at SCHED_FIFO 50) and the probe at SCHED_FIFO 50 too (--fifo 50), so that the
#     probe's own wake-ups are not what is measured; and the dynamics node's own figure, how
#     late its published steps came (its "pacing:" line).
#   usage: [RUNS=3] [SIM_SECONDS=600] [JITTER_SECONDS=60] [JITTER_RUNS=2] [LOCKSTEP=0]
#          scripts/benchmark_suite.sh  (after setup.sh; LOCKSTEP=0 runs part 2 only)
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/bench_ros_env.sh"
runs="${RUNS:-3}"
sim_seconds="${SIM_SECONDS:-600}"
jitter_seconds="${JITTER_SECONDS:-60}"
jitter_runs="${JITTER_RUNS:-2}"
breeze="$here/config/environment/steady_breeze.yaml"
machine_line

# name=pid of every process of the launch (ours, robot_state_publisher).
pids_of_nodes() {
  for name in dynamics_node actuator_node environment_nod sensor_node autopilot_node nodelet_suite robot_state_pub; do
    for p in $(pgrep -x "$name"); do printf "%s=%s " "$name" "$p"; done
  done
}
# rss_now: name=VmRSS [kB] of each name=pid in $1, read with bash builtins only (no process,
# no subshell): 14 processes started every half second (pgrep, awk) beside a timed run made the
# suite as processes 20 % slower.
rss_of_nodes() {
  local entry k v rest
  rss_now=""
  for entry in $1; do
    while read -r k v rest; do
      [ "$k" = "VmRSS:" ] && { rss_now+="${entry%%=*}=$v "; break; }
    done <"/proc/${entry#*=}/status" 2>/dev/null || true
  done
}

probe="$here/_build/devel/lib/catamaran_sim/odom_period_probe"
[ -x "$probe" ] || "$here/scripts/build.sh" --target odom_period_probe >/dev/null

run_suite() {  # $1 nodelets (true|false), $2 exchange_period [s], $3 cpu_wake_latency_us, $4 command_delay
  local log rss=""
  new_ros_home
  log="$ROS_HOME/launch.log"
  roslaunch -p "$port" catamaran_sim simulation.launch lockstep:=true real_time_factor:=0 \
    duration:="$sim_seconds" autopilot:=true environment_file:="$breeze" nodelets:="$1" \
    exchange_period:="$2" cpu_wake_latency_us:="${3:--1}" command_delay:="${4:-false}" >"$log" 2>&1 &
  local launch=$!
  # Resident memory near the end of the run (the processes exit with it); the process ids are
  # looked up until all have started: six processes, or nodelet_suite and robot_state_publisher.
  local pids="" expected=6 found=()
  [ "$1" = true ] && expected=2
  while kill -0 $launch 2>/dev/null; do
    grep -q "dynamics_node: done:" "$log" 2>/dev/null && break
    [ ${#found[@]} -lt $expected ] && { pids="$(pids_of_nodes)"; read -r -a found <<<"$pids"; }
    rss_of_nodes "$pids"
    [ -n "$rss_now" ] && rss="$rss_now"
    sleep 0.5
  done
  wait $launch || true
  sed -n 's/.*dynamics_node: done: /  /p' "$log" | sed 's/\x1b\[[0-9;]*m//g' | tr -d '\n'
  echo "; RSS kB: $rss"
  rm -rf "$ROS_HOME"
}

[ "${LOCKSTEP:-1}" = 0 ] || for nodelets in false true; do
  for exchange in 0 0.05; do
    echo "== full suite in lockstep as fast as possible, nodelets $nodelets, exchange_period $exchange s (0 = every 0.01 s step), $sim_seconds s"
    for _ in $(seq "$runs"); do run_suite "$nodelets" "$exchange"; done
  done
done
[ "${LOCKSTEP:-1}" = 0 ] || for exchange in 0 0.05; do
  echo "== the same as processes, exchange_period $exchange s, with cpu_wake_latency_us:=0"
  for _ in $(seq "$runs"); do run_suite false "$exchange" 0; done
done
[ "${LOCKSTEP:-1}" = 0 ] || for exchange in 0 0.05; do
  echo "== the same as processes, exchange_period $exchange s, with command_delay:=true"
  for _ in $(seq "$runs"); do run_suite false "$exchange" -1 true; done
done

jitter_run() {  # $1 nodelets (true|false), $2 SCHED_FIFO priority of the dynamics node and the probe (0 = none)
  local fifo=()
  [ "$2" -gt 0 ] && fifo=(--fifo "$2")
  new_ros_home
  roslaunch -p "$port" catamaran_sim simulation.launch autopilot:=true environment_file:="$breeze" \
    nodelets:="$1" realtime_priority:="$2" >"$ROS_HOME/launch.log" 2>&1 &
  local launch=$!
  "$probe" --seconds "$jitter_seconds" --skip 5 "${fifo[@]}" 2>/dev/null | grep periods | tr -d '\n'
  kill -INT $launch; wait $launch || true
  # The dynamics node's own figure, from its "done" line (on the screen as a nodelet, in its log as a process).
  echo "; dynamics node: $(grep -rhoa 'pacing: .*' "$ROS_HOME" | sed 's/\x1b\[[0-9;]*m//g' | head -1)"
  rm -rf "$ROS_HOME"
}

for nodelets in false true; do
  for priority in 0 50; do
    echo "== real time at 100 Hz, nodelets $nodelets, realtime_priority $priority: odometry period deviation over $jitter_seconds s"
    for _ in $(seq "$jitter_runs"); do jitter_run "$nodelets" "$priority"; done
  done
done
