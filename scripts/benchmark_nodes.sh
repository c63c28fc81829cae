#!/usr/bin/env bash
# Timed runs of the nodes (BENCHMARKS.md): dynamics_node as fast as possible with no wrench
# publishers and no subscribers, odom + tf + /clock published every step, for 600 s of sim
# time (60,000 steps of 0.01 s), three times; prints steps per second and resident memory.
#   usage: [RUNS=3] [SIM_SECONDS=600] scripts/benchmark_nodes.sh   (after scripts/setup.sh)
set -euo pipefail
source "$(dirname "${BASH_SOURCE[0]}")/bench_ros_env.sh"
runs="${RUNS:-3}"
sim_seconds="${SIM_SECONDS:-600}"
new_ros_home
start_roscore
rosparam set /use_sim_time true
machine_line
echo "== dynamics_node, real_time_factor 0, $sim_seconds s of sim time at 0.01 s, no subscribers"
for i in $(seq "$runs"); do
  rosrun catamaran_sim dynamics_node __name:=bench_dynamics _real_time_factor:=0 \
    _duration:="$sim_seconds" 2>&1 | sed -n 's/.*done: /run '"$i"': /p' | sed 's/\x1b\[[0-9;]*m//g'
done
