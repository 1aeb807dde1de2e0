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
    sensors.png        the scene's sensors against time (when reference.csv has their columns):
                       gyro, accelerometer (sensor axes) and depth, reference and theory
    commands.png       when a controller ran (cmd_* columns): each channel of the gait
                       modulation it commanded against time (bounded, before the slew limit and
                       filter), reference and theory, with the stroke's posture under it

Like castor itself, it holds the folder's lock (flock on RUN_DIR/.castor.lock) while it works,
refuses a folder whose files do not match the record in summary.json (a folder that mixes two
runs: exit 2), writes each figure through a .partial name, and adds the figures to that record.
A write the system refuses exits 4 with the file and the reason.
"""
import argparse
import errno
import fcntl
import hashlib
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

ANGLES = (("roll", "Roll"), ("pitch", "Pitch"), ("yaw", "Yaw"))
PAPER_RESULTS = os.path.join("data", "paper", "published_results.json")
HIND_JOINTS = (("hip", "Hip"), ("knee", "Knee"), ("ankle", "Ankle"))
SIDES = (("left", "Left hind leg"), ("right", "Right hind leg"))
REF_STYLE = dict(color="#1f5fa8", linewidth=1.1, label="reference (Bullet multibody)")
TH_STYLE = dict(color="#d2691e", linewidth=1.1, linestyle="--", label="theory (Newton-Euler posture model)")


LOCK_NAME = ".castor.lock"
EXIT_INPUT, EXIT_WRITE_FAILED = 2, 4


class RunFolderError(ValueError):
    """The folder is not one whole run, or another process is writing it."""


def lock_folder(run_dir):
    """The folder's exclusive lock (the same flock castor run takes); released when the process ends."""
    path = os.path.join(run_dir, LOCK_NAME)
    fd = os.open(path, os.O_RDWR | os.O_CREAT | os.O_CLOEXEC, 0o644)
    try:
        fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
    except OSError as e:
        if e.errno not in (errno.EWOULDBLOCK, errno.EAGAIN):
            raise
        text = os.pread(fd, 4096, 0).decode(errors="replace").split("\n")
        os.close(fd)
        who = f"process {text[0]}" + (f" ({text[1]})" if len(text) > 1 and text[1] else "") if text[0] else "another process"
        raise RunFolderError(f"the folder is in use by {who}; wait for it to finish") from None
    os.ftruncate(fd, 0)
    os.pwrite(fd, f"{os.getpid()}\nplot_run.py {run_dir}\n".encode(), 0)
    return fd


def digest(path):
    h = hashlib.sha256()
    size = 0
    with open(path, "rb") as f:
        for block in iter(lambda: f.read(1 << 16), b""):
            h.update(block)
            size += len(block)
    return size, h.hexdigest()


def is_run_output(name):
    """The names castor writes into a run folder (castor::io::isRunOutputName)."""
    return (name in ("reference.csv", "theory.csv", "video.mp4", "posture.png", "posture_error.png", "joint_torques.png",
                     "sensors.png", "commands.png")
            or (name.startswith("video_t") and name.endswith("s.png")))


def check_run_folder(run_dir, summary):
    """Every file summary.json records is there with its size and SHA-256, and no other run's
    output lies beside them (the rule of castor check)."""
    files = summary.get("files")
    if not isinstance(files, dict) or not isinstance(summary.get("run_id"), str):
        raise RunFolderError("summary.json has no \"run_id\" and \"files\" (written by a castor that did not record its "
                             "files?); run the scene again")
    problems = []
    for name, rec in sorted(files.items()):
        path = os.path.join(run_dir, name)
        if "/" in name or not os.path.isfile(path):
            problems.append(f"{name}: missing")
            continue
        size, sha = digest(path)
        if size != rec.get("bytes"):
            problems.append(f"{name}: {size} bytes, the run wrote {rec.get('bytes')}")
        elif sha != rec.get("sha256"):
            problems.append(f"{name}: the content differs from what the run wrote")
    for name in sorted(os.listdir(run_dir)):
        if is_run_output(name) and name not in files and os.path.isfile(os.path.join(run_dir, name)):
            problems.append(f"{name}: not one of run {summary['run_id']}'s files (left by another run, or copied in)")
    if problems:
        raise RunFolderError(f"its files do not match its summary.json (run {summary['run_id']}), so it may mix two runs: "
                             + "; ".join(problems) + f" (castor check {run_dir})")


def write_figure(fig, run_dir, name):
    """Writes RUN_DIR/name through a .partial name and a rename, as castor writes its files, and
    closes the figure. Returns the path."""
    path = os.path.join(run_dir, name)
    partial = path + ".partial"
    fig.savefig(partial, dpi=120, format="png")
    os.replace(partial, path)
    plt.close(fig)
    return path


def simulator_handles(th):
    """Legend entries for the line styles: reference solid, theory dashed (if it ran)."""
    from matplotlib.lines import Line2D
    handles = [Line2D([], [], color="0.2", linewidth=1.1, label="reference (Bullet multibody)")]
    if th is not None:
        handles.append(Line2D([], [], color="0.2", linewidth=1.1, linestyle="--", label="theory (posture model)"))
    return handles


def record_files(run_dir, names):
    """Adds the figures to summary.json's record of the run's files."""
    summary_path = os.path.join(run_dir, "summary.json")
    with open(summary_path) as f:
        summary = json.load(f)
    for name in names:
        size, sha = digest(os.path.join(run_dir, name))
        summary["files"][name] = {"bytes": size, "sha256": sha}
    partial = summary_path + ".partial"
    with open(partial, "w") as f:
        f.write(json.dumps(summary, indent=2, ensure_ascii=False) + "\n")
    os.replace(partial, summary_path)


def read_csv(path):
    """Columns of a castor CSV as a dict of numpy arrays."""
    with open(path) as f:
        header = f.readline().strip().split(",")
    data = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)
    return {name: data[:, i] for i, name in enumerate(header)}


def wrap_deg(x):
    return (x + 180.0) % 360.0 - 180.0


def gait_title(summary):
    table = summary.get("scene", {}).get("gait", {})
    gait = table.get("type", "per_leg" if "legs" in table else "unknown")  # per_leg: the default with named legs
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
    return write_figure(fig, run_dir, "posture.png")


def paper_max_error_deg():
    """The paper's max |ADAMS - MATLAB| posture error after the transient per gait, deg (Chen et
    al., sec. 6, conclusion 1; physics.md 7), from castor's data, which castor run reads too:
    $CASTOR_DATA_DIR, else beside this script (installed: share/castor), else above it (tools/)."""
    here = os.path.dirname(os.path.abspath(__file__))
    places = [os.environ["CASTOR_DATA_DIR"]] if os.environ.get("CASTOR_DATA_DIR") else [here, os.path.dirname(here)]
    for folder in places:
        path = os.path.join(folder, PAPER_RESULTS)
        if os.path.isfile(path):
            with open(path) as f:
                table = json.load(f).get("max_posture_error_after_transient_deg")
            if not isinstance(table, dict):
                raise ValueError(f"{path}: max_posture_error_after_transient_deg: missing, expected a table of gaits")
            return table
    raise ValueError(f"the paper's published figures are not at {' or '.join(os.path.join(d, PAPER_RESULTS) for d in places)}")


def plot_error(run_dir, ref, th, summary):
    gait, title = gait_title(summary)
    settle_s = summary.get("settle_time_s", 10.0)
    comparison = summary.get("comparison", {})
    paper_figures = paper_max_error_deg().get(gait, {})
    n = min(len(ref["t"]), len(th["t"]))
    t = ref["t"][:n]
    fig, axes = plt.subplots(3, 1, sharex=True, figsize=(10, 8.5))
    for ax, (key, label) in zip(axes, ANGLES):
        err = wrap_deg(np.degrees(ref[key][:n] - th[key][:n]))
        ax.plot(t, err, color="#7b3294", linewidth=1.0, label="reference - theory")
        settle_line(ax, settle_s)
        ours = comparison.get("max_abs_error_deg", {}).get(key)
        paper = paper_figures.get(key)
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
    return write_figure(fig, run_dir, "posture_error.png")


def plot_torques(run_dir, ref, th, summary, cycles=3):
    _, title = gait_title(summary)
    # The last few gait cycles, where the run is periodic: the torque's shape over a stroke shows.
    frequency = summary.get("scene", {}).get("gait", {}).get("frequency", 1.0)
    t_end = float(ref["t"][-1])
    t_start = max(0.0, t_end - cycles / frequency)
    # The beaver's hind legs, hip to ankle down and left and right across; another robot's joints
    # (any legs) two to a row in the record's order.
    panels = [[(f"tau_{side}_{joint}_Nm", f"{slabel}: {jlabel.lower()}", f"{jlabel} torque (N m)") for side, slabel in SIDES]
              for joint, jlabel in HIND_JOINTS]
    which = "hind-leg joint"
    if not any(col in ref for row in panels for col, _, _ in row):
        which = "joint"
        joints = [c[len("tau_"):-len("_Nm")] for c in ref if c.startswith("tau_") and c.endswith("_Nm")]
        joints += [""] * (len(joints) % 2)
        panels = [[(f"tau_{j}_Nm", j, "torque (N m)") for j in joints[i:i + 2]] for i in range(0, len(joints), 2)]
        if not panels:
            panels = [[("", "no joints", "torque (N m)")] * 2]
    fig, axes = plt.subplots(len(panels), 2, sharex=True, figsize=(12, 8.5 * max(1, len(panels)) / 3), squeeze=False)
    for r, row in enumerate(panels):
        for c, (col, ptitle, ylabel) in enumerate(row):
            ax = axes[r][c]
            # The reference's first row precedes any applied torque; leave it out.
            keep = (ref["t"] >= t_start) & (np.arange(len(ref["t"])) > 0)
            if col in ref:
                ax.plot(ref["t"][keep], ref[col][keep], **REF_STYLE)
            if th is not None and col in th:
                keep_th = th["t"] >= t_start
                ax.plot(th["t"][keep_th], th[col][keep_th], **TH_STYLE)
            ax.set_title(ptitle, fontsize=10)
            ax.set_ylabel(ylabel)
            ax.grid(True, alpha=0.3)
    for c in range(2):
        axes[-1][c].set_xlabel("Time (s)")
    fig.suptitle(f"{title}: {which} torques, last {cycles} gait cycles "
                 f"(t = {t_start:.4g} to {t_end:.4g} s)")
    figure_legend(fig, axes[0][0])
    return write_figure(fig, run_dir, "joint_torques.png")


SENSOR_PANELS = [  # (columns, label, unit): the accelerometer's z axis, which carries +g, apart
    (("imu_gyro_x_radps", "imu_gyro_y_radps", "imu_gyro_z_radps"), "gyro", "rad/s"),
    (("imu_acc_x_mps2", "imu_acc_y_mps2"), "specific force x, y", "m/s\u00b2"),
    (("imu_acc_z_mps2",), "specific force z", "m/s\u00b2"),
    (("depth_m",), "depth", "m"),
]
AXIS_COLOURS = {"x": "#d7191c", "y": "#1a9641", "z": "#2c7bb6", "depth_m": "#1f5fa8"}


def has_sensors(ref):
    return any(cols[0] in ref for cols, _, _ in SENSOR_PANELS)


def plot_sensors(run_dir, ref, th, summary):
    """The sensors' readings as recorded (held between samples at each sensor's own rate)."""
    from matplotlib.lines import Line2D
    _, title = gait_title(summary)
    panels = [p for p in SENSOR_PANELS if p[0][0] in ref]
    fig, axes = plt.subplots(len(panels), 1, sharex=True, figsize=(10, 2.2 * len(panels) + 1.2), squeeze=False)
    axes = axes[:, 0]
    settle_s = summary.get("settle_time_s", 10.0)
    for ax, (cols, label, unit) in zip(axes, panels):
        for col in cols:
            colour = AXIS_COLOURS.get(col, AXIS_COLOURS[col.split("_")[2]] if col.startswith("imu_") else "k")
            ax.step(ref["t"], ref[col], where="post", color=colour, linewidth=0.9)
            if th is not None and col in th:
                ax.step(th["t"], th[col], where="post", color=colour, linewidth=0.9, linestyle="--", alpha=0.8)
        if cols == ("depth_m",):
            ax.invert_yaxis()  # deeper is down
        settle_line(ax, settle_s)
        ax.set_ylabel(f"{label} ({unit})", fontsize=9)
        ax.grid(True, alpha=0.3)
    axes[-1].set_xlabel("Time (s)")
    handles = simulator_handles(th)
    handles += [Line2D([], [], color=AXIS_COLOURS[a], linewidth=2, label=f"sensor {a} axis") for a in "xyz"]
    handles.append(Line2D([], [], color="0.5", linewidth=0.8, linestyle=":", label=f"settle time ({settle_s:g} s)"))
    fig.legend(handles=handles, loc="lower center", ncol=len(handles), fontsize=8)
    fig.suptitle(f"{title}: sensor readings (sensor axes, each held between its samples)")
    fig.tight_layout(rect=(0, 0.04, 1, 1))
    return write_figure(fig, run_dir, "sensors.png")


COMMAND_PANELS = [
    # (columns, label, unit, scale): what each channel of the gait modulation asked for; "{leg}"
    # stands for each leg of the run (the scene's leg names, left and right by default).
    (("cmd_amplitude_{leg}",), "amplitude scale", "\u2013", 1.0),
    (("cmd_hip_bias_{leg}_rad",), "hip offset bias", "deg", 180.0 / np.pi),
    (("cmd_phase_offset_rad",), "legs' phase offset", "deg", 180.0 / np.pi),
    (("cmd_frequency_hz",), "stroke frequency", "Hz", 1.0),
]
LEG_COLOURS = {"left": "#1a9641", "right": "#d7191c"}
OTHER_LEG_COLOURS = ("#1a9641", "#d7191c", "#fdae61", "#2b83ba", "#abdda4", "#5e3c99")


def command_legs(ref):
    """The legs the run's command columns name, in column order."""
    return [c[len("cmd_amplitude_"):] for c in ref if c.startswith("cmd_amplitude_")]


def leg_colour(legs, leg):
    return LEG_COLOURS[leg] if set(legs) <= set(LEG_COLOURS) else OTHER_LEG_COLOURS[legs.index(leg) % len(OTHER_LEG_COLOURS)]
POSTURE_COLOURS = ("#7b3294", "#e66101", "#2c7bb6")  # roll, pitch, yaw: apart from the legs' colours


def has_commands(ref):
    return "cmd_frequency_hz" in ref


def plot_commands(run_dir, ref, th, summary):
    """The controller's commands against time, and the period-averaged posture they act on."""
    from matplotlib.lines import Line2D
    _, title = gait_title(summary)
    scene = summary.get("scene", {})
    control = scene.get("control", {}) if isinstance(scene, dict) else {}
    kind = control.get("type", "controller") if isinstance(control, dict) else "controller"
    fig, axes = plt.subplots(len(COMMAND_PANELS) + 1, 1, sharex=True, figsize=(10, 2.0 * len(COMMAND_PANELS) + 3.2))
    settle_s = summary.get("settle_time_s", 10.0)
    legs = command_legs(ref)
    for ax, (patterns, label, unit, scale) in zip(axes, COMMAND_PANELS):
        cols = [(p.format(leg=leg), leg) for p in patterns for leg in legs] if "{leg}" in patterns[0] else \
            [(p, None) for p in patterns]
        for col, leg in cols:
            colour = leg_colour(legs, leg) if leg else "#1f5fa8"
            ax.step(ref["t"], ref[col] * scale, where="post", color=colour, linewidth=1.1)
            if th is not None and col in th:
                ax.step(th["t"], th[col] * scale, where="post", color=colour, linewidth=1.1, linestyle="--", alpha=0.8)
        settle_line(ax, settle_s)
        ax.set_ylabel(f"{label} ({unit})", fontsize=9)
        ax.grid(True, alpha=0.3)
    # The posture the commands act on, averaged over the last gait period (the stroke's own
    # swing averages out; what is left is what a controller corrects).
    ax = axes[-1]
    period_s = 1.0 / float(scene.get("gait", {}).get("frequency", 1.0)) if isinstance(scene, dict) else 1.0
    for (key, name), colour in zip(ANGLES, POSTURE_COLOURS):
        for data, style in ((ref, "-"), (th, "--")):
            if data is None:
                continue
            angle = np.unwrap(data[key]) if key == "yaw" else data[key]
            ax.plot(data["t"], np.degrees(period_mean(data["t"], angle, period_s)), color=colour, linestyle=style,
                    linewidth=1.0)
    settle_line(ax, settle_s)
    ax.set_ylabel("posture, mean over\nthe last period (deg)", fontsize=9)
    ax.grid(True, alpha=0.3)
    axes[-1].set_xlabel("Time (s)")
    handles = simulator_handles(th)
    handles += [Line2D([], [], color=leg_colour(legs, s), linewidth=2, label=f"{s} leg") for s in legs]
    handles += [Line2D([], [], color=c, linewidth=2, label=n) for (_, n), c in zip(ANGLES, POSTURE_COLOURS)]
    fig.legend(handles=handles, loc="lower center", ncol=len(handles), fontsize=8)
    fig.suptitle(f"{title}: {kind} commands (bounded; the gait follows them slew-limited and filtered)")
    fig.tight_layout(rect=(0, 0.04, 1, 1))
    return write_figure(fig, run_dir, "commands.png")


def period_mean(t, x, period_s):
    """Mean of x over the samples of the last period_s at each sample, the sample itself
    included (fewer at the start); tools/disturbance_metrics.py uses it too."""
    c = np.concatenate(([0.0], np.cumsum(x)))
    i = np.arange(len(x))
    lo = np.searchsorted(t, t - period_s + 1e-9, side="left")
    return (c[i + 1] - c[lo]) / (i + 1 - lo)


def plot_run(run_dir):
    if not os.path.isdir(run_dir):
        raise RunFolderError("the run folder does not exist")
    ref_path = os.path.join(run_dir, "reference.csv")
    summary_path = os.path.join(run_dir, "summary.json")
    if not os.path.exists(summary_path):
        raise RunFolderError("not a run folder: no summary.json (castor run SCENE --out DIR writes one)")
    if not os.path.exists(ref_path):
        raise RunFolderError(f"{ref_path} does not exist: the run has no data")
    lock = lock_folder(run_dir)
    try:
        with open(summary_path) as f:
            summary = json.load(f)
        check_run_folder(run_dir, summary)
        ref = read_csv(ref_path)
        th_path = os.path.join(run_dir, "theory.csv")
        th = read_csv(th_path) if os.path.exists(th_path) else None
        written = [plot_posture(run_dir, ref, th, summary)]
        if th is not None:
            written.append(plot_error(run_dir, ref, th, summary))
        written.append(plot_torques(run_dir, ref, th, summary))
        if has_sensors(ref):
            written.append(plot_sensors(run_dir, ref, th, summary))
        if has_commands(ref):
            written.append(plot_commands(run_dir, ref, th, summary))
        record_files(run_dir, [os.path.basename(p) for p in written])
    finally:
        os.close(lock)
    return written


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("run_dirs", nargs="+", help="output folders of castor run")
    parser.add_argument("--shown-as", metavar="DIR",
                        help="name the figures as in DIR (castor run --figures: the run's folder, not its staging folder)")
    args = parser.parse_args()
    if args.shown_as and len(args.run_dirs) != 1:
        parser.error("--shown-as takes one run folder")
    status = 0
    for d in args.run_dirs:
        try:
            for path in plot_run(d):
                print(f"wrote {os.path.join(args.shown_as, os.path.basename(path)) if args.shown_as else path}")
        except OSError as e:
            # The system refused a write (or a read): the file and its reason.
            where = f"'{e.filename}'" if e.filename else d
            print(f"plot_run.py: {d}: cannot write {where}: {e.strerror or e}", file=sys.stderr)
            status = max(status, EXIT_WRITE_FAILED)
        except ValueError as e:
            print(f"plot_run.py: {d}: {e}", file=sys.stderr)
            status = max(status, EXIT_INPUT)
    return status


if __name__ == "__main__":
    sys.exit(main())
