#!/usr/bin/env python3
"""Lockstep with the autopilot in the loop, as one ctest: three lockstep runs of the default
course (sensors, autopilot, actuators, environment) for the first AUTOPILOT_LOCKSTEP_DURATION
(40) s of sim time: as processes at real-time factor 1, as processes as fast as possible, and
as nodelets of one process (nodelet_suite) as fast as possible. Asserts that the odometry is
identical (bit for bit) at every common stamp, and that the boat moved (the autopilot steered
it)."""
import json
import os
import subprocess
import sys
import tempfile


def run_record(rtf, out, duration, nodelets=False):
    cmd = ["rostest", "catamaran_sim", "autopilot.test", "mode:=record", "rtf:=%s" % rtf, "out:=%s" % out,
           "duration:=%s" % duration, "time_limit:=%d" % (240 + 1.5 * duration),
           "nodelets:=%s" % ("true" if nodelets else "false")]
    print("test_autopilot_lockstep: " + " ".join(cmd), flush=True)
    r = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    if r.returncode != 0 or not os.path.exists(out):
        print(r.stdout[-6000:])
        raise SystemExit("autopilot run at real_time_factor %s failed" % rtf)
    return json.load(open(out))


def main():
    duration = float(os.environ.get("AUTOPILOT_LOCKSTEP_DURATION", "40"))
    tmp = tempfile.mkdtemp(prefix="autopilot_lockstep_")
    a = run_record("1", os.path.join(tmp, "rtf1.json"), duration)
    b = run_record("0", os.path.join(tmp, "rtf0.json"), duration)
    c = run_record("0", os.path.join(tmp, "nodelets.json"), duration, nodelets=True)
    failures = []
    for name, other in (("as fast as possible", b), ("as nodelets", c)):
        common = sorted(set(a) & set(other), key=int)
        differ = [s for s in common if a[s] != other[s]]
        # How far the boat got from the start (the full course ends where it began).
        moved = max((a[s][0] ** 2 + a[s][1] ** 2) ** 0.5 for s in common) if common else 0.0
        print("test_autopilot_lockstep: real-time factor 1 against %s: %d common stamps over %.0f s, "
              "%d differ; the boat moved %.2f m" % (name, len(common), duration, len(differ), moved))
        if len(common) < duration / 0.01:
            failures.append("%s: only %d common stamps" % (name, len(common)))
        if differ:
            failures.append("%s: odometry differs from t = %.2f s" % (name, int(differ[0]) * 1e-9))
        if moved < 1.0:
            failures.append("the boat hardly moved")
    if failures:
        print("FAILED: " + "; ".join(failures))
        return 1
    print("test_autopilot_lockstep: passed")
    return 0


if __name__ == "__main__":
    sys.exit(main())
