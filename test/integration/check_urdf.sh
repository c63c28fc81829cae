#!/usr/bin/env bash
# Generates the catamaran URDF with the prefix `boat1/`, parses it with check_urdf
# (liburdfdom-tools) and checks that the links and joints the nodes rely on are there.
# Usage: check_urdf.sh [path/to/make_urdf.py]
set -euo pipefail
export PATH=/usr/bin:/bin:$PATH
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
make_urdf="${1:-$here/scripts/make_urdf.py}"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
urdf="$tmp/boat1.urdf"

"$make_urdf" --prefix boat1/ > "$urdf"
check_urdf "$urdf" > "$tmp/check.txt"
grep -q 'Successfully Parsed XML' "$tmp/check.txt"

fail=0
need() {  # need DESCRIPTION EXTENDED-REGEX [COUNT]
  local n
  n=$(grep -cE "$2" "$urdf" || true)
  if [ "$n" -lt "${3:-1}" ]; then
    echo "FAIL: $1 (pattern '$2' found $n times, want >= ${3:-1})" >&2
    fail=1
  else
    echo "ok: $1"
  fi
}
need "link boat1/base_link" '<link name="boat1/base_link"'
need "link boat1/imu_link" '<link name="boat1/imu_link"'
need "link boat1/gps_link" '<link name="boat1/gps_link"'
need "link boat1/wind_sensor_link" '<link name="boat1/wind_sensor_link"'
need "revolute rudder_port_joint" '<joint name="rudder_port_joint" type="revolute"'
need "revolute rudder_starboard_joint" '<joint name="rudder_starboard_joint" type="revolute"'
need "revolute sail_joint" '<joint name="sail_joint" type="revolute"'
need "two daggerboard links" '<link name="boat1/[^"]*daggerboard[^"]*"' 2
need "a mast link" '<link name="boat1/[^"]*mast[^"]*"'
# Every link is prefixed and no placeholder is left over.
if grep -E '<link name="' "$urdf" | grep -vq '<link name="boat1/'; then
  echo "FAIL: a link without the prefix" >&2; fail=1
fi
if grep -q '@PREFIX@' "$urdf"; then
  echo "FAIL: @PREFIX@ left in the output" >&2; fail=1
fi
# check_urdf sees the prefixed root.
grep -q 'root Link: boat1/base_link' "$tmp/check.txt" || { echo "FAIL: root is not boat1/base_link" >&2; fail=1; }

[ "$fail" -eq 0 ] && echo "check_urdf.sh: all checks passed"
exit "$fail"
