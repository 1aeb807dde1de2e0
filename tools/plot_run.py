#!/usr/bin/env python3
"""Figures of one `castor run`: reference (Bullet) against theory, as PNG files in the run folder.

Run with Debian's python3 (matplotlib, numpy):
    /usr/bin/python3 tools/plot_run.py RUN_DIR [RUN_DIR ...]

Reads RUN_DIR/reference.csv, RUN_DIR/theory.csv (absent after --no-theory) and RUN_DIR/summary.json,
and writes
    posture.png        roll, pitch and yaw against time, reference and theory on the same axes,
                       one panel per angle (the paper's Figs. 10 and 11)
    posture_error.png  reference - theory per angle, with the settle time and the paper's
                       ADAMS-vs-MATLAB maximum error after the transient for the gait
    joint_torques.png  hip, knee and ankle torques of both hind legs, reference and theory, over
                       the last three gait cycles (the periodic state)
"""
import argparse
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

ANGLES = (("roll", "Roll"), ("pitch", "Pitch"), ("yaw", "Yaw"))
# Chen et al., sec. 6, conclusion 1 (physics.md 7): max |ADAMS - MATLAB| after the transient, deg.
PAPER_MAX_ERROR_DEG = {
    "alternate": {"roll": 1.59, "pitch": 1.50, "yaw": 4.46},
    "synchronous": {"roll": 0.54, "pitch": 3.15, "yaw": 0.54},
}
HIND_JOINTS = (("hip", "Hip"), ("knee", "Knee"), ("ankle", "Ankle"))
SIDES = (("left", "Left hind leg"), ("right", "Right hind leg"))
REF_STYLE = dict(color="#1f5fa8", linewidth=1.1, label="reference (Bullet multibody)")
TH_STYLE = dict(color="#d2691e", linewidth=1.1, linestyle="--", label="theory (Newton-Euler posture model)")


def read_csv(path):
    """Columns of a castor CSV as a dict of numpy arrays."""
    with open(path) as f:
        header = f.readline().strip().split(",")
    data = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)
    return {name: data[:, i] for i, name in enumerate(header)}


def wrap_deg(x):
    return (x + 180.0) % 360.0 - 180.0


def gait_title(summary):
    gait = summary.get("scene", {}).get("gait", {}).get("type", "unknown")
    return gait, {"alternate": "Alternate swimming", "synchronous": "Synchronous swimming"}.get(gait, f"Gait: {gait}")


def theory_options(summary):
    opts = summary.get("theory", {}).get("options", {})
    if not opts:
        return ""
    simplifications = []
    if opts.get("mass_matrix") != "urdf":
        simplifications.append(f"M_RB {opts['mass_matrix']}")
    if opts.get("kinematics") == "small_angle":
        simplifications.append("small-angle")
    if not opts.get("body_motion_feedback", True):
        simplifications.append("no body feedback")
    if not opts.get("hydrostatics", True):
        simplifications.append("no hydrostatics")
    if opts.get("point_masses"):
        simplifications.append("point masses")
    if opts.get("foot_force_at_centre"):
        simplifications.append("foot force at centre")
    return "theory at full fidelity" if not simplifications else "theory: " + ", ".join(simplifications)


# Below these spans a panel shows round-off (a symmetric gait keeps roll and yaw at 1e-12 deg):
# widen the axis rather than magnify it.
MIN_ANGLE_SPAN_DEG = 0.5
MIN_ERROR_SPAN_DEG = 0.01


def floor_span(ax, values_deg, min_span_deg):
    lo, hi = float(np.min(values_deg)), float(np.max(values_deg))
    if hi - lo < min_span_deg:
        mid = 0.5 * (lo + hi)
        ax.set_ylim(mid - min_span_deg, mid + min_span_deg)


def figure_legend(fig, ax):
    """One legend under the panels, so that it never hides data."""
    handles, labels = ax.get_legend_handles_labels()
    fig.legend(handles, labels, loc="lower center", ncol=len(handles), fontsize=9)
    fig.tight_layout(rect=(0, 0.04, 1, 1))


def settle_line(ax, settle_s):
    ax.axvline(settle_s, color="0.5", linewidth=0.8, linestyle=":", label=f"settle time ({settle_s:g} s)")


def plot_posture(run_dir, ref, th, summary):
    gait, title = gait_title(summary)
    settle_s = summary.get("settle_time_s", 10.0)
    fig, axes = plt.subplots(3, 1, sharex=True, figsize=(10, 8.5))
    for ax, (key, label) in zip(axes, ANGLES):
        ref_deg = np.degrees(ref[key])
        ax.plot(ref["t"], ref_deg, **REF_STYLE)
        values = [ref_deg]
        if th is not None:
            th_deg = np.degrees(th[key])
            ax.plot(th["t"], th_deg, **TH_STYLE)
            values.append(th_deg)
        settle_line(ax, settle_s)
        floor_span(ax, np.concatenate(values), MIN_ANGLE_SPAN_DEG)
        ax.set_ylabel(f"{label} (deg)")
        ax.grid(True, alpha=0.3)
    axes[-1].set_xlabel("Time (s)")
    sub = theory_options(summary)
    fig.suptitle(f"{title}: body posture" + (f" ({sub})" if sub else ""))
    figure_legend(fig, axes[0])
    out = os.path.join(run_dir, "posture.png")
    fig.savefig(out, dpi=120)
    plt.close(fig)
    return out


def plot_error(run_dir, ref, th, summary):
    gait, title = gait_title(summary)
    settle_s = summary.get("settle_time_s", 10.0)
    comparison = summary.get("comparison", {})
    n = min(len(ref["t"]), len(th["t"]))
    t = ref["t"][:n]
    fig, axes = plt.subplots(3, 1, sharex=True, figsize=(10, 8.5))
    for ax, (key, label) in zip(axes, ANGLES):
        err = wrap_deg(np.degrees(ref[key][:n] - th[key][:n]))
        ax.plot(t, err, color="#7b3294", linewidth=1.0, label="reference - theory")
        settle_line(ax, settle_s)
        ours = comparison.get("max_abs_error_deg", {}).get(key)
        paper = PAPER_MAX_ERROR_DEG.get(gait, {}).get(key)
        # Scale to our error so its shape shows; the paper's bound is drawn when it is on scale.
        span = max(float(np.max(np.abs(err))) if n else 0.0, MIN_ERROR_SPAN_DEG) * 1.3
        note = []
        if ours is not None:
            note.append(f"max |err| after {settle_s:g} s: {ours:.3g} deg")
        if paper is not None:
            if paper <= 2.0 * span:
                note.append(f"paper's max error after the transient: {paper:g} deg (dashed)")
                span = max(span, paper * 1.15)
                for sign in (1, -1):
                    ax.axhline(sign * paper, color="#008837", linewidth=0.9, linestyle="--",
                               label=f"paper's max error after the transient, \u00b1{paper:g} deg" if sign == 1 else None)
            else:
                note.append(f"paper's max error after the transient: {paper:g} deg (off scale)")
        ax.set_ylim(-span, span)
        if note:
            ax.set_title("; ".join(note), fontsize=9, loc="right")
        ax.set_ylabel(f"{label} error (deg)")
        ax.grid(True, alpha=0.3)
    axes[-1].set_xlabel("Time (s)")
    sub = theory_options(summary)
    fig.suptitle(f"{title}: posture error, reference - theory" + (f" ({sub})" if sub else ""))
    # Collect the legend entries of every panel (the paper's bound may be drawn in some only).
    entries = {}
    for ax in axes:
        for h, lab in zip(*ax.get_legend_handles_labels()):
            entries.setdefault(lab.split(",")[0] if lab.startswith("paper") else lab, (h, lab))
    fig.legend([h for h, _ in entries.values()], [lab.split(", \u00b1")[0] for _, lab in entries.values()],
               loc="lower center", ncol=len(entries), fontsize=9)
    fig.tight_layout(rect=(0, 0.04, 1, 1))
    out = os.path.join(run_dir, "posture_error.png")
    fig.savefig(out, dpi=120)
    plt.close(fig)
    return out


def plot_torques(run_dir, ref, th, summary, cycles=3):
    _, title = gait_title(summary)
    # The last few gait cycles, where the run is periodic: the torque's shape over a stroke shows.
    frequency = summary.get("scene", {}).get("gait", {}).get("frequency", 1.0)
    t_end = float(ref["t"][-1])
    t_start = max(0.0, t_end - cycles / frequency)
    fig, axes = plt.subplots(3, 2, sharex=True, figsize=(12, 8.5))
    for r, (joint, jlabel) in enumerate(HIND_JOINTS):
        for c, (side, slabel) in enumerate(SIDES):
            ax = axes[r][c]
            col = f"tau_{side}_{joint}_Nm"
            # The reference's first row precedes any applied torque; leave it out.
            keep = (ref["t"] >= t_start) & (np.arange(len(ref["t"])) > 0)
            if col in ref:
                ax.plot(ref["t"][keep], ref[col][keep], **REF_STYLE)
            if th is not None and col in th:
                keep_th = th["t"] >= t_start
                ax.plot(th["t"][keep_th], th[col][keep_th], **TH_STYLE)
            ax.set_title(f"{slabel}: {jlabel.lower()}", fontsize=10)
            ax.set_ylabel(f"{jlabel} torque (N m)")
            ax.grid(True, alpha=0.3)
    for c in range(2):
        axes[-1][c].set_xlabel("Time (s)")
    fig.suptitle(f"{title}: hind-leg joint torques, last {cycles} gait cycles "
                 f"(t = {t_start:.4g} to {t_end:.4g} s)")
    figure_legend(fig, axes[0][0])
    out = os.path.join(run_dir, "joint_torques.png")
    fig.savefig(out, dpi=120)
    plt.close(fig)
    return out


def plot_run(run_dir):
    ref_path = os.path.join(run_dir, "reference.csv")
    if not os.path.exists(ref_path):
        raise FileNotFoundError(f"{ref_path} does not exist: is {run_dir} a castor run folder?")
    ref = read_csv(ref_path)
    th_path = os.path.join(run_dir, "theory.csv")
    th = read_csv(th_path) if os.path.exists(th_path) else None
    summary_path = os.path.join(run_dir, "summary.json")
    summary = json.load(open(summary_path)) if os.path.exists(summary_path) else {}
    written = [plot_posture(run_dir, ref, th, summary)]
    if th is not None:
        written.append(plot_error(run_dir, ref, th, summary))
    written.append(plot_torques(run_dir, ref, th, summary))
    return written


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("run_dirs", nargs="+", help="output folders of castor run")
    args = parser.parse_args()
    status = 0
    for d in args.run_dirs:
        try:
            for path in plot_run(d):
                print(f"wrote {path}")
        except (OSError, ValueError) as e:
            print(f"plot_run.py: {d}: {e}", file=sys.stderr)
            status = 2
    return status


if __name__ == "__main__":
    sys.exit(main())
