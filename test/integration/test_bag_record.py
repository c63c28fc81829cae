#!/usr/bin/env python3
"""A recorded run holds every message (one ctest): simulation.launch with record:=true,
lockstep, as fast as possible, gusts and waves, for DURATION s of sim time. In lockstep every
answering node publishes exactly once per odometry message, so the bag must hold, per topic:
odom and each answer to it: DURATION / step + 1; forces: at its rate; sensors (if running) at
theirs; /clock (at most ~clock_max_rate per wall second): as many as the dynamics node says
it published, rising, each at a step, the last at DURATION. Also checks that the odometry
stamps are t_k = k h without a gap, that no odometry message has a bag time before its stamp
(the recorder's arrival time: /clock lags the exchanged state), and that scripts/plot_run.py
runs on the bag and writes its two PNGs.
With BAG_SPLIT_MB > 0 (record_split_mb; BAG_CHUNK_KB sets record_chunk_kb, BAG_NODELETS=1 runs
the suite as nodelets) the run is written as run_0.bag, run_1.bag, ...: the same checks hold
over the files taken in order, there are at least two, each but the last holds at least
BAG_SPLIT_MB, and the bag times rise across them (plot_run.py is then not run)."""
import os
import re
import shutil
import socket
import subprocess
import sys
import tempfile

import rosbag

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scripts"))
from record_run import bag_files  # noqa: E402  (the split files' names, as the recorder writes them)

STEP = 0.01  # [s] the launch's default step


def free_port():
    s = socket.socket()
    s.bind(("127.0.0.1", 0))
    port = s.getsockname()[1]
    s.close()
    return port


def main():
    duration = float(os.environ.get("BAG_DURATION", "20"))
    here = os.path.dirname(os.path.abspath(__file__))
    root = os.path.dirname(os.path.dirname(here))
    split_mb = int(os.environ.get("BAG_SPLIT_MB", "0"))
    chunk_kb = int(os.environ.get("BAG_CHUNK_KB", "768"))
    nodelets = os.environ.get("BAG_NODELETS", "0") == "1"
    tmp = tempfile.mkdtemp(prefix="bag_record_")
    bag_path = os.path.join(tmp, "run.bag")
    port = free_port()
    env = dict(os.environ, ROS_MASTER_URI="http://127.0.0.1:%d" % port)
    cmd = ["roslaunch", "-p", str(port), "catamaran_sim", "simulation.launch", "record:=true",
           "bag:=" + bag_path, "lockstep:=true", "real_time_factor:=0", "duration:=%g" % duration,
           "record_split_mb:=%d" % split_mb, "record_chunk_kb:=%d" % chunk_kb,
           "nodelets:=%s" % str(nodelets).lower(),
           "environment_file:=" + os.path.join(root, "config", "environment", "breeze.yaml")]
    print("test_bag_record: " + " ".join(cmd), flush=True)
    r = subprocess.run(cmd, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, timeout=600)
    files = bag_files(bag_path, split_mb)
    if not files:
        print(r.stdout[-6000:])
        print("FAILED: no bag written")
        return 1
    failures = []
    counts, odom_stamps, odom_early, odom_lag, clocks = {}, [], 0, 0.0, []
    ahead_stamps = {"/catamaran/current": [], "/catamaran/wind": []}
    previous_end = None
    for path in files:
        with rosbag.Bag(path) as bag:
            if previous_end is not None and bag.get_start_time() < previous_end:
                failures.append("%s starts at %.6f s, before the file before it ends (%.6f s)"
                                % (os.path.basename(path), bag.get_start_time(), previous_end))
            previous_end = bag.get_end_time()
            for topic, m, t in bag.read_messages():
                counts[topic] = counts.get(topic, 0) + 1
                if topic == "/catamaran/odom":
                    odom_stamps.append(m.header.stamp.to_nsec())
                    odom_early += t < m.header.stamp
                    odom_lag = max(odom_lag, (t - m.header.stamp).to_sec())
                elif topic == "/clock":
                    clocks.append(m.clock.to_nsec())
                elif topic in ahead_stamps:
                    ahead_stamps[topic].append(m.header.stamp.to_nsec())
    if split_mb:
        sizes = [os.path.getsize(f) for f in files]
        print("test_bag_record: %d files of %s bytes (split at %d MB)" % (len(files), sizes, split_mb))
        if len(files) < 2 or any(size < split_mb * 1024 * 1024 for size in sizes[:-1]):
            failures.append("split at %d MB: files of %s bytes" % (split_mb, sizes))
    steps = int(round(duration / STEP)) + 1
    every_step = ["/catamaran/odom", "/catamaran/actuator_wrench", "/catamaran/actuator_state",
                  "/catamaran/disturbance_wrench", "/catamaran/current", "/catamaran/wind", "/catamaran/waves",
                  "/catamaran/accel"]
    for t in every_step:
        # The environment node sends the wind and current of the next step with each answer
        # (lockstep_send_ahead): one more, for the step after the last.
        expected = steps + (1 if t in ahead_stamps else 0)
        print("test_bag_record: %-32s %6d messages (expected %d)" % (t, counts.get(t, 0), expected))
        if counts.get(t, 0) != expected:
            failures.append("%s: %d messages, expected %d" % (t, counts.get(t, 0), expected))
    for t, stamps in ahead_stamps.items():
        if sorted(stamps) != [int(round(k * STEP * 1e9)) for k in range(steps + 1)]:
            failures.append("%s stamps are not t_k = k h for k = 0..%d" % (t, steps))
    # forces at forces_rate 20 Hz: every 5th step.
    expected_forces = int(round(duration * 20)) + 1
    print("test_bag_record: %-32s %6d messages (expected %d)" % ("/catamaran/forces", counts.get("/catamaran/forces", 0),
                                                               expected_forces))
    if counts.get("/catamaran/forces", 0) != expected_forces:
        failures.append("/catamaran/forces: %d, expected %d" % (counts.get("/catamaran/forces", 0), expected_forces))
    published = re.findall(r"dynamics_node: done: .*/clock messages (\d+)", r.stdout)
    sent = int(published[-1]) if published else -1
    step_ns = int(round(STEP * 1e9))
    print("test_bag_record: %-32s %6d messages (the dynamics node published %d), last %.3f s"
          % ("/clock", len(clocks), sent, clocks[-1] * 1e-9 if clocks else -1))
    if len(clocks) != sent:
        failures.append("/clock: %d messages, the dynamics node published %d" % (len(clocks), sent))
    if (any(b <= a for a, b in zip(clocks, clocks[1:])) or any(c % step_ns for c in clocks)
            or not clocks or clocks[-1] != int(round(duration * 1e9))):
        failures.append("/clock does not rise by whole steps to %g s" % duration)
    print("test_bag_record: %d odometry messages with a bag time before their stamp; bag time - stamp at "
          "most %.3f s" % (odom_early, odom_lag))
    if odom_early:
        failures.append("%d odometry messages recorded at a time before their stamp" % odom_early)
    want = [int(round(k * STEP * 1e9)) for k in range(steps)]
    if sorted(odom_stamps) != want:
        failures.append("odometry stamps are not t_k = k h for k = 0..%d" % (steps - 1))
    print("test_bag_record: %d topics, %d messages in all" % (len(counts), sum(counts.values())))
    if not split_mb:
        p = subprocess.run([sys.executable, os.path.join(root, "scripts", "plot_run.py"), bag_path],
                           stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
        pngs = [line for line in p.stdout.split() if line.endswith(".png")]
        if p.returncode != 0 or len(pngs) != 2 or not all(os.path.getsize(f) > 10000 for f in pngs):
            failures.append("plot_run.py failed: " + p.stdout[-2000:])
        else:
            print("test_bag_record: plot_run.py wrote " + ", ".join(pngs))
    if failures:
        print("FAILED: " + "; ".join(failures) + " (the bag is kept: %s)" % tmp)
        return 1
    shutil.rmtree(tmp, ignore_errors=True)
    print("test_bag_record: passed")
    return 0


if __name__ == "__main__":
    sys.exit(main())
