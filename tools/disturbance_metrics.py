#!/usr/bin/python3
"""Posture under a disturbance, from castor run folders (README, "Posture control under
disturbance"): per run, after t >= --from,

  heading  yaw averaged over the last gait period (the alternate stroke swings yaw +-12 deg at
           the stroke frequency), deviation from the initial heading: RMS and max |.|, deg
  pitch    deviation from 0 (the scenes are trimmed level): RMS and max |.| of the
           period-averaged pitch, and max |.| of the raw pitch, deg
  drift    lateral (world y) displacement over the window, m
  depth    change of depth (world -z) over the window, and its max |.|, m
  CoT      the reference's cost of transport after the settle time (summary.json)

    /usr/bin/python3 tools/disturbance_metrics.py --from 10 out/cross_open out/cross_heading

With --plot FILE it also draws the runs' posture on the same axes, one colour per run: the
heading and the pitch (each averaged over the last gait period, the raw pitch faint behind it),
the lateral drift and the depth against time, the disturbance's start marked.
"""
import argparse
import csv
import json
import math
import os

import numpy as np

from plot_run import period_mean  # tools/plot_run.py, beside this file


def load(run):
    with open(os.path.join(run, "reference.csv")) as f:
        r = csv.reader(f)
        cols = next(r)
        data = np.array([[float(x) for x in row] for row in r])
    return {c: data[:, i] for i, c in enumerate(cols)}


def metrics(run, t_from, f_hz):
    d = load(run)
    t = d["t"]
    with open(os.path.join(run, "summary.json")) as f:
        s = json.load(f)
    w = t >= t_from - 1e-9
    yaw_m = np.degrees(period_mean(t, d["yaw"], 1.0 / f_hz))[w]
    pitch_m = np.degrees(period_mean(t, d["pitch"], 1.0 / f_hz))[w]
    pitch = np.degrees(d["pitch"])[w]
    y, z = d["y"][w], d["z"][w]
    return {
        "heading_rms_deg": math.sqrt(np.mean(yaw_m ** 2)), "heading_max_deg": np.max(np.abs(yaw_m)),
        "pitch_rms_deg": math.sqrt(np.mean(pitch_m ** 2)), "pitch_max_deg": np.max(np.abs(pitch_m)),
        "pitch_raw_max_deg": np.max(np.abs(pitch)),
        "drift_y_m": y[-1] - y[0], "depth_change_m": -(z[-1] - z[0]), "depth_max_m": np.max(np.abs(z - z[0])),
        "cot": s["reference"].get("cost_of_transport"),
    }


def plot(runs, t_from, f_hz, out, title):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    colours = ["#555555", "#d7191c", "#2c7bb6", "#1a9641", "#7b3294"]
    fig, axes = plt.subplots(4, 1, sharex=True, figsize=(10, 9))
    for k, r in enumerate(runs):
        d = load(r)
        t, c = d["t"], colours[k % len(colours)]
        label = os.path.basename(r.rstrip("/"))
        axes[0].plot(t, np.degrees(period_mean(t, np.unwrap(d["yaw"]), 1.0 / f_hz)), color=c, label=label)
        axes[1].plot(t, np.degrees(d["pitch"]), color=c, linewidth=0.5, alpha=0.35)
        axes[1].plot(t, np.degrees(period_mean(t, d["pitch"], 1.0 / f_hz)), color=c)
        axes[2].plot(t, d["y"] - d["y"][0], color=c)
        axes[3].plot(t, -(d["z"] - d["z"][0]), color=c)
    labels = ["heading, mean over\nthe last period (deg)", "pitch (deg): raw (faint),\nmean over the last period",
              "lateral drift y (m)", "depth change (m)"]
    for ax, lab in zip(axes, labels):
        ax.axvline(t_from, color="0.4", linestyle=":", linewidth=0.9)
        ax.set_ylabel(lab, fontsize=9)
        ax.grid(True, alpha=0.3)
    axes[3].invert_yaxis()  # deeper is down
    axes[3].set_xlabel("Time (s)")
    axes[0].legend(fontsize=8, loc="best")
    fig.suptitle(title or "posture under the disturbance (reference), from t = %g s (dotted)" % t_from)
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    plt.close(fig)
    print("wrote " + out)


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("runs", nargs="+")
    p.add_argument("--from", dest="t_from", type=float, required=True, help="disturbance start, s")
    p.add_argument("--frequency", type=float, default=1.0, help="gait frequency, Hz")
    p.add_argument("--plot", help="also draw the runs' posture on the same axes into this PNG file")
    p.add_argument("--title", help="the figure's title (with --plot)")
    a = p.parse_args()
    keys = ["heading_rms_deg", "heading_max_deg", "pitch_rms_deg", "pitch_max_deg", "pitch_raw_max_deg", "drift_y_m",
            "depth_change_m", "depth_max_m", "cot"]
    print("| run | " + " | ".join(keys) + " |")
    print("|---" * (len(keys) + 1) + "|")
    for r in a.runs:
        m = metrics(r, a.t_from, a.frequency)
        print("| " + os.path.basename(r.rstrip("/")) + " | " + " | ".join(
            "%.3f" % m[k] if m[k] is not None else "-" for k in keys) + " |")
    if a.plot:
        plot(a.runs, a.t_from, a.frequency, a.plot, a.title)


if __name__ == "__main__":
    main()
