#!/usr/bin/env python3
"""The soak (issue 7, BENCHMARKS.md; not part of CI): SIM_HOURS (24) simulated hours in
lockstep as fast as possible with every node (dynamics, actuator, environment in a gusty
breeze with waves, sensors, the example autopilot) and a bag recording (record:=true).
Checks, and exits non-zero if one fails:
  - resident memory: every process's VmRSS, sampled every wall second, grows by at most
    1 MB (1024 kB) after the first wall minute, by two measures: the mean over the last wall
    minute against the mean over the second, and the least-squares trend of every sample after
    the first minute (its slope times that span). Single samples are printed too, but not
    judged: the recorder's buffers (its queue, the open chunk, each file's chunk list) make a
    sample swing by up to 2 MB about the trend, so the difference of two samples measures when
    they were taken more than growth (a minute's mean of 60 samples, not the 12 of one every
    5 s: with the recorder's swing of up to 5.6 MB, 12 samples left the difference of two
    means uncertain by about 0.7 MB, and one soak's means differed by 1.1 MB where its trend
    rose by 0.76 MB);
  - the bag holds every message: per topic answered at each exchange (odom, accel,
    actuator_wrench, actuator_state, disturbance_wrench, current, wind, waves) exactly
    duration / exchange + 1 (wind and current one more: the environment node sends them one
    exchange ahead), forces at 20 Hz; /clock (at most ~clock_max_rate per wall
    second) as many as the dynamics node's last line says it published;
  - no drift of sim time against step count: the odometry stamps are exactly k x exchange
    for k = 0..N, and the dynamics node's last line gives steps x step = duration.
  usage: soak.py [--hours H] [--nodelets] [--exchange S] [--bag PATH] [--chunk-kb KB] [--split-mb MB]
         (after scripts/setup.sh)"""
import argparse
import os
import re
import signal
import socket
import subprocess
import sys
import time

import rosbag

from record_run import bag_files  # the split files' names, as the recorder writes them

NAMES = ("dynamics_node", "actuator_node", "environment_nod", "sensor_node", "autopilot_node",
         "nodelet_suite", "robot_state_pub", "bag_recorder")
PER_EXCHANGE = ("/catamaran/odom", "/catamaran/accel", "/catamaran/actuator_wrench",
                "/catamaran/actuator_state", "/catamaran/disturbance_wrench", "/catamaran/current",
                "/catamaran/wind", "/catamaran/waves")
SENT_AHEAD = ("/catamaran/current", "/catamaran/wind")


def trend_growth(samples):
    """The least-squares line through (t [s], kB) samples: its rise over their span [kB]."""
    n = len(samples)
    mt = sum(t for t, _ in samples) / n
    mv = sum(v for _, v in samples) / n
    stt = sum((t - mt) ** 2 for t, _ in samples)
    slope = sum((t - mt) * (v - mv) for t, v in samples) / stt if stt > 0 else 0.0
    return slope * (samples[-1][0] - samples[0][0])


def find_processes():
    """name[pid] -> pid of every process of NAMES running (pgrep: a process each, so it is
    called every 30 s, not at every sample)."""
    found = {}
    for name in NAMES:
        r = subprocess.run(["pgrep", "-x", name], stdout=subprocess.PIPE, text=True)
        for pid in r.stdout.split():
            found["%s[%s]" % (name, pid)] = pid
    return found


def rss_by_process(processes):
    """name[pid] -> VmRSS [kB] of each of `processes` still running (the others are dropped)."""
    out = {}
    for key, pid in list(processes.items()):
        try:
            with open("/proc/%s/status" % pid) as f:
                out[key] = next(int(line.split()[1]) for line in f if line.startswith("VmRSS"))
        except (OSError, StopIteration):
            del processes[key]
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--hours", type=float, default=float(os.environ.get("SIM_HOURS", "24")))
    ap.add_argument("--nodelets", action="store_true")
    ap.add_argument("--exchange", type=float, default=0.05, help="lockstep exchange_period [s]")
    ap.add_argument("--bag", default="/tmp/catamaran_soak.bag")
    # rosbag keeps, for every chunk written, ~2 kB in the file's chunk list until the file
    # closes, and the index of the open chunk (~64 bytes a message). Measured (BENCHMARKS.md):
    # one file of 32 MB chunks grew the suite steadily by 1.2 MB over the day; files of 512 MB
    # in 4 MB chunks (128 chunks each) hold both small, and each closed file frees its share.
    ap.add_argument("--chunk-kb", type=int, default=4096, help="the recorder's ~chunk_size_kb")
    ap.add_argument("--split-mb", type=int, default=512, help="the recorder's ~split_size_mb (0: one file)")
    a = ap.parse_args()
    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    duration = a.hours * 3600.0
    s = socket.socket()
    s.bind(("127.0.0.1", 0))
    port = s.getsockname()[1]
    s.close()
    env = dict(os.environ, ROS_MASTER_URI="http://127.0.0.1:%d" % port)
    log_path = a.bag + ".log"
    for stale in bag_files(a.bag, a.split_mb):
        os.remove(stale)
    cmd = ["roslaunch", "-p", str(port), "catamaran_sim", "simulation.launch", "lockstep:=true",
           "real_time_factor:=0", "duration:=%g" % duration, "autopilot:=true", "record:=true",
           "bag:=" + a.bag, "record_chunk_kb:=%d" % a.chunk_kb,
           "record_split_mb:=%d" % a.split_mb, "exchange_period:=%g" % a.exchange, "nodelets:=%s" % str(a.nodelets).lower(),
           "environment_file:=" + os.path.join(root, "config", "environment", "breeze.yaml")]
    print("soak: " + " ".join(cmd), flush=True)
    wall0 = time.monotonic()
    with open(log_path, "w") as log:
        launch = subprocess.Popen(cmd, env=env, stdout=log, stderr=subprocess.STDOUT)
        baseline, last, samples, history, processes, looked = None, {}, 0, [], {}, -1e9
        while launch.poll() is None:
            time.sleep(1.0)
            if time.monotonic() - looked >= 30.0:
                processes.update(find_processes())
                looked = time.monotonic()
            now = rss_by_process(processes)
            if not now:
                continue
            samples += 1
            if baseline is None and time.monotonic() - wall0 >= 60.0:
                baseline = dict(now)
            # Each process's latest sample (a process gone, the run ending, keeps its last one).
            last.update(now)
            history.append((time.monotonic() - wall0, now))
            if samples % 300 == 0:
                print("soak: %.0f s wall, RSS kB %s" % (time.monotonic() - wall0, now), flush=True)
    wall = time.monotonic() - wall0
    text = open(log_path).read()
    done = re.findall(r"dynamics_node: done: (\d+) steps \(([\d.]+) s simulated\) in ([\d.]+) s wall: "
                      r"(\d+) steps/s, real-time factor ([\d.]+)", text)
    failures = []
    if not done:
        failures.append("no 'done' line from the dynamics node (see %s)" % log_path)
    else:
        steps, simulated, node_wall, rate, rtf = done[-1]
        print("soak: %s steps, %s s simulated, %s s wall (real-time factor %s); whole launch %.0f s wall"
              % (steps, simulated, node_wall, rtf, wall))
        if abs(int(steps) * 0.01 - duration) > 1e-6 or abs(float(simulated) - duration) > 1e-3:
            failures.append("steps x step = %.6f s, simulated %s s, duration %.0f s" % (int(steps) * 0.01, simulated, duration))
    single = {k: last.get(k, v) - v for k, v in (baseline or {}).items()}
    print("soak: resident memory one minute in %s; at the end %s; single samples' difference kB %s (not judged)"
          % (baseline, last, single))
    end = history[-1][0] if history else 0.0
    for k in sorted(baseline or {}):
        after = [(t, n[k]) for t, n in history if t >= 60.0 and k in n]
        first = [v for t, v in after if t < 120.0]
        final = [v for t, v in after if t >= end - 60.0]
        if not first or not final or len(after) < 3:
            failures.append("%s: too few samples after the first minute to judge its memory" % k)
            continue
        means = sum(final) / len(final) - sum(first) / len(first)
        trend = trend_growth(after)
        print("soak: %s RSS after the first minute: mean %.0f kB in the second minute, %.0f kB in the last "
              "(growth %+.0f kB); trend %+.0f kB over %.0f s; range %d-%d kB"
              % (k, sum(first) / len(first), sum(final) / len(final), means, trend, after[-1][0] - after[0][0],
                 min(v for _, v in after), max(v for _, v in after)))
        for what, g in (("between the minute means", means), ("by its trend", trend)):
            if g > 1024:
                failures.append("%s grew by %.0f kB %s" % (k, g, what))
    if baseline is None:
        failures.append("the run ended within a minute: no memory baseline")
    n = int(round(duration / a.exchange)) + 1
    files = bag_files(a.bag, a.split_mb)
    counts = {}
    period_ns = int(round(a.exchange * 1e9))
    k, bad = 0, 0  # odometry stamps read, and those off k x exchange_period
    for path in files:  # each file opened once: its counts, then its odometry in order
        with rosbag.Bag(path) as bag:
            for t, i in bag.get_type_and_topic_info().topics.items():
                counts[t] = counts.get(t, 0) + i.message_count
            for _, m, _ in bag.read_messages(topics=["/catamaran/odom"]):
                bad += m.header.stamp.to_nsec() != k * period_ns
                k += 1
    print("soak: %d bag files, %.2f GB" % (len(files), sum(os.path.getsize(f) for f in files) / 1e9))
    clocks = re.findall(r"dynamics_node: done: .*/clock messages (\d+)", text)
    # The environment node sends the wind and current of the next exchange with each answer
    # (environment_ahead): one of each beyond the end.
    expected = [(t, n + (1 if t in SENT_AHEAD else 0)) for t in PER_EXCHANGE + ("/catamaran/forces",)]
    expected.append(("/clock", int(clocks[-1]) if clocks else -1))
    for t, want in expected:
        print("soak: %-32s %9d messages (expected %d)" % (t, counts.get(t, 0), want))
        if counts.get(t, 0) != want:
            failures.append("%s: %d messages, expected %d" % (t, counts.get(t, 0), want))
    print("soak: %d odometry stamps, %d not at k x %.3f s; %d messages in all"
          % (k, bad, a.exchange, sum(counts.values())))
    if bad:
        failures.append("%d odometry stamps off k x exchange_period" % bad)
    if failures:
        print("soak: FAILED: " + "; ".join(failures))
        return 1
    print("soak: passed")
    return 0


if __name__ == "__main__":
    sys.exit(main())
