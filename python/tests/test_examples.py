# Runs tools/examples/python/*.py on short scenes: they work and say what they should.
import os
import re
import subprocess
import sys

from conftest import SOURCE_DIR

EXAMPLES = SOURCE_DIR / "tools" / "examples" / "python"


def run(script, *args):
    r = subprocess.run([sys.executable, str(EXAMPLES / script), *map(str, args)], capture_output=True, text=True,
                       env=dict(os.environ), timeout=300)
    assert r.returncode == 0, r.stderr
    return r.stdout


def test_run_and_plot(tmp_path):
    out = run("run_and_plot.py", SOURCE_DIR / "scenes" / "synchronous.toml", "--out", tmp_path,
              "--set", "simulation.duration=3", "--set", "analysis.settle_time=1")
    assert "posture_python.png" in out
    for f in ("reference.csv", "theory.csv", "summary.json", "posture_python.png"):
        assert (tmp_path / f).stat().st_size > 0


def test_frequency_sweep(tmp_path):
    out = run("frequency_sweep.py", SOURCE_DIR / "scenes" / "alternate.toml", "--out", tmp_path / "s.png",
              "--frequencies", "0.8,1.2", "--duration", "4")
    speeds = [float(m) for m in re.findall(r"u = ([0-9.]+) m/s", out)]
    assert len(speeds) == 2 and speeds[1] > speeds[0] > 0.0  # paddling faster swims faster
    assert (tmp_path / "s.png").stat().st_size > 0


def test_heading_loop_reaches_the_heading(tmp_path):
    # paper_body.toml: the robot whose heading a differential hip offset steers (the example's docstring).
    out = run("heading_loop.py", SOURCE_DIR / "scenes" / "paper_body.toml", "--heading", "20", "--duration", "16",
              "--out", tmp_path / "h.png")
    final = float(re.search(r"last 2 s: (-?[0-9.]+) deg", out).group(1))
    assert abs(final - 20.0) < 3.0, out
