#!/usr/bin/python3
"""Runs castor_bench (or reads its JSON), and writes the results table and scaling plots.

    benchmarks/report.py --bench build/default/benchmarks/castor_bench \
                         --castor build/default/tools/castor [--repetitions 5] [--min-time 0.5]
    benchmarks/report.py --json results.json [--castor ...]

Reads `castor_bench --benchmark_format=json` output, takes the median over repetitions of every
benchmark (CPU time per step and the steps-per-second counters), and
  - replaces the part of benchmarks/README.md between the results markers with a table of the
    medians, the ratios to BM_MuJoCoStep and BM_BareBulletStep of the same run, the plugin's share
    of a reference step, straight-line fits of the scaling benchmarks, and the machine;
  - writes benchmarks/plots/{links_per_leg,robots,blade_elements}.png (time per step against N,
    with the least-squares line through the points);
  - with --castor, runs `castor run` on the paper scenes and reports reference.real_time_factor
    from summary.json (the whole-run figure).
Needs numpy and matplotlib: Debian's /usr/bin/python3 has them.
"""

import argparse
import datetime
import json
import os
import platform
import re
import statistics
import subprocess
import sys
import tempfile
import time

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
BEGIN, END = "<!-- results:begin -->", "<!-- results:end -->"
TO_NS = {"ns": 1.0, "us": 1e3, "ms": 1e6, "s": 1e9}


def run_bench(bench, repetitions, min_time, out_path):
    # Repetitions are interleaved at random, so a stretch of load from other users of a shared
    # machine spreads over all benchmarks instead of falling on a few.
    cmd = [bench, "--benchmark_format=json", f"--benchmark_repetitions={repetitions}",
           "--benchmark_enable_random_interleaving=true",
           f"--benchmark_min_time={min_time}", f"--benchmark_out={out_path}", "--benchmark_out_format=json"]
    print("running:", " ".join(cmd), file=sys.stderr)
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)


def medians(doc):
    """name -> {cpu_ns, real_ns, counters..., n}: medians over the iteration runs of each benchmark."""
    runs = {}
    for b in doc["benchmarks"]:
        if b.get("run_type") != "iteration":
            continue
        if b.get("error_occurred"):
            raise SystemExit(f"{b['name']}: {b.get('error_message')}")
        runs.setdefault(b["run_name"], []).append(b)
    out = {}
    # A benchmark timed in wall time (UseRealTime, BM_RenderFrame) carries "/real_time" in its name;
    # it is tabulated under its plain name, with its wall time as the time per iteration.
    skip = {"name", "family_index", "per_family_instance_index", "run_name", "run_type", "repetitions",
            "repetition_index", "threads", "iterations", "time_unit", "label", "real_time", "cpu_time"}
    for name, rs in runs.items():
        scale = TO_NS[rs[0]["time_unit"]]
        wall = name.endswith("/real_time")
        t_key = "real_time" if wall else "cpu_time"
        m = {"cpu_ns": statistics.median(r[t_key] * scale for r in rs),
             "min_ns": min(r[t_key] * scale for r in rs), "wall": wall,
             "real_ns": statistics.median(r["real_time"] * scale for r in rs), "n": len(rs),
             "label": rs[0].get("label", "")}
        for key in rs[0]:
            if key not in skip and isinstance(rs[0][key], (int, float)):
                m[key] = statistics.median(r[key] for r in rs)
        out[name[:-len("/real_time")] if wall else name] = m
    return out


def family(res, prefix):
    """[(N, median cpu ns)] of the benchmarks prefix/N, sorted by N."""
    pts = []
    for name, m in res.items():
        mt = re.fullmatch(re.escape(prefix) + r"/(\d+)", name)
        if mt:
            pts.append((int(mt.group(1)), m["cpu_ns"]))
    return sorted(pts)


def linear_fit(pts):
    """Least squares t = a + b N; returns a, b and the largest relative deviation of a point."""
    n = np.array([p[0] for p in pts], float)
    t = np.array([p[1] for p in pts], float)
    b, a = np.polyfit(n, t, 1)
    dev = np.max(np.abs(t - (a + b * n)) / t)
    return a, b, dev


def plot(pts, title, xlabel, path, ir_pts=None):
    """Time per step against N (and instructions per step, when counted), with least-squares lines."""
    panels = [(pts, 1e3, "us per step (median CPU time)")]
    if ir_pts and len(ir_pts) >= 2:
        panels.append((ir_pts, 1e3, "thousand instructions per step (callgrind)"))
    fig, axes = plt.subplots(1, len(panels), figsize=(5.2 * len(panels), 3.8), dpi=110, squeeze=False)
    fits = []
    for ax, (p, scale, ylabel) in zip(axes[0], panels):
        a, b, dev = linear_fit(p)
        fits.append((a, b, dev))
        n = np.array([q[0] for q in p], float)
        t = np.array([q[1] for q in p], float) / scale
        ax.plot(n, t, "o", label="measured")
        xs = np.linspace(0, n.max() * 1.05, 50)
        ax.plot(xs, (a + b * xs) / scale, "-", label=f"{a / scale:.2f} + {b / scale:.3f} N (max dev {100 * dev:.1f} %)")
        ax.set_xlabel(xlabel)
        ax.set_ylabel(ylabel)
        ax.set_xlim(left=0)
        ax.set_ylim(bottom=0)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
    fig.suptitle(title)
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)
    return fits


def machine():
    model = "unknown"
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    model = line.split(":", 1)[1].strip()
                    break
    except OSError:
        pass
    return {"nproc": os.cpu_count(), "cpu": model, "kernel": platform.release(),
            "load": os.getloadavg() if hasattr(os, "getloadavg") else None}


def whole_run(castor, scene, tmp, video=False):
    """summary.json's reference figures, and the wall time of the whole command (scene loading,
    reference, theory, files and, with video, rendering and encoding)."""
    out = os.path.join(tmp, os.path.basename(scene).replace(".toml", "") + ("_video" if video else ""))
    start = time.perf_counter()
    subprocess.run([castor, "run", scene, "--out", out] + (["--video"] if video else []), check=True,
                   stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    command_s = time.perf_counter() - start
    with open(os.path.join(out, "summary.json")) as f:
        ref = json.load(f)["reference"]
    ref["command_s"] = command_s
    ref["video"] = video
    return ref


# Instructions per call, counted by callgrind: independent of the load of a shared machine.
# (benchmark, function timed per iteration, the benchmark function that calls it)
CALLGRIND = [
    ("BM_BareBulletStep", "castor::bench::SwimmerWorld::step()", "BM_BareBulletStep"),
    ("BM_ReferenceStep", "castor::reference::ReferenceSimulation::step()", "runReference"),
    ("BM_ReferenceStep_StepSimulation", "castor::bench::SwimmerWorld::stepSimulation()", "BM_ReferenceStep_StepSimulation"),
    ("BM_PluginForces", "castor::reference::Water::apply(double, double)", "BM_PluginForces"),
    ("BM_LinkStates", "castor::reference::BulletRobot::linkStates(", "BM_LinkStates"),
    ("BM_MuJoCoStep", "castor::bench::MuJoCoSwimmer::step()", "BM_MuJoCoStep"),
]


SCALING = [  # (family, function timed per iteration, caller)
    ("BM_ReferenceStep_LinksPerLeg", "castor::reference::ReferenceSimulation::step()", "runReference"),
    ("BM_ReferenceStep_Robots", "castor::bench::SwimmerWorld::step()", "BM_ReferenceStep_Robots"),
    ("BM_FootBladeElements", "castor::reference::ReferenceSimulation::step()", "runReference"),
]


def instructions(bench, tmp, names):
    """benchmark -> instructions per call of its timed function, from callgrind's caller tree."""
    out = {}
    jobs = list(CALLGRIND)
    for fam, func, caller in SCALING:
        jobs += [(n, func, caller) for n in sorted(names, key=lambda x: (len(x), x)) if n.startswith(fam + "/")]
    for name, func, caller in jobs:
        cg = os.path.join(tmp, name.replace("/", "_") + ".callgrind")
        r = subprocess.run(["valgrind", "--tool=callgrind", f"--callgrind-out-file={cg}", bench,
                            f"--benchmark_filter=^{name}$", "--benchmark_min_time=0.01"],
                           stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        if r.returncode != 0 or not os.path.exists(cg):
            print(f"callgrind {name}: valgrind failed (exit {r.returncode})", file=sys.stderr)
            continue
        tree = subprocess.run(["callgrind_annotate", "--inclusive=yes", "--tree=caller", cg],
                              capture_output=True, text=True).stdout.splitlines()
        for i, line in enumerate(tree):
            if "*  " in line and func in line.split("*  ", 1)[1]:
                for prev in reversed(tree[max(0, i - 20):i]):
                    mt = re.match(r"\s*([\d,]+) .*< .*" + re.escape(caller) + r".*\(([\d,]+)x\)", prev)
                    if mt:
                        ir, calls = (int(g.replace(",", "")) for g in mt.groups())
                        out[name] = ir / calls
                        break
                if name in out:
                    break
        print(f"callgrind {name}: {out.get(name, float('nan')):.0f} instructions per call", file=sys.stderr)
    return out


def fmt_rate(x):
    return f"{x / 1e6:.2f} M/s" if x >= 1e6 else f"{x / 1e3:.1f} k/s" if x >= 1e3 else f"{x:.0f} /s"


def table(res, doc, runs, plots, ir):
    ctx = doc["context"]
    mach = machine()
    rows = []
    mj = res.get("BM_MuJoCoStep")
    bare = res.get("BM_BareBulletStep")
    ref = res.get("BM_ReferenceStep")
    lines = []
    lines.append(f"Measured {ctx['date'][:16].replace('T', ' ')} UTC on `{ctx['host_name']}`: {mach['nproc']} CPUs "
                 f"({mach['cpu']}, {ctx['mhz_per_cpu']} MHz as Google Benchmark reads it), Linux {mach['kernel']}, "
                 f"load average at the start {', '.join(f'{x:.1f}' for x in ctx['load_avg'])}. "
                 f"Medians of {max(m['n'] for m in res.values())} repetitions; rates are per second of CPU time "
                 f"(the machine is shared, so wall time is less stable), except the renderer's, marked (wall): "
                 f"llvmpipe draws on threads of its own, so a frame is timed by the clock. Library build of Google Benchmark: "
                 f"{ctx.get('library_build_type', '?')} (Debian's; castor itself is RelWithDebInfo).")
    lines.append("")
    lines.append("| benchmark | CPU time per step (median) | fastest repetition | rate (median) | vs MuJoCo | vs bare Bullet | tracking from t = 0 (rad) | tracking swimming (rad) |")
    lines.append("|---|---:|---:|---:|---:|---:|---:|---:|")
    order = ["BM_BareBulletStep", "BM_ReferenceStep", "BM_ReferenceStep_StepSimulation", "BM_PluginForces", "BM_LinkStates",
             "BM_MuJoCoStep", "BM_TheoryStep", "BM_RenderFrame/640/480", "BM_RenderFrame/1280/720"]
    def key(name):
        base, _, arg = name.partition("/")
        return (base, int(arg) if arg.isdigit() else 0)
    names = [n for n in order if n in res] + sorted((n for n in res if n not in order), key=key)
    for name in names:
        m = res[name]
        rate_key = next((k for k in ("steps_per_s", "frames_per_s", "calls_per_s", "passes_per_s") if k in m), None)
        rate = fmt_rate(m[rate_key]) + " " + rate_key.split("_")[0] if rate_key else ""
        engine = rate_key == "steps_per_s" and not name.startswith("BM_TheoryStep")  # the theory is another model
        vs_mj = f"{mj['cpu_ns'] / m['cpu_ns']:.2f}x" if mj and engine else ""
        vs_bare = f"{bare['cpu_ns'] / m['cpu_ns']:.2f}x" if bare and engine else ""
        track = f"{m['tracking_rad']:.2e}" if "tracking_rad" in m else ""
        swim = f"{m['swim_tracking_rad']:.3e}" if "swim_tracking_rad" in m else ""
        t = m["cpu_ns"]
        def fmt_t(x):
            return f"{x / 1e6:.2f} ms" if x >= 1e6 else f"{x / 1e3:.2f} us" if x >= 1e3 else f"{x:.0f} ns"
        wall = " (wall)" if m.get("wall") else ""
        t_s, t_min_s = fmt_t(t) + wall, fmt_t(m["min_ns"]) + wall
        lines.append(f"| `{name}` | {t_s} | {t_min_s} | {rate} | {vs_mj} | {vs_bare} | {track} | {swim} |")
    lines.append("")
    lines.append("\"vs MuJoCo\" and \"vs bare Bullet\" are speed ratios (their CPU time per step divided by this "
                 "one's): above 1 is faster. Tracking is the largest joint error |q_d - q| over every step since "
                 "t = 0, start-up included (where it peaks, identically in both engines), and over one gait "
                 "cycle after the timed steps (swimming).")
    lines.append("")
    lines.append("Targets, from the same run:")
    lines.append("")
    if ref and mj:
        ok = ref["cpu_ns"] <= mj["cpu_ns"] and ref["tracking_rad"] <= 0.01
        lines.append(f"- reference step at least as fast as MuJoCo with tracking within 0.01 rad: "
                     f"{mj['cpu_ns'] / ref['cpu_ns']:.2f}x MuJoCo's rate, tracking {ref['tracking_rad']:.1e} rad "
                     f"(MuJoCo {mj['tracking_rad']:.1e} rad): **{'met' if ok else 'not met'}**")
    def share_of_step(label, names, sign=(1,)):
        """'label: x % of the CPU time (y % of the instructions)' for sum(sign * benchmark) over a reference step."""
        cpu = sum(k * res[n]["cpu_ns"] for k, n in zip(sign, names)) / ref["cpu_ns"]
        text = f"{label}: {100 * cpu:.1f} % of the CPU time"
        if ir and all(n in ir for n in names) and "BM_ReferenceStep" in ir:
            text += f" ({100 * sum(k * ir[n] for k, n in zip(sign, names)) / ir['BM_ReferenceStep']:.1f} % of the instructions)"
        return cpu, text

    if ref and "BM_PluginForces" in res:
        share, text = share_of_step("- plugin at most 5 % of a reference step", ["BM_PluginForces"])
        lines.append(text + f": **{'met' if share <= 0.05 else 'not met'}**")
        # The same cost seen from outside: what a step costs more with the plugin than without.
        if bare:
            lines.append(share_of_step("  - cross-check, BM_ReferenceStep - BM_BareBulletStep",
                                       ["BM_ReferenceStep", "BM_BareBulletStep"], (1, -1))[1])
        if "BM_LinkStates" in res:
            lines.append(share_of_step("  - the link-state pass the plugin shares with the drive (`BM_LinkStates`, "
                                       "once a step, in both steps)", ["BM_LinkStates"])[1])
        paper = ("BM_PluginForces_PaperForces", "BM_ReferenceStep_PaperForces")
        if all(n in res for n in paper):
            # The force set the target was set on: without the limb drag, the webs' added mass and the Munk moment.
            lines.append(f"  - with the paper's forces alone (`{paper[0]}` over `{paper[1]}`): "
                         f"{100 * res[paper[0]]['cpu_ns'] / res[paper[1]]['cpu_ns']:.1f} % of the CPU time; the limb drag, "
                         f"the webs' added mass and the Munk moment (docs/physics.md §4.6) add "
                         f"{(res['BM_PluginForces']['cpu_ns'] - res[paper[0]]['cpu_ns']):.0f} ns to the plugin")
    if "BM_TheoryStep" in res:
        r = res["BM_TheoryStep"].get("steps_per_s", 0)
        lines.append(f"- theory step at least 1,000,000 steps/s: {fmt_rate(r)}: **{'met' if r >= 1e6 else 'not met'}**")
    else:
        lines.append("- theory step at least 1,000,000 steps/s: not measured (`BM_TheoryStep` is not in this build)")
    if "BM_RenderFrame/640/480" in res:
        r = res["BM_RenderFrame/640/480"].get("frames_per_s", 0)
        lines.append(f"- rendering at least 300 frames/s at 640x480: {r:.0f} frames/s: **{'met' if r >= 300 else 'not met'}**")
    else:
        lines.append("- rendering at least 300 frames/s at 640x480: not measured (`BM_RenderFrame` is not in this build)")
    if "BM_SweepRun_TheoryOnly" in res:
        t_ms = res["BM_SweepRun_TheoryOnly"]["cpu_ns"] / 1e6
        lines.append(f"- a theory-only sweep run (`BM_SweepRun_TheoryOnly`, in this process, without the fork a sweep adds; "
                     f"`benchmarks/sweep_bench.sh` times whole sweeps) at most 36 ms of CPU, 10,000 gaits in 3 minutes on "
                     f"2 cores: {t_ms:.1f} ms, {360e3 / t_ms:,.0f} gaits in 3 minutes: **{'met' if t_ms <= 36 else 'not met'}**")
    for key, (title, fits) in plots.items():
        a, b, dev = fits[0]
        text = (f"- linear in {title}: t = {a / 1e3:.2f} us + {b / 1e3:.3f} us x N, largest deviation of a point "
                f"from the line {100 * dev:.0f} %")
        if len(fits) > 1:
            a, b, dev = fits[1]
            text += (f"; instructions {a:,.0f} + {b:,.0f} x N, largest deviation {100 * dev:.2f} %")
        lines.append(text + f" ([plot](plots/{key}.png))")
    if ir:
        lines.append("")
        lines.append("Instructions per call, counted by callgrind (`--callgrind`; independent of the machine's load, "
                     "so the steadiest comparison on a shared machine):")
        lines.append("")
        lines.append("| benchmark | instructions per call | vs MuJoCo | share of a reference step |")
        lines.append("|---|---:|---:|---:|")
        for name in ir:
            if "/" not in name:
                vs = f"{ir['BM_MuJoCoStep'] / ir[name]:.2f}x" if "BM_MuJoCoStep" in ir and name not in ("BM_PluginForces", "BM_LinkStates") else ""
                share = f"{100 * ir[name] / ir['BM_ReferenceStep']:.1f} %" if "BM_ReferenceStep" in ir else ""
                lines.append(f"| `{name}` | {ir[name]:,.0f} | {vs} | {share} |")
    if runs:
        lines.append("")
        lines.append("Whole runs (`castor run`: the reference, the theory, reference.csv, theory.csv and "
                     "summary.json; with `--video` also rendering and encoding video.mp4). The reference's "
                     "real-time factor is summary.json's (its stepping loop only); the whole command's is the "
                     "simulated time over the command's wall time:")
        lines.append("")
        lines.append("| scene | video | simulated | reference wall time | reference real-time factor | "
                     "whole command wall time | whole command real-time factor |")
        lines.append("|---|---|---:|---:|---:|---:|---:|")
        for (scene, video), r in runs.items():
            sim_s = r["real_time_factor"] * r["wall_time_s"]
            lines.append(f"| `{scene}` | {'yes' if video else 'no'} | {sim_s:.0f} s | {r['wall_time_s']:.2f} s | "
                         f"{r['real_time_factor']:.0f} | {r['command_s']:.2f} s | {sim_s / r['command_s']:.1f} |")
    lines.append("")
    for key in plots:
        lines.append(f"![{key}](plots/{key}.png)")
    return "\n".join(lines)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--json", help="existing castor_bench JSON output")
    ap.add_argument("--bench", help="castor_bench executable to run")
    ap.add_argument("--castor", help="castor executable, for the whole-run real-time factors")
    ap.add_argument("--repetitions", type=int, default=7)
    ap.add_argument("--min-time", type=float, default=0.3)
    ap.add_argument("--readme", default=os.path.join(HERE, "README.md"))
    ap.add_argument("--save-json", default=os.path.join(HERE, "results.json"),
                    help="keep the JSON of this run here (default benchmarks/results.json, the table's source)")
    ap.add_argument("--callgrind", action="store_true",
                    help="also count instructions per step under valgrind's callgrind (needs --bench; "
                         "about a minute per benchmark); the counts are kept in --instructions")
    ap.add_argument("--instructions", default=os.path.join(HERE, "instructions.json"),
                    help="instruction counts file (written with --callgrind, read with --reuse-instructions)")
    ap.add_argument("--reuse-instructions", action="store_true",
                    help="tabulate the counts of an earlier --callgrind run (they change only with the code)")
    args = ap.parse_args()
    if not args.json and not args.bench:
        ap.error("give --json or --bench")

    with tempfile.TemporaryDirectory() as tmp:
        path = args.json
        if not path:
            path = args.save_json or os.path.join(tmp, "results.json")
            run_bench(args.bench, args.repetitions, args.min_time, path)
        with open(path) as f:
            doc = json.load(f)
        ir = {}
        if args.callgrind and args.bench:
            ir = instructions(args.bench, tmp, medians(doc).keys())
            with open(args.instructions, "w") as f:
                json.dump(ir, f, indent=1, sort_keys=True)
        elif args.reuse_instructions:
            with open(args.instructions) as f:
                ir = json.load(f)
        runs = {}
        if args.castor:
            for scene in ("scenes/alternate.toml", "scenes/synchronous.toml"):
                for video in (False, True):
                    runs[(scene, video)] = whole_run(args.castor, os.path.join(ROOT, scene), tmp, video)

    res = medians(doc)
    os.makedirs(os.path.join(HERE, "plots"), exist_ok=True)
    plots = {}
    for key, prefix, title, xlabel in (
            ("links_per_leg", "BM_ReferenceStep_LinksPerLeg", "links per hind leg", "links per hind leg N"),
            ("robots", "BM_ReferenceStep_Robots", "robots per world", "robots in one world N"),
            ("blade_elements", "BM_FootBladeElements", "blade elements per foot", "blade elements per foot N")):
        pts = family(res, prefix)
        ir_pts = sorted((int(n.split("/")[1]), v) for n, v in ir.items() if n.startswith(prefix + "/"))
        if len(pts) >= 2:
            fits = plot(pts, f"{prefix}/N", xlabel, os.path.join(HERE, "plots", key + ".png"), ir_pts)
            plots[key] = (title, fits)

    text = table(res, doc, runs, plots, ir)
    with open(args.readme) as f:
        readme = f.read()
    if BEGIN not in readme or END not in readme:
        raise SystemExit(f"{args.readme} has no {BEGIN} ... {END} section")
    head, rest = readme.split(BEGIN, 1)
    _, tail = rest.split(END, 1)
    with open(args.readme, "w") as f:
        f.write(head + BEGIN + "\n" + text + "\n" + END + tail)
    print(text)


if __name__ == "__main__":
    main()
