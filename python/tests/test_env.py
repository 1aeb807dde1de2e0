# Tests python/castor/env.py's SwimEnv: gymnasium's shape without gymnasium, determinism under a
# seed, the documented reward.
import math

import numpy as np
import pytest

import castor
from castor.env import SwimEnv


@pytest.fixture(scope="module")
def env_scene():
    from conftest import SOURCE_DIR
    return castor.load_scene(SOURCE_DIR / "scenes" / "alternate.toml")


def rollout(env, seed, actions):
    obs, info = env.reset(seed=seed)
    out = [obs]
    rewards = []
    for a in actions:
        obs, r, term, trunc, info = env.step(a)
        out.append(obs)
        rewards.append(r)
    return np.array(out), np.array(rewards), info, term, trunc


def test_step_is_deterministic_under_a_seed(env_scene):
    env = SwimEnv(env_scene, episode_s=0.5, control_period=0.05)
    n = len(env.joint_names)
    assert env.action_low.shape == (n,) and env.observation_low.shape == (9 + 2 * n + 2,)
    actions = np.random.default_rng(7).uniform(env.action_low, env.action_high, size=(10, n))
    o1, r1, info, term, trunc = rollout(env, 3, actions)
    o2, r2, _, _, _ = rollout(SwimEnv(env_scene, episode_s=0.5, control_period=0.05), 3, actions)
    assert np.array_equal(o1, o2) and np.array_equal(r1, r2)
    assert trunc and not term and info["t"] == pytest.approx(0.5)
    o3, _, _, _, _ = rollout(env, 4, actions)
    assert not np.array_equal(o1[0], o3[0])  # another seed, another initial tilt
    assert o1.shape == (11, 9 + 2 * n + 2) and np.all(np.abs(o1[:, -2:]) <= 1.0)


def test_reward_is_the_documented_posture_objective(env_scene):
    env = SwimEnv(env_scene, episode_s=1.0, control_period=0.1, initial_tilt_deg=4.0)
    obs, info = env.reset(seed=11)
    roll0, pitch0 = info["initial_rpy_deg"][:2]
    assert obs[0] == pytest.approx(math.radians(roll0), abs=1e-9)
    assert obs[1] == pytest.approx(math.radians(pitch0), abs=1e-9)
    a = np.full(len(env.joint_names), 0.5)  # clipped to max_offset_rad
    obs, r, term, trunc, info = env.step(a)
    err = obs[:3]
    expected = -float(err @ err) / 0.01 - 0.01 * len(a)
    assert r == pytest.approx(expected, rel=1e-12)
    assert env.sim.state()["target_offset_rad"][0] > 0.0


def test_spaces_without_gymnasium(env_scene):
    env = SwimEnv(env_scene, episode_s=0.2)
    a = env.action_space.sample()
    assert env.action_space.contains(a) and a.shape == env.action_low.shape
    with pytest.raises(RuntimeError, match="before reset"):
        env.step(a)


# Gymnasium's Env API (1.0), checked attribute by attribute without gymnasium (Debian 12 has
# none): what gymnasium.utils.env_checker.check_env looks at.
def test_gymnasium_api_contract(env_scene):
    env = SwimEnv(env_scene, episode_s=0.3, control_period=0.05)
    n = len(env.joint_names)
    a_space, o_space = env.action_space, env.observation_space
    assert a_space.shape == (n,) and o_space.shape == (9 + 2 * n + 2,)
    assert a_space.dtype == np.float64 and o_space.dtype == np.float64
    assert np.all(a_space.low == -env.max_offset_rad) and np.all(a_space.high == env.max_offset_rad)
    assert np.all(np.isinf(o_space.low[:-2])) and np.all(o_space.low[-2:] == -1.0) and np.all(o_space.high[-2:] == 1.0)
    assert a_space.is_bounded() and not o_space.is_bounded()
    assert env.metadata["render_modes"] == ["rgb_array"] and env.metadata["render_fps"] == pytest.approx(20.0)
    assert env.render_mode is None and env.render() is None and env.spec is None and env.unwrapped is env

    obs, info = env.reset(seed=42)
    assert isinstance(obs, np.ndarray) and obs.dtype == np.float64 and o_space.contains(obs) and isinstance(info, dict)
    assert isinstance(env.np_random, np.random.Generator)
    draw = np.random.Generator(np.random.PCG64(np.random.SeedSequence(42))).uniform(-5.0, 5.0, size=2)
    assert info["initial_rpy_deg"][:2] == pytest.approx(list(draw), abs=0)  # gymnasium's seeding, exactly
    obs2, _ = env.reset()  # no seed: the generator goes on, another tilt
    assert not np.array_equal(obs, obs2)
    obs3, _ = env.reset(seed=42)
    assert np.array_equal(obs, obs3)
    a_space.seed(3)
    action = a_space.sample()
    assert a_space.contains(action) and action.dtype == np.float64
    out = env.step(action)
    assert len(out) == 5
    obs, reward, terminated, truncated, info = out
    assert o_space.contains(obs) and type(reward) is float and type(terminated) is bool and type(truncated) is bool
    assert isinstance(info, dict) and info["status"] == "running"
    obs, _ = env.reset(options={"initial_rpy_deg": [2.0, -3.0]})
    assert obs[0] == pytest.approx(math.radians(2.0), abs=1e-12) and obs[1] == pytest.approx(math.radians(-3.0), abs=1e-12)


def test_a_wrongly_shaped_action_is_refused_before_anything_else(env_scene):
    env = SwimEnv(env_scene, episode_s=0.2)
    n = len(env.joint_names)
    for bad in (np.zeros(n + 1), np.zeros((1, n)), np.zeros(2), 0.1):
        with pytest.raises(ValueError, match=rf"the action has shape .*expected \({n},\)"):
            env.step(bad)  # even before reset(): the shape is checked first
    env.reset(seed=0)
    with pytest.raises(ValueError, match="NaN"):
        env.step(np.full(n, np.nan))
    with pytest.raises(ValueError, match="render_mode 'human'"):
        SwimEnv(env_scene, render_mode="human")


def test_registration_with_gymnasium(monkeypatch):
    # A stand-in for gymnasium's registry (gymnasium itself is not on Debian 12): import castor
    # registers castor/Swim-v0 with the entry point gymnasium.make would call.
    import types

    registered = {}
    fake = types.ModuleType("gymnasium")
    fake.registry = registered
    fake.register = lambda id, entry_point, **kw: registered.__setitem__(id, entry_point)
    monkeypatch.setitem(__import__("sys").modules, "gymnasium", fake)
    assert castor._register_with_gymnasium()
    assert registered == {"castor/Swim-v0": "castor.env:SwimEnv"}
    module, name = registered["castor/Swim-v0"].split(":")
    assert getattr(__import__(module, fromlist=[name]), name) is SwimEnv


def test_rgb_array_rendering(env_scene):
    env = SwimEnv(env_scene, episode_s=0.2, render_mode="rgb_array", render_width=160, render_height=120)
    assert env.metadata["render_modes"] == ["rgb_array"] and env.render_mode == "rgb_array"
    env.reset(seed=5)
    first = env.render()
    assert isinstance(first, np.ndarray) and first.shape == (120, 160, 3) and first.dtype == np.uint8
    env.step(np.zeros(len(env.joint_names)))
    assert (env.render() != first).any()  # the picture follows the episode
    expected = castor.Renderer(env.sim, 160, 120).render()
    assert np.array_equal(env.render(), expected)
    env.close()
