# Sourced by the benchmark scripts (benchmark_nodes.sh, benchmark_suite.sh, benchmark_exchange.sh):
# the build's ROS environment on the loopback, a private master port and ROS_HOME per launch,
# and the line that names the machine and commit of a run.
export PATH=/usr/bin:/bin:/usr/sbin:/sbin:$PATH
here="$(cd "$(dirname "${BASH_SOURCE[1]}")/.." && pwd)"
export ROS_HOSTNAME=127.0.0.1 ROSCONSOLE_STDOUT_LINE_BUFFERED=1
unset ROS_IP
set +u; source "$here/_build/devel/setup.bash"; set -u

# A master port between 20000 and 39999 (in $port, ROS_MASTER_URI) and an empty ROS_HOME.
new_ros_home() {
  port=$((20000 + RANDOM % 20000))
  export ROS_MASTER_URI="http://127.0.0.1:$port" ROS_HOME="$(mktemp -d)"
}

# A master of its own on $port, stopped (and ROS_HOME removed) when the script exits.
start_roscore() {
  roscore -p "$port" >"$ROS_HOME/roscore.log" 2>&1 &
  core=$!
  trap 'kill $core 2>/dev/null; wait $core 2>/dev/null || true; rm -rf "$ROS_HOME"' EXIT
  for _ in $(seq 50); do rosparam list >/dev/null 2>&1 && return 0; sleep 0.2; done
  echo "no ROS master on port $port after 10 s" >&2
  return 1
}

machine_line() {
  echo "== machine: $(nproc) cores, $(lscpu | sed -n 's/^Model name: *//p'), $(date -u +%Y-%m-%dT%H:%MZ), git $(git -C "$here" rev-parse --short HEAD)"
}
