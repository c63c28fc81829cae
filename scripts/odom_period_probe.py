#!/usr/bin/env python3
"""Measures the odometry period a subscriber sees (scripts/benchmark_suite.sh): wall time
between consecutive /catamaran/odom messages against the period of their stamps; prints the
median, 99th percentile and largest absolute deviation in ms.
  usage: odom_period_probe.py [--topic T] [--seconds S] [--skip S]   (a master must be running)"""
import argparse
import time

import rospy
from nav_msgs.msg import Odometry


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--topic", default="/catamaran/odom")
    ap.add_argument("--seconds", type=float, default=60.0, help="wall seconds to measure")
    ap.add_argument("--skip", type=float, default=5.0, help="wall seconds of start-up not measured")
    a = ap.parse_args()
    rospy.init_node("odom_period_probe", anonymous=True, disable_signals=True)
    arrivals = []  # (wall receive time [s], stamp [s])
    rospy.Subscriber(a.topic, Odometry, lambda m: arrivals.append((time.monotonic(), m.header.stamp.to_sec())),
                     queue_size=1000, tcp_nodelay=True)
    deadline = time.monotonic() + 60.0
    while not arrivals and time.monotonic() < deadline:
        time.sleep(0.05)
    if not arrivals:
        raise SystemExit("odom_period_probe: no message on %s within 60 s" % a.topic)
    time.sleep(a.skip)
    start = len(arrivals)
    time.sleep(a.seconds)
    got = arrivals[start:]
    dev = sorted(abs((w1 - w0) - (s1 - s0)) * 1e3 for (w0, s0), (w1, s1) in zip(got, got[1:]))
    if len(dev) < 10:
        raise SystemExit("odom_period_probe: only %d messages" % len(got))
    pick = lambda q: dev[min(len(dev) - 1, int(q * len(dev)))]
    period = (got[-1][1] - got[0][1]) / (len(got) - 1) * 1e3
    print("  %d periods (stamp period %.2f ms): deviation median %.3f ms, p99 %.3f ms, max %.3f ms"
          % (len(dev), period, pick(0.5), pick(0.99), dev[-1]))


if __name__ == "__main__":
    main()
