#!/usr/bin/env python3
"""Lockstep with the autopilot in the loop, as one ctest: three lockstep runs of the default
course (sensors, autopilot, actuators, environment) for the first AUTOPILOT_LOCKSTEP_DURATION
(40) s of sim time: as processes at real-time factor 1, as processes as fast as possible, and
as nodelets of one process (nodelet_suite) as fast as possible (the first overlaps the other
two). Asserts that the odometry is identical (bit for bit) at every common stamp, and that
the boat moved (the autopilot steered it)."""
import json
import os
import shutil
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import sim_test_utils as u  # noqa: E402


def start_record(rtf, out, duration, tmp, nodelets=False):
    return u.start_rostest("test_autopilot_lockstep",
                           ["autopilot.test", "mode:=record", "rtf:=%s" % rtf, "out:=%s" % out,
                            "duration:=%s" % duration, "time_limit:=%d" % (240 + 1.5 * duration),
                            "nodelets:=%s" % ("true" if nodelets else "false")], tmp)


def finish_record(run, rtf, out):
    u.finish_rostest(run, out, "autopilot run at real_time_factor %s" % rtf)
    return json.load(open(out))


def main():
    duration = float(os.environ.get("AUTOPILOT_LOCKSTEP_DURATION", "40"))
    tmp = tempfile.mkdtemp(prefix="autopilot_lockstep_")
    try:
        return compare(duration, tmp)
    finally:
        shutil.rmtree(tmp, ignore_errors=True)


def compare(duration, tmp):
    out = {k: os.path.join(tmp, k + ".json") for k in ("rtf1", "rtf0", "nodelets")}
    # The run at real-time factor 1 takes `duration` of wall time, mostly waiting: the two as
    # fast as possible run one after the other meanwhile (lockstep makes each run's odometry
    # independent of what else the machine does).
    slow = start_record("1", out["rtf1"], duration, tmp)
    try:
        b = finish_record(start_record("0", out["rtf0"], duration, tmp), "0", out["rtf0"])
        c = finish_record(start_record("0", out["nodelets"], duration, tmp, nodelets=True), "0", out["nodelets"])
    except BaseException:
        u.interrupt_rostest(slow)
        raise
    a = finish_record(slow, "1", out["rtf1"])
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
