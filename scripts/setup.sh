#!/usr/bin/env bash
# Installs every Debian package catamaran_sim needs (build, tests, benchmarks, nodes, rviz),
# then configures and builds the package in ./_build. Safe to run again: apt skips what is there.
# Usage: scripts/setup.sh            (as root, or with sudo available)
#        scripts/setup.sh --gui      (also rviz and a virtual X server, for rviz:=true)
#        SKIP_APT=1 scripts/setup.sh (build only)
set -euo pipefail
export PATH=/usr/bin:/bin:/usr/sbin:/sbin:$PATH   # Debian's python3 first (ros1-on-debian.md pitfall 1)
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"

PACKAGES=(
  # toolchain and core libraries
  build-essential cmake pkg-config git libeigen3-dev libyaml-cpp-dev libgtest-dev libbenchmark-dev
  python3 python3-numpy python3-matplotlib python3-yaml
  # ROS 1 from Debian (ros1-on-debian.md)
  ros-core-dev rosbash python3-rostest python3-rosbag catkin-lint
  libtf2-ros-dev libtf2-geometry-msgs-dev libtf2-eigen-dev ros-tf2-msgs tf2-tools
  python3-std-msgs python3-geometry-msgs python3-nav-msgs python3-sensor-msgs
  python3-visualization-msgs python3-tf2-msgs python3-rosgraph-msgs python3-tf2-ros
  liburdf-dev liburdfdom-tools ros-robot-state-publisher joint-state-publisher
  libdiagnostic-updater-dev libnodeletlib-dev libnodeletlib-tools libnodelet-dev
  libdynamic-reconfigure-config-init-mutex-dev python3-dynamic-reconfigure
  libgeographiclib-dev libmessage-filters-dev libstd-srvs-dev librosbag-storage-dev libtopic-tools-dev
  python3-std-srvs python3-diagnostic-msgs python3-nodelet
)
GUI_PACKAGES=(rviz xvfb xauth mesa-utils imagemagick)
if [ "${1:-}" = "--gui" ]; then PACKAGES+=("${GUI_PACKAGES[@]}"); fi

missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}\n' "$p" 2>/dev/null | grep -q '^install ok installed$' || missing+=("$p")
done
if [ "${SKIP_APT:-0}" != 1 ] && [ ${#missing[@]} -gt 0 ]; then
  SUDO=""; [ "$(id -u)" -eq 0 ] || SUDO="sudo"
  echo "setup: installing ${#missing[@]} Debian packages: ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get -o DPkg::Lock::Timeout=600 update -q
  $SUDO apt-get -o DPkg::Lock::Timeout=600 install -y -q --no-install-recommends "${missing[@]}"
fi

"$here/scripts/build.sh"
