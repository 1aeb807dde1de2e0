# Tests castor's command line where it meets a user's habits: scenes by name from any folder,
# castor scenes, render --out into a folder that does not exist yet, the still a plain --video run
# writes, the figures named where they are published, a sweep on a machine that is no Slurm
# client, and plot_sweep.py's labels readable on every cell.
import importlib.util
import json
import os
import subprocess

import pytest

from conftest import SOURCE_DIR

SHORT = ["--set", "simulation.duration=2", "--set", "analysis.settle_time=1"]


def castor(exe, *args, cwd, env=None, timeout=300):
    return subprocess.run([str(exe), *map(str, args)], capture_output=True, text=True, cwd=cwd, env=env, timeout=timeout)


def test_scenes_by_name_from_any_folder(castor_exe, tmp_path):
    r = castor(castor_exe, "scenes", cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    assert f"in {SOURCE_DIR / 'scenes'}:" in r.stdout  # a build tree reads the source tree's
    names = [line.split()[0] for line in r.stdout.splitlines()[1:-1]]
    assert names == sorted(p.stem for p in (SOURCE_DIR / "scenes").glob("*.toml"))
    r = castor(castor_exe, "run", "synchronous", "--no-theory", "--out", "out", *SHORT, cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    summary = json.loads((tmp_path / "out" / "summary.json").read_text())
    assert summary["scene_file"] == str(SOURCE_DIR / "scenes" / "synchronous.toml")
    r = castor(castor_exe, "run", "synchronus", cwd=tmp_path)
    assert r.returncode == 2 and "synchronus" in r.stderr
    r = castor(castor_exe, "validate", "--only", "roll_decay", "--out", "v", cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    env = dict(os.environ, CASTOR_DATA_DIR=str(tmp_path / "nowhere"))
    r = castor(castor_exe, "scenes", cwd=tmp_path, env=env)
    assert r.returncode == 2 and "CASTOR_DATA_DIR" in r.stderr and "nowhere" in r.stderr


def test_video_still_render_out_and_figures_paths(castor_exe, tmp_path):
    r = castor(castor_exe, "run", "alternate", "--out", "run", "--video", "--figures", *SHORT, "--set", "render.width=320",
               "--set", "render.height=240", cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    assert (tmp_path / "run" / "video_t1.00s.png").is_file()  # a plain --video run: a still at the settle time
    assert "wrote run/video_t1.00s.png" in r.stdout
    assert "wrote run/posture.png" in r.stdout and ".incoming" not in r.stdout + r.stderr
    r = castor(castor_exe, "check", "run", cwd=tmp_path)  # the video, the still and the figures are all the run's
    assert r.returncode == 0, r.stdout + r.stderr
    recorded = json.loads((tmp_path / "run" / "summary.json").read_text())["files"]
    assert {"video.mp4", "video_t1.00s.png", "posture.png"} <= set(recorded)
    r = castor(castor_exe, "render", "run", "--out", tmp_path / "new" / "deeper" / "v.mp4", "--no-video", "--still", "0.5",
               "--width", "160", "--height", "120", cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    assert (tmp_path / "new" / "deeper" / "v_t0.50s.png").is_file()
    r = castor(castor_exe, "run", "alternate", "--out", "run2", "--video", "--still", "5", *SHORT, cwd=tmp_path)
    assert r.returncode == 2 and "--still" in r.stderr and "outside the run" in r.stderr
    assert not (tmp_path / "run2" / "summary.json").exists()  # refused before it ran
    r = castor(castor_exe, "run", "alternate", "--still", "1", *SHORT, cwd=tmp_path)
    assert r.returncode == 2 and "only used with --video" in r.stderr


def test_a_sweep_where_there_is_no_slurm_says_so(castor_exe, tmp_path):
    # An sbatch that fails as Debian's does on a machine without slurm.conf or DNS records.
    fake = tmp_path / "bin"
    fake.mkdir()
    (fake / "sbatch").write_text("#!/bin/sh\necho 'sbatch: error: resolve_ctls_from_dns_srv: res_nsearch error: Unknown host' >&2\n"
                                 "echo 'sbatch: error: fetch_config: DNS SRV lookup failed' >&2\nexit 1\n")
    (fake / "sbatch").chmod(0o755)
    env = dict(os.environ, PATH=f"{fake}:{os.environ['PATH']}", SLURM_CONF=str(tmp_path / "no_slurm.conf"))
    r = castor(castor_exe, "sweep", SOURCE_DIR / "sweeps" / "default_gait.toml", "--engine", "slurm", "--out", "sw",
               cwd=tmp_path, env=env)
    assert r.returncode == 2, r.stderr
    assert "no Slurm configuration" in r.stderr and "res_nsearch" in r.stderr and "internal error" not in r.stderr


def test_plot_sweep_labels_contrast_with_their_cells():
    spec = importlib.util.spec_from_file_location("plot_sweep", SOURCE_DIR / "tools" / "plot_sweep.py")
    plot_sweep = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(plot_sweep)
    import matplotlib

    viridis = matplotlib.colormaps["viridis"]
    assert plot_sweep.label_colour(viridis(1.0)) == "black"  # yellow
    assert plot_sweep.label_colour(viridis(0.0)) == "white"  # dark purple

    def luminance(rgb):
        lin = [c / 12.92 if c <= 0.04045 else ((c + 0.055) / 1.055) ** 2.4 for c in rgb]
        return 0.2126 * lin[0] + 0.7152 * lin[1] + 0.0722 * lin[2]

    for x in [i / 20 for i in range(21)]:  # the chosen colour always gives the better contrast, at least 4.5
        cell = luminance(viridis(x)[:3])
        ratios = {"black": (cell + 0.05) / 0.05, "white": 1.05 / (cell + 0.05)}
        chosen = plot_sweep.label_colour(viridis(x))
        assert ratios[chosen] == max(ratios.values()) and ratios[chosen] >= 4.5, (x, ratios)
