#!/usr/bin/env python3
"""Median wall and CPU time of each stretch of the video pipeline, from a CASTOR_STAGE_TRACE file.

    CASTOR_STAGE_TRACE=/tmp/trace.txt castor render RUN --width 640 --height 480 --out /tmp/v.mp4
    tools/stage_trace_summary.py /tmp/trace.txt

A stretch whose wall time is far above its CPU time is a wait. Frames from the middle 40 % of the
video only, away from the start-up and the drain.
"""
import statistics
import sys
from collections import defaultdict

STRETCHES = [
    ("draw_begin", "draw_end", "draw (OpenGL calls, llvmpipe's vertex work and binning)"),
    ("draw_end", "submitted", "queue the read-back (a GPU's), fence and flush"),
    ("fence_wait_begin", "fence_wait_end", "collect: wait for the frame's fence"),
    ("read_begin", "collected", "collect: read-back (llvmpipe: glReadPixels copies)"),
    ("slot_wait_begin", "slot_wait_end", "wait for a free frame slot of the writer"),
    ("convert_begin", "convert_end", "swscale"),
    ("encode_begin", "encode_end", "avcodec_send_frame and the packets out"),
]


def main(path):
    events = defaultdict(dict)  # frame -> event -> (wall ms, cpu ms)
    with open(path) as f:
        for line in f:
            wall, cpu, _thread, event, frame = line.split()
            events[int(frame)].setdefault(event, (int(wall) / 1e6, int(cpu) / 1e6))
    frames = sorted(events)
    if len(frames) < 10:
        sys.exit("too few frames in " + path)
    middle = frames[int(0.3 * len(frames)):int(0.7 * len(frames))]
    print(f"{'stretch':<60} {'wall ms':>8} {'CPU ms':>8}")
    for begin, end, what in STRETCHES:
        pairs = [(events[k][end][0] - events[k][begin][0], events[k][end][1] - events[k][begin][1])
                 for k in middle if begin in events[k] and end in events[k]]
        if pairs:
            print(f"{what:<60} {statistics.median(p[0] for p in pairs):8.3f} {statistics.median(p[1] for p in pairs):8.3f}")
    starts = [events[k]["draw_begin"][0] for k in middle if "draw_begin" in events[k]]
    if len(starts) > 1:
        period = (starts[-1] - starts[0]) / (len(starts) - 1)
        print(f"one frame every {period:.3f} ms: {1000 / period:.0f} frames/s")


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])
