#!/usr/bin/env python3
"""Plots what the boat met in a `simulate` CSV with environment columns: the true wind at the
sail's height (speed and where it blows from), the current, the wave elevation at the CO and
the sea's elevation spectrum seen by the boat, and the track, as one PNG.

usage: scripts/plot_environment.py TRAJ.csv [--out TRAJ_environment.png] [--title T]
"""
import argparse
import csv
import math

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def read(path):
    with open(path) as f:
        rows = list(csv.reader(f))
    return {name: np.array([float(r[i]) for r in rows[1:]]) for i, name in enumerate(rows[0])}


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("csv")
    ap.add_argument("--out")
    ap.add_argument("--title", default="")
    a = ap.parse_args()
    d = read(a.csv)
    if "wave_elevation" not in d:
        raise SystemExit("%s has no environment columns (the environment was calm)" % a.csv)
    t = d["t"]
    fig, ax = plt.subplots(2, 3, figsize=(14, 7.5))
    wind = np.hypot(d["wind_north"], d["wind_east"])
    # The CSV holds where the air moves TO (NED); sailors say where it comes FROM.
    wind_from = np.degrees(np.arctan2(-d["wind_east"], -d["wind_north"])) % 360
    ax[0, 0].plot(t, wind)
    ax[0, 0].set_ylabel("true wind at the sail [m/s]")
    twin = ax[0, 0].twinx()
    twin.plot(t, wind_from, color="tab:orange", linewidth=0.8)
    twin.set_ylabel("from [deg, clockwise from north]", color="tab:orange")
    ax[0, 0].set_title("wind (NORSOK gusts)")
    current = np.hypot(d["current_north"], d["current_east"])
    current_to = np.degrees(np.arctan2(d["current_east"], d["current_north"])) % 360
    ax[0, 1].plot(t, current)
    ax[0, 1].set_ylabel("current speed [m/s]")
    twin = ax[0, 1].twinx()
    twin.plot(t, current_to, color="tab:orange", linewidth=0.8)
    twin.set_ylabel("sets to [deg]", color="tab:orange")
    ax[0, 1].set_title("current (Gauss-Markov)")
    ax[0, 2].plot(t, d["wave_elevation"], linewidth=0.7)
    ax[0, 2].set_ylabel("wave elevation at the CO [m] (up)")
    ax[0, 2].set_title("Hs from the series: 4 std = %.3f m" % (4 * np.std(d["wave_elevation"])))
    # Periodogram of the elevation the boat met (encounter frequencies), one-sided, per rad/s.
    z = d["wave_elevation"] - np.mean(d["wave_elevation"])
    dt = t[1] - t[0]
    spec = np.abs(np.fft.rfft(z * np.hanning(len(z)))) ** 2
    spec *= 2 * dt / (np.sum(np.hanning(len(z)) ** 2)) / (2 * math.pi)
    w = 2 * math.pi * np.fft.rfftfreq(len(z), dt)
    k = 8  # average 8 bins
    m = len(spec) // k * k
    ax[1, 0].plot(w[:m].reshape(-1, k).mean(1), spec[:m].reshape(-1, k).mean(1))
    ax[1, 0].set_xlim(0, 8)
    ax[1, 0].set_xlabel("encounter frequency [rad/s]")
    ax[1, 0].set_ylabel("S(w) [m^2 s/rad]")
    ax[1, 0].set_title("elevation spectrum met by the boat")
    ax[1, 1].plot(t, np.degrees(d["phi"]), label="roll")
    ax[1, 1].plot(t, np.degrees(d["theta"]), label="pitch")
    ax[1, 1].plot(t, np.hypot(d["u"], d["v"]) * 10, label="speed x 10 [m/s]")
    ax[1, 1].set_ylabel("[deg]")
    ax[1, 1].legend(loc="best")
    ax[1, 1].set_title("the boat")
    ax[1, 2].plot(d["y"], d["x"])
    ax[1, 2].set_xlabel("east [m]")
    ax[1, 2].set_ylabel("north [m]")
    ax[1, 2].set_aspect("equal", "datalim")
    ax[1, 2].set_title("track")
    for axis in ax.flat:
        axis.grid(True, alpha=0.3)
    for axis in list(ax[0]) + [ax[1, 1]]:
        axis.set_xlabel("t [s]")
    fig.suptitle(a.title or a.csv)
    fig.tight_layout()
    out = a.out or a.csv.rsplit(".", 1)[0] + "_environment.png"
    fig.savefig(out, dpi=80)
    print(out)


if __name__ == "__main__":
    main()
