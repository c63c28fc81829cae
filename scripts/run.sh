#!/usr/bin/env bash
# The run command: installs what is missing (apt), builds, and runs the default demo: the
# catamaran sails the triangle of config/courses/triangle.yaml under the example autopilot in a
# steady 5 m/s breeze, headless, in lockstep and as fast as possible, recording a bag. Prints
# the autopilot's progress, then the course time, distance sailed, mean speed, and where the
# bag and its plots are. Extra arguments go to roslaunch (e.g. rviz:=true real_time_factor:=1).
#   scripts/run.sh [roslaunch args]
#   scripts/run.sh --scenario FILE.yaml [--out FILE.csv]   runs `simulate` on a scenario instead
set -euo pipefail
export PATH=/usr/bin:/bin:/usr/sbin:/sbin:$PATH
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
gui=""
for a in "$@"; do [ "$a" = "rviz:=true" ] && gui="--gui"; done
"$here/scripts/setup.sh" $gui
set +u; source "$here/_build/devel/setup.bash"; set -u

if [ "${1:-}" = "--scenario" ]; then
  scenario="$2"; shift 2
  out="$here/_build/$(basename "${scenario%.*}").csv"
  rosrun catamaran_sim simulate "$scenario" --out "$out" "$@"
  echo "run: trajectory CSV (NED/FRD, SI) is in $out"
  echo "run: plots: $(/usr/bin/python3 "$here/scripts/plot_trajectory.py" "$out" --title "$(basename "$scenario")")"
  exit 0
fi

export ROS_HOME="${ROS_HOME:-$here/_build/ros_home}" ROSCONSOLE_STDOUT_LINE_BUFFERED=1
export ROS_HOSTNAME="${ROS_HOSTNAME:-127.0.0.1}"
mkdir -p "$ROS_HOME"
bag="$here/_build/demo.bag"
log="$here/_build/demo.log"
echo "run: the catamaran sails config/courses/triangle.yaml under the example autopilot (log: $log)"
# A master of its own on a free port, so that a running roscore is not disturbed.
port=$(/usr/bin/python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
export ROS_MASTER_URI="http://127.0.0.1:$port"
set +e
roslaunch -p "$port" catamaran_sim demo.launch bag:="$bag" "$@" 2>&1 | tee "$log" |
  sed -u -E 's/\x1b\[[0-9;]*m//g' |
  grep --line-buffered -E "autopilot_node: (progress: |mark [0-9]+ of [0-9]+ rounded|tack [0-9]+ at|gybe [0-9]+ at)" |
  sed -u -E 's/^.*autopilot_node: /run: /'
set -e
summary=$(grep -E "autopilot_node: course done" "$log" | tail -n1 | sed -E 's/\x1b\[[0-9;]*m//g; s/^.*course done: //')
if [ -z "$summary" ]; then
  echo "run: the course was not finished; see $log" >&2
  exit 1
fi
echo "run: course done: $summary"
pngs=$(/usr/bin/python3 "$here/scripts/plot_run.py" "$bag" --course "$here/config/courses/triangle.yaml")
echo "run: bag: $bag"
echo "run: plots: $(echo $pngs)"
