#!/usr/bin/env bash
# The test command: installs what is missing (apt), builds, builds the tests and runs every
# test with ctest. Exits non-zero if anything fails. `.ci/run` calls exactly this.
set -euo pipefail
export PATH=/usr/bin:/bin:/usr/sbin:/sbin:$PATH
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
"$here/scripts/setup.sh"
"$here/scripts/build.sh" --target tests
# ROS settings for rostests (ros1-on-debian.md pitfalls 3-5): logs inside the build tree,
# line-buffered output, loopback only.
export ROS_HOME="$here/_build/ros_home" ROSCONSOLE_STDOUT_LINE_BUFFERED=1 ROS_HOSTNAME=127.0.0.1
unset ROS_IP
mkdir -p "$ROS_HOME"
cd "$here/_build"
# Two jobs, but every test that runs in real time or checks timing runs alone (RUN_SERIAL in
# test/CMakeLists.txt); ctest exits non-zero on any failure.
ctest --output-on-failure --timeout 900 -j2 "$@"
