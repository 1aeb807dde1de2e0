# Tests Simulation.reset, get_state/set_state and apply_wrench (python/src/castor_module.cpp):
# exact round trips, by comparing whole records and states bit for bit, and the push's physics
# against the impulse it must give.
import math

import numpy as np
import pytest

import castor
from conftest import SOURCE_DIR

SHORT = {"simulation.duration": 1.0, "analysis.settle_time": 0.5}


@pytest.fixture(scope="module")
def scene():
    return castor.load_scene(SOURCE_DIR / "scenes" / "alternate.toml", set=SHORT)


def same_arrays(a, b):
    assert a.keys() == b.keys()
    for k in a:
        assert np.array_equal(np.asarray(a[k]), np.asarray(b[k])), k


def test_reset_without_a_seed_runs_the_same_run_again(scene):
    sim = castor.Simulation(scene)
    first = sim.run()
    summary_inputs = sim.status
    sim.reset()
    assert sim.t == 0.0 and sim.steps_done == 0 and sim.status == "running"
    second = sim.run()
    same_arrays(first, second)
    assert summary_inputs == sim.status == "completed"


def test_reset_seed_reseeds_the_sensor_noise_only(scene):
    sim = castor.Simulation(scene, theory=False)
    a = sim.run()
    sim.reset(seed=12345)
    b = sim.run()
    sim.reset(seed=12345)
    c = sim.run()
    same_arrays(b, c)  # a seed fixes the run
    assert not np.array_equal(a["imu_gyro_x_radps"], b["imu_gyro_x_radps"])  # other noise
    assert np.array_equal(a["roll"], b["roll"]) and np.array_equal(a["tau_left_hip_Nm"], b["tau_left_hip_Nm"])
    with pytest.raises(ValueError, match="seed"):
        sim.reset(seed=-1)


def test_set_state_round_trips_bit_for_bit(scene):
    sim = castor.Simulation(scene, theory=False)
    n = len(sim.joint_names)
    sim.step(123)
    sim.set_joint_offsets(np.linspace(-0.05, 0.07, n))
    sim.apply_wrench("body", [0.3, -0.2, 0.1], [0.05, 0.02, 0.01])
    sim.step(77)
    state = sim.get_state()
    assert state.steps_done == 200 and state.inputs == 2 and state.t == pytest.approx(0.2)
    same_arrays(state.arrays, sim.state())

    # What follows the state: more inputs, then on to the end.
    def go_on(s):
        s.apply_wrench(0, [0.0, 0.5, 0.0])
        s.step(1)
        s.set_joint_offsets(np.linspace(0.04, -0.02, n))
        s.step(300)
        mid = s.state()
        return mid, s.run(), s.summary()

    mid1, rec1, sum1 = go_on(sim)
    sim.set_state(state)  # back in time: replayed from t = 0
    same_arrays(state.arrays, sim.state())
    mid2, rec2, sum2 = go_on(sim)
    same_arrays(mid1, mid2)
    same_arrays(rec1, rec2)
    for k in ("amplitude_deg", "mean_speed_mps", "max_tracking_error_rad"):
        assert sum1["reference"][k] == sum2["reference"][k]

    other = castor.Simulation(scene, theory=False)  # another Simulation of the same scene
    other.set_state(state)
    same_arrays(state.arrays, other.state())
    mid3, rec3, _ = go_on(other)
    same_arrays(mid1, mid3)
    same_arrays(rec1, rec3)


def test_set_state_with_the_theory_and_forward_in_time(scene):
    sim = castor.Simulation(scene)
    sim.step(50)
    early = sim.get_state()
    sim.step(250)
    late = sim.get_state()
    rec_late = sim.record()
    sim.set_state(early)
    same_arrays(early.arrays, sim.state())
    assert "theory_posture_rad" in sim.state()
    sim.set_state(late)  # forward along the same history: steps on
    same_arrays(late.arrays, sim.state())
    same_arrays(rec_late, sim.record())


def test_set_state_refuses_another_scene_and_ended_runs(scene):
    sim = castor.Simulation(scene, theory=False)
    sim.step(10)
    s = sim.get_state()
    with pytest.raises(ValueError, match="another scene"):
        castor.Simulation(scene.with_(gait__frequency=1.1), theory=False).set_state(s)
    with pytest.raises(ValueError, match="theory="):
        castor.Simulation(scene).set_state(s)
    sim.summary()  # ends the run
    ended = sim.get_state()
    with pytest.raises(ValueError, match="ended"):
        sim.set_state(ended)
    sim.set_state(s)  # an earlier state brings it back to life
    assert sim.status == "running" and sim.steps_done == 10
    with pytest.raises(TypeError):
        sim.set_state({"t": 0.0})


def test_apply_wrench_equals_the_scenes_tow_force():
    # The scene's body.tow_force is a force at the body's centre of mass in body axes, applied by
    # the hydrodynamics plugin before every step. The same force given by apply_wrench before
    # every step (turned into the world frame with the body's attitude at the step's start) must
    # move the robot the same way, to rounding; the joint drive sees neither (a wrench on the
    # root does not enter the joints' torques).
    tow_B = np.array([0.6, -0.35, 0.2])
    base = castor.load_scene(SOURCE_DIR / "scenes" / "alternate.toml", set={"simulation.duration": 0.5,
                                                                            "analysis.settle_time": 0.2})
    towed = castor.Simulation(base.with_({"body.tow_force": tow_B.tolist()}), theory=False)
    pushed = castor.Simulation(base, theory=False)
    free = castor.Simulation(base, theory=False)
    for _ in range(300):
        pushed.apply_wrench("body", rotation(pushed.state()["posture_rad"]) @ tow_B)
        pushed.step(1)
    towed.step(300)
    free.step(300)
    a, b, c = towed.state(), pushed.state(), free.state()
    for k in ("position_W_m", "posture_rad", "velocity_B_mps", "omega_B_radps", "q_rad", "tau_Nm"):
        assert np.allclose(a[k], b[k], rtol=1e-9, atol=1e-12), k
    assert np.linalg.norm(a["position_W_m"] - c["position_W_m"]) > 1e-3  # the tow did move it

    # One step only: a push then nothing differs from nothing by what that step's impulse gave.
    once = castor.Simulation(base, theory=False)
    once.apply_wrench("body", [5.0, 0.0, 0.0])
    once.step(1)
    v1 = once.state()["velocity_B_mps"][0]
    ref = castor.Simulation(base, theory=False)
    ref.step(1)
    assert v1 - ref.state()["velocity_B_mps"][0] > 0.5 * 5.0 * base.dt / 8.0  # at most ~8 kg with added mass
    # A force off the centre of mass turns the body; through it, it does not.
    turned = castor.Simulation(base, theory=False)
    p = turned.state()["position_W_m"]
    turned.apply_wrench("body", [0.0, 5.0, 0.0], p + np.array([0.2, 0.0, 0.0]))
    turned.step(1)
    assert turned.state()["omega_B_radps"][2] - ref.state()["omega_B_radps"][2] > 1e-3
    with pytest.raises(ValueError, match="no link 'nose'"):
        once.apply_wrench("nose", [1.0, 0.0, 0.0])
    with pytest.raises(ValueError, match="3 numbers"):
        once.apply_wrench(0, [1.0, 2.0])
    with pytest.raises(ValueError, match="link index 99"):
        once.apply_wrench(99, [1.0, 2.0, 3.0])


def rotation(rpy):
    r, p, y = rpy
    cr, sr, cp, sp, cy, sy = math.cos(r), math.sin(r), math.cos(p), math.sin(p), math.cos(y), math.sin(y)
    return np.array([[cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
                     [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
                     [-sp, cp * sr, cp * cr]])
