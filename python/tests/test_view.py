# Tests castor.Renderer and castor view / castor.view (plugin/src/app/live_view.cpp, the live
# module's window): under a real X server (Xvfb, started here on a display it picks and stopped
# by its pid), a screenshot of the window equals the off-screen renderer's frame of the same
# instant, pixel for pixel; keys and mouse (sent with xdotool) pause, step, change the speed,
# orbit and reset the camera, take screenshots and close; without a display the viewer says so
# and exits 2.
import os
import subprocess
import time

import numpy as np
import pytest

import castor
from conftest import SOURCE_DIR

SETS = {"simulation.duration": 2.0, "analysis.settle_time": 1.0}


def png_rgb(path):
    import matplotlib.image

    return np.round(matplotlib.image.imread(str(path))[:, :, :3] * 255.0).astype(np.uint8)


@pytest.fixture(scope="module")
def xvfb():
    """An X server of our own: Xvfb chooses a free display and writes its number to a pipe."""
    read_fd, write_fd = os.pipe()
    proc = subprocess.Popen(["Xvfb", "-displayfd", str(write_fd), "-screen", "0", "1280x800x24", "-nolisten", "tcp"],
                            pass_fds=(write_fd,), stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    os.close(write_fd)
    number = b""
    deadline = time.monotonic() + 20
    while not number.endswith(b"\n") and time.monotonic() < deadline:
        chunk = os.read(read_fd, 16)
        if not chunk:
            break
        number += chunk
    os.close(read_fd)
    if not number.strip():
        proc.kill()
        pytest.fail("Xvfb did not start: " + proc.stderr.read().decode(errors="replace"))
    yield ":" + number.decode().strip()
    proc.terminate()
    proc.wait(timeout=10)


def scene():
    return castor.load_scene(SOURCE_DIR / "scenes" / "alternate.toml", set=SETS)


def offscreen_at(t, width, height, **kw):
    sim = castor.Simulation(scene())
    sim.run(until=t)
    return castor.Renderer(sim, width, height, **kw).render(), sim


def test_renderer_draws_the_simulation_as_it_is_now():
    sim = castor.Simulation(scene())
    r = castor.Renderer(sim, 320, 240)
    first = r.render()
    assert first.shape == (240, 320, 3) and first.dtype == np.uint8
    assert np.array_equal(first, r.render())  # the same state, the same picture
    sim.step(300)
    later = r.render()
    assert (later != first).any(axis=2).mean() > 0.01  # the robot moved, the HUD's time changed
    solo = castor.Simulation(scene(), theory=False)
    solo.step(300)
    no_ghost = castor.Renderer(solo, 320, 240).render()
    assert (no_ghost != later).any(axis=2).sum() > 0  # the theory's ghost and its HUD line are gone
    side = castor.Renderer(sim, 320, 240, camera="side").render()
    assert (side != later).any(axis=2).mean() > 0.2
    with pytest.raises(castor.InputError, match="even numbers"):
        castor.Renderer(sim, 321, 240)
    with pytest.raises(castor.InputError, match="camera"):
        castor.Renderer(sim, 320, 240, camera="drone")


def test_the_window_shows_the_offscreen_frame_of_the_same_instant(xvfb, castor_exe, tmp_path):
    shot = tmp_path / "window.png"
    env = dict(os.environ, DISPLAY=xvfb)
    r = subprocess.run([str(castor_exe), "view", "alternate", "--set", "simulation.duration=2", "--set",
                        "analysis.settle_time=1", "--width", "640", "--height", "480", "--speed", "4", "--pause-at", "0.7",
                        "--screenshot", str(shot), "--close"], env=env, capture_output=True, text=True, timeout=120,
                       cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    assert "wrote " + str(shot) in r.stdout and "t = 0.700 s" in r.stdout
    window = png_rgb(shot)
    expected, _ = offscreen_at(0.7, 640, 480)
    assert window.shape == expected.shape
    assert np.array_equal(window, expected)


def test_castor_view_steps_a_python_simulation_with_its_callbacks(xvfb, tmp_path, monkeypatch):
    monkeypatch.setenv("DISPLAY", xvfb)
    seen = []
    sim = castor.Simulation(scene(), observer=lambda t, s: seen.append(t), observer_rate_hz=10.0)
    shot = tmp_path / "py_window.png"
    castor.view(sim, width=480, height=320, camera="side", speed=4.0, pause_at=0.4, screenshot=shot, close=True)
    assert sim.t == pytest.approx(0.4) and sim.status == "running"
    assert seen == pytest.approx([0.0, 0.1, 0.2, 0.3, 0.4])
    expected = castor.Renderer(sim, 480, 320, camera="side").render()
    assert np.array_equal(png_rgb(shot), expected)


def test_without_a_display_the_viewer_says_so(castor_exe, tmp_path, monkeypatch):
    env = {k: v for k, v in os.environ.items() if k not in ("DISPLAY", "WAYLAND_DISPLAY")}
    r = subprocess.run([str(castor_exe), "view", "alternate"], env=env, capture_output=True, text=True, timeout=60)
    assert r.returncode == 2
    assert "cannot open a window" in r.stderr and "DISPLAY" in r.stderr and "xvfb-run" in r.stderr
    monkeypatch.delenv("DISPLAY", raising=False)
    monkeypatch.delenv("WAYLAND_DISPLAY", raising=False)
    with pytest.raises(castor.InputError, match="cannot open a window"):
        castor.view(castor.Simulation(scene()))
    r = subprocess.run([str(castor_exe), "view", "alternate", "--screenshot", "x.png"], env=env, capture_output=True, text=True)
    assert r.returncode == 2 and "--pause-at" in r.stderr


def window_title(env, wid):
    return subprocess.run(["xdotool", "getwindowname", wid], env=env, capture_output=True, text=True).stdout.strip()


def wait_for(predicate, what, timeout=20.0):
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        value = predicate()
        if value:
            return value
        time.sleep(0.05)
    pytest.fail("timed out waiting for " + what)


def test_keys_and_mouse_drive_the_window(xvfb, castor_exe, tmp_path):
    env = dict(os.environ, DISPLAY=xvfb)
    proc = subprocess.Popen([str(castor_exe), "view", "alternate", "--paused", "--width", "320", "--height", "240", *sum(
        (["--set", f"{k}={v}"] for k, v in SETS.items()), [])], env=env, cwd=tmp_path, stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True)
    try:
        def find():
            r = subprocess.run(["xdotool", "search", "--onlyvisible", "--name", "castor view"], env=env, capture_output=True,
                               text=True)
            return r.stdout.split()[0] if r.stdout.split() else None

        wid = wait_for(lambda: find() or (proc.poll() is not None and pytest.fail("castor view ended: " + proc.stderr.read())),
                       "the window")
        xdo = lambda *a: subprocess.run(["xdotool", *a], env=env, check=True)  # noqa: E731
        title = lambda: window_title(env, wid)  # noqa: E731
        wait_for(lambda: subprocess.run(["xdotool", "windowfocus", "--sync", wid], env=env, capture_output=True).returncode == 0,
                 "the window's focus")
        wait_for(lambda: "t = 0.000 s" in title() and "paused" in title() and "x1 " in title(), "the first frame")

        xdo("key", "Right", "Right", "Right")  # three internal steps
        wait_for(lambda: "t = 0.003 s" in title(), "three single steps")
        xdo("key", "minus", "minus", "minus")
        wait_for(lambda: "x0.25 " in title(), "the slowest speed")
        xdo("key", "plus", "plus", "plus", "plus", "plus")
        wait_for(lambda: "x4 " in title(), "the fastest speed")

        shot = tmp_path / "castor_view_t0.003s.png"
        xdo("key", "s")
        wait_for(shot.exists, "the screenshot")
        time.sleep(0.2)
        sim = castor.Simulation(scene())
        sim.step(3)
        follow = castor.Renderer(sim, 320, 240).render()
        assert np.array_equal(png_rgb(shot), follow)

        shot.unlink()
        xdo("mousemove", "--window", wid, "160", "120", "mousedown", "1", "mousemove", "--window", wid, "230", "150",
            "mouseup", "1")  # orbit
        time.sleep(0.3)
        xdo("key", "s")
        wait_for(shot.exists, "the orbited screenshot")
        time.sleep(0.2)
        assert (png_rgb(shot) != follow).any(axis=2).mean() > 0.2 and "t = 0.003 s" in title()  # paused all along

        shot.unlink()
        xdo("key", "r", "s")  # the scene's camera again
        wait_for(shot.exists, "the reset screenshot")
        time.sleep(0.2)
        assert np.array_equal(png_rgb(shot), follow)

        xdo("key", "space")
        wait_for(lambda: "running" in title() and "t = 0.003 s" not in title(), "running")
        xdo("key", "q")
        out, err = proc.communicate(timeout=30)
        assert proc.returncode == 0, err
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait()
