# Tests python/castor/__init__.py's Scene and Simulation: dict access, variants, state, record,
# callbacks (a target offset moves the joints and the posture), Ctrl-C, and no leaks.
import gc
import json
import math
import os
import signal
import subprocess
import sys
import weakref

import numpy as np
import pytest

import castor
from conftest import SHORT


@pytest.fixture(scope="module")
def alternate():
    from conftest import SOURCE_DIR
    return castor.load_scene(SOURCE_DIR / "scenes" / "alternate.toml", set=SHORT)


def test_scene_reads_like_a_dict_and_makes_variants(alternate):
    assert alternate["gait"]["type"] == "alternate"
    assert alternate["gait.type"] == "alternate"
    assert alternate["simulation.duration"] == 2.0
    assert "gait.frequency" in alternate and "gait.nope" not in alternate
    assert set(alternate.keys()) == set(alternate.to_dict().keys())
    faster = alternate.with_(gait__frequency=1.25)
    assert faster["gait.frequency"] == 1.25 and alternate["gait.frequency"] == 1.0
    assert faster["simulation.duration"] == 2.0  # the base's overrides are kept
    sync = alternate.with_({"gait.type": "synchronous", "fluid.current": [0.05, 0.0, 0.0]})
    assert sync["gait.type"] == "synchronous" and sync["fluid.current"] == [0.05, 0.0, 0.0]
    assert alternate.dt == 0.001 and alternate.joint_names[2] == "left_hip"


def test_legs_are_named_and_joints_and_feet_assigned_to_them(alternate):
    # The beaver: two paddling hind legs; the forelimbs are held (no leg).
    assert alternate.leg_names == ["left", "right"]
    legs = dict(zip(alternate.joint_names, alternate.joint_legs))
    assert legs["left_hip"] == "left" and legs["right_ankle"] == "right"
    assert legs["left_fore_hip"] is None
    assert alternate.foot_legs == ["left", "right"]
    # The four-flipper test robot names its own legs, each with its phase.
    from conftest import SOURCE_DIR
    turtle = castor.load_scene(SOURCE_DIR / "tests" / "corpus" / "scenes" / "turtle.toml", set=SHORT)
    assert len(turtle.leg_names) == 4 and len(set(turtle.leg_names)) == 4
    assert set(l for l in turtle.joint_legs if l is not None) == set(turtle.leg_names)


def test_state_shapes_units_and_copies(alternate):
    sim = castor.Simulation(alternate)
    sim.step(137)
    assert sim.t == pytest.approx(0.137, abs=1e-12) and sim.steps_done == 137
    s = sim.state()
    n, f = len(sim.joint_names), len(sim.foot_names)
    for k in ("position_W_m", "posture_rad", "velocity_B_mps", "omega_B_radps"):
        assert s[k].shape == (3,) and s["theory_" + k].shape == (3,)
    for k in ("q_rad", "qd_radps", "tau_Nm", "target_offset_rad", "power_W"):
        assert s[k].shape == (n,)
    assert s["power_W"] == pytest.approx(s["tau_Nm"] * s["qd_radps"], rel=1e-12, abs=1e-15)
    # The shipped scenes mount an IMU and a depth sensor (beaver.toml's [sensors]).
    assert s["imu_gyro_radps"].shape == (3,) and s["imu_acc_mps2"].shape == (3,)
    assert isinstance(s["depth_m"], float)
    assert s["foot_drag_W_N"].shape == (f, 3) and s["foot_alpha_rad"].shape == (f,)
    # The reference and the theory agree closely at full fidelity (docs: errors of 0.01 deg).
    assert np.max(np.abs(s["posture_rad"] - s["theory_posture_rad"])) < math.radians(0.05)
    # The reference's joints follow the gait: the hip swings, the tracking error is tiny.
    before = s["q_rad"].copy()
    s["q_rad"][:] = 99.0  # a copy: the simulation is not touched
    sim.step(50)
    s2 = sim.state()
    assert not np.any(s2["q_rad"] == 99.0) and not np.allclose(s2["q_rad"], before)


def test_record_matches_state_at_the_samples(alternate):
    sim = castor.Simulation(alternate, theory=False)
    seen = []
    sim2 = castor.Simulation(alternate, theory=False, observer=lambda t, s: seen.append((t, s["posture_rad"][1])),
                             observer_rate_hz=100.0)
    rec = sim.run()
    sim2.run()
    assert len(rec["t"]) == 201 and rec.theory is None and "theory_roll" not in rec
    # The observer ran at every 100 Hz sample but the last (the run ended there), at the same states.
    assert len(seen) == 200
    for i in (0, 57, 199):
        assert seen[i][0] == pytest.approx(rec["t"][i], abs=1e-12)
        assert seen[i][1] == rec["pitch"][i]


def test_to_dataframe_when_pandas_is_there(alternate):
    rec = castor.Simulation(alternate, theory=False).run(until=0.5)
    try:
        import pandas  # noqa: F401
    except ImportError:
        with pytest.raises(ImportError, match="needs pandas"):
            rec.to_dataframe()
        return
    df = rec.to_dataframe()
    assert list(df.columns) == list(rec.keys()) and len(df) == 51


def test_controller_offset_moves_the_joint_and_the_posture(alternate):
    """A constant +0.15 rad offset on both hips, commanded by a 100 Hz callback: the hips follow
    it through the filter (within 1 % after 1 s at 5 Hz) and the posture changes measurably."""
    names = alternate.joint_names
    hips = [names.index("left_hip"), names.index("right_hip")]
    offset = np.zeros(len(names))
    offset[hips] = 0.15
    calls = []

    def controller(t, sensors):
        calls.append(t)
        return offset

    base = castor.Simulation(alternate, theory=False)
    ctrl = castor.Simulation(alternate, theory=False, controller=controller, controller_rate_hz=100.0)
    rb, rc = base.run(), ctrl.run()
    assert len(calls) == 200 and calls[1] == pytest.approx(0.01)
    s = ctrl.state()
    assert s["target_offset_rad"][hips] == pytest.approx([0.15, 0.15], rel=1e-2)
    assert s["target_offset_rad"][0] == 0.0
    late = rb["t"] > 1.0
    for name in ("left_hip", "right_hip"):
        dq = rc[f"q_{name}_rad"][late] - rb[f"q_{name}_rad"][late]
        assert dq == pytest.approx(np.full(dq.shape, 0.15), abs=3e-3)
    # Hips swept 0.15 rad further back change the body's pitch by far more than the tracking error.
    dpitch = np.max(np.abs(rc["pitch"] - rb["pitch"]))
    assert dpitch > math.radians(0.5), math.degrees(dpitch)
    # The offset entered smoothly, as the filter's step response c (1 - (1 + w t) e^(-w t)) with
    # w = 2 pi 5 Hz (continuous angle and rate; no jump at the first command): while it rises,
    # within the two runs' tracking errors (the 15 Hz drive lags the offset's 150 rad/s^2 start,
    # which its feed-forward meets with the body's acceleration of the step before) plus the
    # filter's lag: the command reaches the drive one step after the callback and the filter's
    # semi-implicit Euler at w dt = 0.03 trails by about half a step, 1.5 steps at the offset's
    # peak rate 0.15 w / e; to the drive's tracking error once it has settled.
    w = 2 * math.pi * 5.0
    t = rb["t"]
    expected = 0.15 * (1 - (1 + w * t) * np.exp(-w * t))
    dq = rc["q_left_hip_rad"] - rb["q_left_hip_rad"]
    tracking = base.summary()["reference"]["max_tracking_error_rad"] + ctrl.summary()["reference"]["max_tracking_error_rad"]
    assert tracking < 0.1 * 0.15, tracking  # the drive follows (measured 0.0079 rad): the bound below is tight
    lag = 1.5 * alternate.dt * 0.15 * w / math.e
    assert np.max(np.abs(dq - expected)) < tracking + lag, (np.max(np.abs(dq - expected)), tracking, lag)
    # Settled, the two runs' hips differ by their drives' errors on two different body motions
    # (measured 2.7e-4 rad on the robot with its hull's CFD damping, which swings more).
    assert np.max(np.abs(dq - expected)[t > 1.0]) < 5e-4


def test_controller_none_keeps_the_last_offsets(alternate):
    n = len(alternate.joint_names)
    sim = castor.Simulation(alternate, theory=False, controller=lambda t, s: None, controller_rate_hz=50.0)
    sim.set_joint_offsets(np.full(n, 0.05))
    sim.run(until=1.5)
    assert sim.state()["target_offset_rad"] == pytest.approx(np.full(n, 0.05), rel=2e-2)


def test_callback_exception_propagates_and_state_stays_usable(alternate):
    def bad(t, s):
        if t > 0.3:
            raise RuntimeError("controller broke")

    sim = castor.Simulation(alternate, theory=False, controller=bad, controller_rate_hz=10.0)
    with pytest.raises(RuntimeError, match="controller broke"):
        sim.run()
    assert sim.t == pytest.approx(0.3) and not sim.finished  # t = 0.30000000000000002 > 0.3
    assert np.all(np.isfinite(sim.state()["posture_rad"]))


CHILD = r"""
import json, sys, numpy as np, castor
sim = castor.Simulation(castor.load_scene(sys.argv[1], set={"simulation.duration": 400.0}), theory=True)
print("started", flush=True)
try:
    sim.run()
    print(json.dumps({"interrupted": False}))
except KeyboardInterrupt:
    t = sim.t
    s = sim.state()
    ok = bool(np.all(np.isfinite(s["posture_rad"]))) and abs(s["t"] - t) == 0.0
    steps = sim.steps_done
    sim.step(10)  # it goes on from where it stopped
    print(json.dumps({"interrupted": True, "t": t, "steps": steps, "ok": ok, "after": sim.t,
                      "status": sim.status}))
"""


def test_ctrl_c_interrupts_run_cleanly(scenes, tmp_path):
    env = dict(os.environ)
    p = subprocess.Popen([sys.executable, "-c", CHILD, str(scenes / "alternate.toml")], stdout=subprocess.PIPE,
                         stderr=subprocess.PIPE, text=True, env=env)
    try:
        assert p.stdout.readline().strip() == "started"
        import time
        time.sleep(0.7)
        os.kill(p.pid, signal.SIGINT)
        out, err = p.communicate(timeout=30)
    finally:
        if p.poll() is None:
            os.kill(p.pid, signal.SIGKILL)
            p.wait()
    assert p.returncode == 0, err
    r = json.loads(out.strip().splitlines()[-1])
    assert r["interrupted"] and r["ok"] and r["status"] == "running"
    assert 0.0 < r["t"] < 400.0
    assert r["steps"] == round(r["t"] / 0.001)
    assert r["after"] == pytest.approx(r["t"] + 0.010, abs=1e-9)


CHILD_RUN = r"""
import sys, castor
print("ready", flush=True)
try:
    castor.run(sys.argv[1], out=sys.argv[2], set={"simulation.duration": 2000.0}, theory=False)
except KeyboardInterrupt:
    print("interrupted", flush=True)
"""


def test_ctrl_c_in_castor_run_keeps_the_data_like_the_command_line(scenes, tmp_path):
    p = subprocess.Popen([sys.executable, "-c", CHILD_RUN, str(scenes / "alternate.toml"), str(tmp_path)],
                         stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        import time
        assert p.stdout.readline().strip() == "ready"
        time.sleep(3.0)  # the scene loads (about 0.5 s), then the run starts (about 40 s to its end)
        os.kill(p.pid, signal.SIGINT)
        out, err = p.communicate(timeout=30)
    finally:
        if p.poll() is None:
            os.kill(p.pid, signal.SIGKILL)
            p.wait()
    assert out.strip() == "interrupted", err
    summary = json.loads((tmp_path / "summary.json").read_text())
    assert summary["status"] == "interrupted" and summary["message"].startswith("interrupted at t = ")
    rows = (tmp_path / "reference.csv").read_text().splitlines()
    assert float(rows[-1].split(",")[0]) == pytest.approx(summary["simulated_time_s"])


def rss_kb():
    with open("/proc/self/statm") as f:
        return int(f.read().split()[1]) * os.sysconf("SC_PAGE_SIZE") // 1024


def test_no_leaks_or_cycles_over_1000_simulations(alternate):
    tiny = alternate.with_({"simulation.duration": 0.02, "analysis.settle_time": 0.0})
    gc.disable()
    try:
        def one(theory):
            sim = castor.Simulation(tiny, theory=theory, observer=lambda t, s: None, observer_rate_hz=500.0)
            rec = sim.run()
            sim.summary()
            ref = weakref.ref(sim)
            del sim
            assert ref() is None, "a Simulation outlived its last reference (a reference cycle)"
            return len(rec["t"])

        for _ in range(100):
            one(False)
        samples = [rss_kb()]
        for i in range(1000):
            assert one(theory=(i % 10 == 0)) == 3
            if i % 100 == 99:
                samples.append(rss_kb())
    finally:
        gc.enable()
    # A leak grows the RSS in every block of 100 simulations; the allocator's one-off growth (a
    # new heap segment, seen once as a 4.9 MB step in a whole-file run) shows in one block only,
    # so the median block is what is judged.
    steps = sorted(b - a for a, b in zip(samples, samples[1:]))
    median = steps[len(steps) // 2]
    assert median < 100, f"RSS grew {median} kB per 100 simulations (median of 10 blocks: {steps})"
    assert samples[-1] - samples[0] < 16384, f"RSS grew {samples[-1] - samples[0]} kB over 1,000 simulations"


def test_overrides_as_command_line_strings(scenes):
    a = castor.load_scene(scenes / "alternate.toml", set=["gait.frequency=1.2", "gait.type=synchronous",
                                                          "fluid.current=[0.1,0,0]"])
    b = castor.load_scene(scenes / "alternate.toml", set={"gait.frequency": 1.2, "gait.type": "synchronous",
                                                          "fluid.current": [0.1, 0, 0]})
    assert a.to_dict() == b.to_dict() and a["gait.type"] == "synchronous"
    assert eval(repr(a), {"castor": castor}).to_dict() == a.to_dict()
    with pytest.raises(castor.InputError, match="expected KEY=VALUE"):
        castor.load_scene(scenes / "alternate.toml", set=["gait.frequency"])
