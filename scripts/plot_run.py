#!/usr/bin/env python3
"""Plots a recorded run (a bag of simulation.launch record:=true) as PNG panels: the track with
the marks and the mean true wind, speed over ground, heading against the autopilot's set point,
heel, rudder and sail angles, and the force breakdown.

usage: scripts/plot_run.py BAG [--ns catamaran] [--course config/courses/triangle.yaml]
                              [--out-dir DIR]
Writes DIR/NAME_track.png and DIR/NAME_panels.png (DIR defaults to the bag's folder) and
prints their paths. Frames: world ENU (x east, y north); headings as a compass (clockwise
from north) [deg].
"""
import argparse
import math
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import rosbag  # noqa: E402
import yaml  # noqa: E402


def yaw_roll(q):
    """ROS yaw and roll [rad] of a quaternion (ENU/FLU)."""
    yaw = math.atan2(2 * (q.w * q.z + q.x * q.y), 1 - 2 * (q.y * q.y + q.z * q.z))
    roll = math.atan2(2 * (q.w * q.x + q.y * q.z), 1 - 2 * (q.x * q.x + q.y * q.y))
    return yaw, roll


def compass_deg(yaw):
    """Compass heading [deg, 0..360) of a ROS yaw (0 = east, CCW)."""
    return (90.0 - math.degrees(yaw)) % 360.0


def read(bag_path, ns):
    d = {k: [] for k in ("odom", "state", "forces", "wind", "setpoint")}
    topics = {ns + "/odom": "odom", ns + "/actuator_state": "state", ns + "/forces": "forces",
              ns + "/wind": "wind", ns + "/autopilot/heading_setpoint": "setpoint"}
    with rosbag.Bag(bag_path) as bag:
        for topic, m, t in bag.read_messages(topics=list(topics)):
            kind = topics[topic]
            stamp = m.header.stamp.to_sec() if hasattr(m, "header") else t.to_sec()  # else the time recorded
            d[kind].append((stamp, m))
    return d


def marks_of(course):
    if not course:
        return []
    with open(course) as f:
        c = yaml.safe_load(f) or {}
    flat = c.get("marks", [])
    return [(flat[i], flat[i + 1]) for i in range(0, len(flat) - 1, 2)]


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("bag")
    ap.add_argument("--ns", default="catamaran")
    ap.add_argument("--course", help="course YAML with `marks: [x1, y1, ...]` (world ENU [m])")
    ap.add_argument("--out-dir")
    a = ap.parse_args()
    ns = "/" + a.ns.strip("/")
    d = read(a.bag, ns)
    if not d["odom"]:
        raise SystemExit("%s: no %s/odom messages" % (a.bag, ns))
    out_dir = a.out_dir or os.path.dirname(os.path.abspath(a.bag))
    name = os.path.splitext(os.path.basename(a.bag))[0]
    t = [s for s, _ in d["odom"]]
    x = [m.pose.pose.position.x for _, m in d["odom"]]
    y = [m.pose.pose.position.y for _, m in d["odom"]]
    yr = [yaw_roll(m.pose.pose.orientation) for _, m in d["odom"]]
    heading = [compass_deg(v[0]) for v in yr]
    heel = [math.degrees(v[1]) for v in yr]
    speed = [math.hypot(m.twist.twist.linear.x, m.twist.twist.linear.y) for _, m in d["odom"]]

    # --- track
    fig, ax = plt.subplots(figsize=(7, 7))
    ax.plot(x, y, label="track")
    ax.plot(x[0], y[0], "go", label="start")
    for i, (mx, my) in enumerate(marks_of(a.course)):
        ax.plot(mx, my, "r^", markersize=10)
        ax.annotate("mark %d" % (i + 1), (mx, my), textcoords="offset points", xytext=(6, 6))
    if d["wind"]:
        wx = sum(m.vector.x for _, m in d["wind"]) / len(d["wind"])
        wy = sum(m.vector.y for _, m in d["wind"]) / len(d["wind"])
        span = max(max(x) - min(x), max(y) - min(y), 10.0)
        w = math.hypot(wx, wy)
        if w > 0:
            L = 0.15 * span
            cx, cy = min(x) + 0.1 * span, max(y) - 0.05 * span
            ax.annotate("", xy=(cx + L * wx / w, cy + L * wy / w), xytext=(cx, cy),
                        arrowprops=dict(arrowstyle="->", color="tab:blue", lw=2))
            ax.text(cx, cy, "  wind %.1f m/s from %.0f deg" % (w, (math.degrees(math.atan2(-wx, -wy))) % 360),
                    color="tab:blue", va="bottom")
    ax.set_xlabel("east [m]")
    ax.set_ylabel("north [m]")
    ax.set_aspect("equal", "datalim")
    ax.grid(True, alpha=0.3)
    ax.legend(loc="best")
    ax.set_title("%s: %.0f s, %.0f m sailed" % (name, t[-1] - t[0],
                 sum(math.hypot(x[i + 1] - x[i], y[i + 1] - y[i]) for i in range(len(x) - 1))))
    fig.tight_layout()
    track_png = os.path.join(out_dir, name + "_track.png")
    fig.savefig(track_png, dpi=80)

    # --- panels
    fig, ax = plt.subplots(3, 2, figsize=(13, 10), sharex=True)
    ax[0, 0].plot(t, speed)
    ax[0, 0].set_ylabel("speed over ground [m/s]")
    ax[0, 1].plot(t, heading, ".", markersize=1.5, label="heading")  # dots: no line across 360 -> 0
    if d["setpoint"]:
        ax[0, 1].plot([s for s, _ in d["setpoint"]], [compass_deg(m.data) for _, m in d["setpoint"]],
                      ".", markersize=1.0, label="set point")
    ax[0, 1].set_ylabel("compass heading [deg]")
    ax[0, 1].legend(loc="best")
    ax[1, 0].plot(t, heel)
    ax[1, 0].set_ylabel("heel (ROS roll) [deg]")
    if d["state"]:
        ts = [s for s, _ in d["state"]]
        ax[1, 1].plot(ts, [math.degrees(m.rudder_angle) for _, m in d["state"]], label="rudder")
        ax[1, 1].plot(ts, [math.degrees(m.sail_angle) for _, m in d["state"]], label="sail")
        ax[1, 1].plot(ts, [math.degrees(m.sail_angle_of_attack) for _, m in d["state"]], label="sail angle of attack",
                      linewidth=0.7)
        ax[1, 1].legend(loc="best")
    ax[1, 1].set_ylabel("[deg] (+ trailing edge to starboard)")
    if d["forces"]:
        tf = [s for s, _ in d["forces"]]
        for part in ("actuators", "keel", "damping", "crossflow", "disturbances", "total"):
            ax[2, 0].plot(tf, [getattr(m, part).force.x for _, m in d["forces"]], label=part)
            ax[2, 1].plot(tf, [getattr(m, part).force.y for _, m in d["forces"]], label=part)
        ax[2, 0].set_ylabel("surge force X, base_link [N]")
        ax[2, 1].set_ylabel("sway force Y, base_link [N]")
        ax[2, 0].legend(loc="best", fontsize=8)
    for axis in ax.flat:
        axis.grid(True, alpha=0.3)
    for axis in ax[2]:
        axis.set_xlabel("sim time [s]")
    fig.suptitle(name)
    fig.tight_layout()
    panels_png = os.path.join(out_dir, name + "_panels.png")
    fig.savefig(panels_png, dpi=80)
    print(track_png)
    print(panels_png)


if __name__ == "__main__":
    main()
