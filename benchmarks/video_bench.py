#!/usr/bin/env python3
"""The video pipeline against the renderer alone, in one run (benchmarks/README.md, "Rendering a video").

    benchmarks/video_bench.py --bench build/default/benchmarks/castor_bench --castor build/default/tools/castor

Runs, in turn, N times each (default 3): `castor_bench --benchmark_filter=^BM_RenderFrame/640/480/`
(one frame at a time: draw, rasterise, read back) and `castor run scenes/alternate.toml --video` at
640x480, 30 frames/s (40 s simulated, 1,200 frames, whole pipeline: drawing, read-back, colour
conversion, x264, the MP4), whose frames per second are the frames over the rendering's wall time
as the command reports it ("rendered in T s"). Prints the machine's load before and after
(`uptime`'s three figures), each measurement, the medians and their ratio, and the targets.
Interleaving the two keeps the ratio fair on a shared machine: both see about the same load.
"""
import argparse
import json
import os
import re
import statistics
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
RENDERED = re.compile(r"wrote .*video\.mp4 \((\d+) frames, rendered in ([\d.]+) s")


def load():
    return ", ".join(f"{x:.2f}" for x in os.getloadavg())


def render_frame(bench, min_time):
    out = subprocess.run([bench, "--benchmark_filter=^BM_RenderFrame/640/480/", f"--benchmark_min_time={min_time}",
                          "--benchmark_format=json"], check=True, capture_output=True, text=True).stdout
    return json.loads(out)["benchmarks"][0]["frames_per_s"]


def video_run(castor, tmp, k):
    out_dir = os.path.join(tmp, f"video_{k}")
    r = subprocess.run([castor, "run", os.path.join(ROOT, "scenes/alternate.toml"), "--out", out_dir, "--video", "--set",
                        "render.width=640", "--set", "render.height=480", "--set", "render.fps=30"],
                       check=True, capture_output=True, text=True)
    m = RENDERED.search(r.stdout + r.stderr)
    if not m:
        sys.exit("castor run --video did not report 'rendered in': " + (r.stdout + r.stderr)[-400:])
    frames, wall_s = int(m.group(1)), float(m.group(2))
    return frames / wall_s, frames, wall_s


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--bench", required=True, help="castor_bench executable")
    ap.add_argument("--castor", required=True, help="castor executable")
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--min-time", type=float, default=2.0, help="BM_RenderFrame's --benchmark_min_time, s")
    args = ap.parse_args()
    print(f"load average before: {load()}")
    frame_rates, video_rates = [], []
    with tempfile.TemporaryDirectory() as tmp:
        for k in range(args.repeats):
            frame_rates.append(render_frame(args.bench, args.min_time))
            print(f"BM_RenderFrame/640/480: {frame_rates[-1]:.0f} frames/s (load {load()})")
            rate, frames, wall_s = video_run(args.castor, tmp, k)
            video_rates.append(rate)
            print(f"castor run scenes/alternate.toml --video, 640x480: {frames} frames in {wall_s:.2f} s, "
                  f"{rate:.0f} frames/s (load {load()})")
    f, v = statistics.median(frame_rates), statistics.median(video_rates)
    print(f"load average after: {load()}")
    print(f"medians of {args.repeats}: BM_RenderFrame/640/480 {f:.0f} frames/s, the video {v:.0f} frames/s, "
          f"ratio {v / f:.2f}")
    print(f"- the video at least 190 frames/s: {v:.0f}: {'met' if v >= 190 else 'not met'}")
    print(f"- the video at least 0.57x BM_RenderFrame/640/480: {v / f:.2f}x: {'met' if v / f >= 0.57 else 'not met'}")
    print(f"- the video at least 265 frames/s: {v:.0f}: {'met' if v >= 265 else 'not met'}")


if __name__ == "__main__":
    main()
