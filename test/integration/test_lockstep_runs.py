#!/usr/bin/env python3
"""Lockstep acceptance, as one ctest: three 60 s lockstep runs of dynamics_node with a node that
answers every odometry message with a constant body wrench, two as fast as possible and one at
real-time factor 1 (which overlaps the other two). Asserts (1) the three odometry sequences are byte-identical, and (2) they
match `simulate` run with that external_wrench and the same step to 1e-9 (the nodes add
transport, not physics)."""
import csv
import os
import shutil
import struct
import subprocess
import sys
import tempfile

from nav_msgs.msg import Odometry

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import sim_test_utils as u  # noqa: E402

# The wrench of lockstep_record.test, FLU -> FRD: (x, -y, -z) for force and torque.
SCENARIO = """vessel: otter_usv.yaml
integrator: rk4
attitude: quaternion
step: 0.01
duration: {duration}
output_every: 1
external_wrench: [120.0, -20.0, 0.0, 5.0, 0.0, -15.0]
"""


def start_record(rtf, out, duration, tmp):
    return u.start_rostest("test_lockstep_runs", ["lockstep_record.test", "rtf:=%s" % rtf, "out:=%s" % out,
                                                  "duration:=%s" % duration], tmp)


def read_records(path):
    data = open(path, "rb").read()
    out, i = [], 0
    while i < len(data):
        (n,) = struct.unpack_from("<I", data, i)
        out.append(data[i + 4:i + 4 + n])
        i += 4 + n
    return out


def main():
    if len(sys.argv) != 2:
        raise SystemExit("usage: test_lockstep_runs.py PATH_OF_SIMULATE")
    duration = float(os.environ.get("LOCKSTEP_DURATION", "60"))
    tmp = tempfile.mkdtemp(prefix="lockstep_")
    try:
        return compare(duration, tmp)
    finally:
        shutil.rmtree(tmp, ignore_errors=True)


def compare(duration, tmp):
    files = {tag: os.path.join(tmp, tag + ".bin") for tag in "abc"}
    # The run at real-time factor 1 (c) takes `duration` of wall time, mostly waiting: the two
    # as fast as possible (a, b) run one after the other meanwhile. Lockstep makes each run's
    # odometry independent of what else the machine does.
    slow = start_record("1", files["c"], duration, tmp)
    try:
        for tag in "ab":
            u.finish_rostest(start_record("0", files[tag], duration, tmp), files[tag], "lockstep run " + tag)
    except BaseException:
        u.interrupt_rostest(slow)
        raise
    u.finish_rostest(slow, files["c"], "lockstep run c (real-time factor 1)")
    a = open(files["a"], "rb").read()
    failures = []
    for tag in ("b", "c"):
        if open(files[tag], "rb").read() != a:
            failures.append("run %s differs from run a" % tag)
    records = read_records(files["a"])
    print("test_lockstep_runs: %d odometry messages per run; runs a, b (rtf 0) and c (rtf 1) %s"
          % (len(records), "identical" if not failures else "DIFFER"))

    scenario = os.path.join(tmp, "lockstep.yaml")
    with open(scenario, "w") as f:
        f.write(SCENARIO.format(duration=duration))
    csv_path = os.path.join(tmp, "lockstep.csv")
    subprocess.run([sys.argv[1], scenario, "--out", csv_path, "--quiet"], check=True)
    rows = list(csv.reader(open(csv_path)))[1:]
    if len(rows) != len(records):
        failures.append("simulate wrote %d rows, the node %d messages" % (len(rows), len(records)))
    worst = 0.0
    for rec, row in zip(records, rows):
        m = Odometry()
        m.deserialize(rec)
        eta, nu = u.odom_to_fossen(m)
        ref = [float(v) for v in row]
        if abs(m.header.stamp.to_sec() - ref[0]) > 1e-12:
            failures.append("stamp %s vs t %s" % (m.header.stamp.to_sec(), ref[0]))
            break
        psi_ref = (ref[6] + 3.141592653589793) % (2 * 3.141592653589793) - 3.141592653589793
        err = [abs(a - b) for a, b in zip(eta[:5] + nu, ref[1:6] + ref[7:13])]
        err.append(abs((eta[5] - psi_ref + 3.141592653589793) % (2 * 3.141592653589793)
                       - 3.141592653589793))
        worst = max(worst, max(err))
    print("test_lockstep_runs: node vs simulate, max abs difference over eta and nu: %.3g" % worst)
    if worst > 1e-9:
        failures.append("node and simulate differ by %.3g > 1e-9" % worst)
    if failures:
        print("FAILED: " + "; ".join(failures))
        return 1
    print("test_lockstep_runs: passed")
    return 0


if __name__ == "__main__":
    sys.exit(main())
