#!/usr/bin/python3
"""Maps of a sweep's results.csv (castor sweep): heatmaps over two swept parameters, or line plots
over one, one panel per metric. Parameters not on an axis are fixed with --fix NAME=VALUE or
averaged over (said in the panel's title). Only completed and diverged runs are drawn.

  /usr/bin/python3 tools/plot_sweep.py RESULTS.csv --x PARAM [--y PARAM] [--group PARAM]
      [--metric COLUMN]... [--fix PARAM=VALUE]... [--out FILE.png]

Examples:
  tools/plot_sweep.py out/sweeps/gait_map/results.csv --x gait.phase_offset_deg --y gait.frequency
  tools/plot_sweep.py out/sweeps/gait_map/results.csv --x gait.frequency --group gait.phase_offset_deg
"""
import argparse
import csv
import math
import sys
from collections import defaultdict

DEFAULT_METRICS = ["ref_roll_pp_deg", "ref_pitch_pp_deg", "ref_yaw_pp_deg", "ref_mean_pitch_deg",
                   "ref_mean_speed_mps", "ref_mean_vertical_speed_mps"]
LABELS = {
    "ref_roll_pp_deg": "roll p-p (°)", "ref_pitch_pp_deg": "pitch p-p (°)", "ref_yaw_pp_deg": "yaw p-p (°)",
    "ref_mean_pitch_deg": "mean pitch (°)", "ref_mean_speed_mps": "forward speed u (m/s)",
    "ref_mean_vertical_speed_mps": "vertical speed (m/s)",
    "theory_roll_pp_deg": "theory roll p-p (°)", "theory_pitch_pp_deg": "theory pitch p-p (°)",
    "theory_yaw_pp_deg": "theory yaw p-p (°)", "err_max_pitch_deg": "max |ref − theory| pitch (°)",
}


def label_colour(rgba):
    """Black on light cells, white on dark ones: the cell's relative luminance (WCAG 2, sRGB) against
    the contrast either colour gives, so viridis's yellow end gets black labels."""
    def linear(c):
        return c / 12.92 if c <= 0.04045 else ((c + 0.055) / 1.055) ** 2.4

    r, g, b = (linear(c) for c in rgba[:3])
    lum = 0.2126 * r + 0.7152 * g + 0.0722 * b
    return "black" if (lum + 0.05) / 0.05 > 1.05 / (lum + 0.05) else "white"


def fail(msg):
    print(f"plot_sweep.py: {msg}", file=sys.stderr)
    sys.exit(2)


def number(text):
    try:
        return float(text)
    except ValueError:
        return None


def load(path):
    try:
        with open(path, newline="") as f:
            rows = list(csv.DictReader(f))
    except OSError as e:
        fail(f"{path}: {e.strerror}")
    if not rows:
        fail(f"{path}: no runs in the table")
    return rows


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("results")
    ap.add_argument("--x", required=True)
    ap.add_argument("--y")
    ap.add_argument("--group", help="line plots: one line per value of this parameter")
    ap.add_argument("--metric", action="append")
    ap.add_argument("--fix", action="append", default=[])
    ap.add_argument("--out")
    ap.add_argument("--title")
    a = ap.parse_args()

    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    rows = load(a.results)
    header = list(rows[0].keys())
    params = header[1:header.index("status")]
    for p in [a.x, a.y, a.group]:
        if p and p not in params:
            fail(f"{a.results}: '{p}' is not a swept parameter; expected one of {', '.join(params)}")
    metrics = a.metric or [m for m in DEFAULT_METRICS if m in header]
    for m in metrics:
        if m not in header:
            fail(f"{a.results}: no column '{m}'")
    fixed = {}
    for f in a.fix:
        k, _, v = f.partition("=")
        if k not in params or not v:
            fail(f"--fix {f}: expected PARAM=VALUE with one of {', '.join(params)}")
        fixed[k] = v
    rows = [r for r in rows if r["status"] in ("completed", "diverged")]
    rows = [r for r in rows if all(number(r[k]) == number(v) if number(v) is not None else r[k] == v for k, v in fixed.items())]
    if not rows:
        fail("no completed runs match the --fix values")
    axes_params = [p for p in (a.x, a.y, a.group) if p]
    averaged = [p for p in params if p not in axes_params and p not in fixed]
    note = ", ".join([f"{k} = {v}" for k, v in fixed.items()] +
                     [f"mean over {p}" for p in averaged if len({r[p] for r in rows}) > 1])

    def key(v):
        n = number(v)
        return (0, n) if n is not None else (1, v)

    xs = sorted({r[a.x] for r in rows}, key=key)
    n = len(metrics)
    cols = min(3, n)
    nrows = math.ceil(n / cols)
    fig, axs = plt.subplots(nrows, cols, figsize=(4.6 * cols, 3.7 * nrows), squeeze=False)
    for i, m in enumerate(metrics):
        ax = axs[i // cols][i % cols]
        cells = defaultdict(list)
        for r in rows:
            v = number(r[m])
            if v is not None:
                cells[(r[a.x], r[a.y] if a.y else r[a.group] if a.group else "")].append(v)
        if a.y:
            ys = sorted({r[a.y] for r in rows}, key=key)
            grid = [[(sum(cells[(x, y)]) / len(cells[(x, y)])) if cells[(x, y)] else float("nan") for x in xs] for y in ys]
            im = ax.imshow(grid, origin="lower", aspect="auto", cmap="viridis")
            ax.set_xticks(range(len(xs)), xs)
            ax.set_yticks(range(len(ys)), ys)
            ax.set_ylabel(a.y)
            for yi, row in enumerate(grid):
                for xi, v in enumerate(row):
                    if not math.isnan(v):
                        ax.text(xi, yi, "0" if abs(v) < 1e-9 else f"{v:.2g}", ha="center", va="center", fontsize=7,
                                color=label_colour(im.cmap(im.norm(v))))
            fig.colorbar(im, ax=ax)
        else:
            groups = sorted({g for (_, g) in cells}, key=key)
            for g in groups:
                pts = [(number(x) if number(x) is not None else j, sum(cells[(x, g)]) / len(cells[(x, g)]))
                       for j, x in enumerate(xs) if cells[(x, g)]]
                ax.plot([p[0] for p in pts], [p[1] for p in pts], marker="o", label=f"{a.group} = {g}" if a.group else None)
            if a.group:
                ax.legend(fontsize=7)
            ax.grid(alpha=0.3)
        ax.set_xlabel(a.x)
        ax.set_title(LABELS.get(m, m), fontsize=10)
    for j in range(n, nrows * cols):
        axs[j // cols][j % cols].axis("off")
    fig.suptitle((a.title or "castor sweep") + (f" ({note})" if note else ""), fontsize=10)
    fig.tight_layout()
    out = a.out or a.results.rsplit("/", 1)[0] + f"/map_{a.x}{'_' + a.y if a.y else ''}.png"
    fig.savefig(out, dpi=110)
    print(f"wrote {out}")


if __name__ == "__main__":
    main()
