#!/usr/bin/env python3
"""Determinism of the environment, as one ctest: two lockstep runs of the whole boat with the
same seed, gusts, a varying current and waves (Hs 0.3 m), one at real-time factor 1 and one as
fast as possible. Asserts that wind, current and wave elevation are identical at every common
stamp (to 1e-12), that they vary (gusts, current and waves are on), and that the odometry is
identical too (the actuator node uses the wind and current of the odometry's own stamp in
lockstep). A third run as fast as possible with environment_ahead:=false (the environment
node sends the wind and current with its answer to each odometry, not one exchange ahead)
must give the same odometry, bit for bit: the dynamics and actuator nodes use the values of
each stamp at that stamp, however early they came. The environment node's diagnostics must
show the first run sent them ahead at every step and the third never."""
import json
import os
import shutil
import subprocess
import sys
import tempfile


def run_record(rtf, out, duration, ahead=True):
    cmd = ["rostest", "catamaran_sim", "environment_record.test", "rtf:=%s" % rtf, "out:=%s" % out,
           "duration:=%s" % duration, "ahead:=%s" % ("true" if ahead else "false")]
    print("test_environment_determinism: " + " ".join(cmd), flush=True)
    r = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    if r.returncode != 0 or not os.path.exists(out):
        print(r.stdout[-6000:])
        raise SystemExit("environment run at real_time_factor %s failed" % rtf)
    return json.load(open(out))


def flat(v):
    return v if isinstance(v, list) else [v]


def main():
    duration = float(os.environ.get("ENVIRONMENT_DURATION", "5"))
    tmp = tempfile.mkdtemp(prefix="environment_")
    try:
        a = run_record("1", os.path.join(tmp, "rtf1.json"), duration)
        b = run_record("0", os.path.join(tmp, "rtf0.json"), duration)
        c = run_record("0", os.path.join(tmp, "rtf0_not_ahead.json"), duration, ahead=False)
    finally:
        shutil.rmtree(tmp, ignore_errors=True)
    failures = []
    steps = int(round(duration / 0.01))
    print("test_environment_determinism: wind and current sent ahead: %d (environment_ahead:=true, %d steps), "
          "%d (false)" % (b["sent_ahead"], steps, c["sent_ahead"]))
    if b["sent_ahead"] < steps or c["sent_ahead"] != 0:
        failures.append("wind and current sent ahead %d times with environment_ahead, %d without (expected at "
                        "least %d and 0)" % (b["sent_ahead"], c["sent_ahead"], steps))
    pairs = [("real-time factor 1 vs 0", a, b, ("wind", "current", "elevation", "odom")),
             ("sent ahead vs not", b, c, ("wind", "current", "odom"))]
    for what, x, y, keys in pairs:
        for key in keys:
            common = sorted(set(x[key]) & set(y[key]), key=int)
            if len(common) < 0.9 * duration / 0.01:
                failures.append("%s, %s: only %d common stamps" % (what, key, len(common)))
            worst = 0.0
            for s in common:
                worst = max([worst] + [abs(p - q) for p, q in zip(flat(x[key][s]), flat(y[key][s]))])
            values = {json.dumps(x[key][s]) for s in common}
            print("test_environment_determinism: %s: %s: %d common stamps, %d distinct values, max difference "
                  "%.3g" % (what, key, len(common), len(values), worst))
            tol = 0.0 if key == "odom" else 1e-12
            if worst > tol:
                failures.append("%s: %s differs by %.3g between the runs" % (what, key, worst))
            if key in ("wind", "current", "elevation") and len(values) < len(common) // 2:
                failures.append("%s hardly varies: gusts, current variation or waves are not on" % key)
    if failures:
        print("FAILED: " + "; ".join(failures))
        return 1
    print("test_environment_determinism: passed")
    return 0


if __name__ == "__main__":
    sys.exit(main())
