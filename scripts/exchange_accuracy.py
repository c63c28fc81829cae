#!/usr/bin/env python3
"""What exchanging forces less often costs (BENCHMARKS.md, issue 7): lockstep runs of the
example autopilot on the default course in the steady breeze (test/integration/autopilot.test,
nodelets, as fast as possible) with exchange_period 0 (every 0.01 s step) and the given longer
periods. For each longer period it prints, at the stamps the runs share, the largest and final
distance between the boat's positions and the largest heading difference, against the run
that exchanges every step. With --command-delay the runs with the given periods also delay
the autopilot's commands by one exchange (launch argument command_delay); the reference does not.
  usage: exchange_accuracy.py [--duration S] [--command-delay] [PERIOD ...]
         (after scripts/setup.sh; default periods 0.05 0.1; 0 with --command-delay: the delay alone)"""
import argparse
import json
import math
import os
import subprocess
import tempfile


def run(period, duration, out, delay=False):
    cmd = ["rostest", "catamaran_sim", "autopilot.test", "mode:=record", "rtf:=0", "nodelets:=true",
           "exchange_period:=%s" % period, "duration:=%s" % duration, "out:=%s" % out,
           "time_limit:=%d" % (120 + duration), "command_delay:=%s" % ("true" if delay else "false")]
    r = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    if r.returncode != 0 or not os.path.exists(out):
        print(r.stdout[-4000:])
        raise SystemExit("exchange_accuracy: the run with exchange_period %s failed" % period)
    return {int(k): v for k, v in json.load(open(out))["odom"].items()}


def heading(v):  # ROS yaw from the quaternion (x, y, z, w) at v[3:7] [rad]
    x, y, z, w = v[3:7]
    return math.atan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z))


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--duration", type=float, default=120.0, help="sim seconds of each run")
    ap.add_argument("--command-delay", action="store_true",
                    help="the runs of the given periods with command_delay:=true")
    ap.add_argument("periods", nargs="*", type=float, default=[0.05, 0.1])
    a = ap.parse_args()
    tmp = tempfile.mkdtemp(prefix="exchange_")
    ref = run(0, a.duration, os.path.join(tmp, "every_step.json"))
    for p in a.periods:
        other = run(p, a.duration, os.path.join(tmp, "p%s.json" % p), a.command_delay)
        common = sorted(set(ref) & set(other))
        dist = [math.hypot(ref[k][0] - other[k][0], ref[k][1] - other[k][1]) for k in common]
        dpsi = [abs(math.remainder(heading(ref[k]) - heading(other[k]), 2 * math.pi)) for k in common]
        i = max(range(len(dist)), key=dist.__getitem__)
        travelled = sum(math.hypot(ref[b][0] - ref[c][0], ref[b][1] - ref[c][1]) for b, c in zip(common, common[1:]))
        print("exchange_period %.3f s%s against every step, %d common stamps over %.0f s (the boat sails %.1f m): "
              "position difference max %.3f m (at t = %.2f s), final %.3f m; heading difference max %.2f deg"
              % (p, ", command_delay" if a.command_delay else "", len(common), a.duration, travelled, dist[i], common[i] * 1e-9, dist[-1],
                 math.degrees(max(dpsi))))


if __name__ == "__main__":
    main()
