"""castor.env.SwimEnv: posture holding as a Gymnasium environment.

The agent adds per-joint target offsets to the paddling gait (the reference's joint drive follows
them through its offset filter, see castor.Simulation) every ``control_period`` seconds and is
rewarded for holding the body level and on its initial heading. It follows Gymnasium's ``Env``
API (1.0): with gymnasium importable it subclasses ``gymnasium.Env`` with
``gymnasium.spaces.Box`` spaces, and ``import castor`` registers it as ``castor/Swim-v0``
(``gymnasium.make("castor/Swim-v0")``); without gymnasium (Debian 12 has none) the same class
stands alone, with Box-like spaces that have the same attributes.

- ``reset(seed=None, options=None) -> (obs, info)``: a new episode of the scene, started with roll
  and pitch drawn uniformly from +-``initial_tilt_deg`` by ``self.np_random``; a seed reseeds it
  (``numpy.random.Generator(PCG64(SeedSequence(seed)))``, as gymnasium does), None keeps drawing
  from it. That draw is the only randomness: the simulator is deterministic. ``options`` may give
  ``{"initial_rpy_deg": [roll, pitch]}`` instead of the draw.
- ``step(action) -> (obs, reward, terminated, truncated, info)``.
- ``action_space``: Box float64 (n_joints,), [-max_offset_rad, max_offset_rad] rad, one target
  offset per actuated joint in ``joint_names`` order (the forelimbs' too). An action of another
  shape or with NaN is refused (ValueError naming the shape expected) before anything else;
  values outside the bounds are clipped.
- ``observation_space``: Box float64 (9 + 2 n_joints + 2,): roll, pitch, yaw - yaw_0 (rad), u v w
  (m/s, body), p q r (rad/s, body), q (rad) and q-dot (rad/s) per joint, sin and cos of the gait
  phase 2 pi f t. Bounds -inf..inf but the phase's -1..1.
- reward, per control period: ``-(roll^2 + pitch^2 + (yaw - yaw_0)^2) / (0.1 rad)^2
  - action_cost * |a|^2 / max_offset_rad^2`` from the state at the period's end: 0 is perfect,
  -1 is a 0.1 rad (5.7 deg) tilt; the action term keeps offsets small.
- terminated: the reference diverged, or |roll| or |pitch| above ``max_tilt_deg``.
- truncated: ``episode_s`` of simulated time have passed.
- ``render_mode``: None or "rgb_array" (``metadata["render_modes"]``); ``render()`` then returns
  the off-screen renderer's picture of the present state, (height, width, 3) uint8
  (``castor.Renderer``), at ``metadata["render_fps"]`` = 1 / control_period.
- ``spec``: None unless made by ``gymnasium.make``, which sets it.
"""

import math

import numpy as np

import castor

try:  # optional: not among Debian 12's packages
    import gymnasium as _gym

    _Base = _gym.Env
except ImportError:  # pragma: no cover - depends on the machine
    _gym = None
    _Base = object


def _np_random(seed):
    """The generator gymnasium.utils.seeding.np_random(seed) makes, and its seed."""
    if seed is not None and not (isinstance(seed, (int, np.integer)) and seed >= 0):
        raise ValueError(f"SwimEnv.reset: seed must be a non-negative integer or None, not {seed!r}")
    seq = np.random.SeedSequence(None if seed is None else int(seed))
    return np.random.Generator(np.random.PCG64(seq)), seq.entropy


class _Box:
    """gymnasium.spaces.Box's attributes and methods, for a machine without gymnasium."""

    def __init__(self, low, high, dtype=np.float64):
        self.dtype = np.dtype(dtype)
        self.low = np.asarray(low, dtype=self.dtype)
        self.high = np.asarray(high, dtype=self.dtype)
        if self.low.shape != self.high.shape:
            raise ValueError("_Box: low and high differ in shape")
        self.shape = self.low.shape
        self.bounded_below = np.isfinite(self.low)
        self.bounded_above = np.isfinite(self.high)
        self._np_random = None

    @property
    def np_random(self):
        if self._np_random is None:
            self.seed()
        return self._np_random

    def seed(self, seed=None):
        self._np_random, entropy = _np_random(seed)
        return [entropy]

    def is_bounded(self, manner="both"):
        below, above = bool(np.all(self.bounded_below)), bool(np.all(self.bounded_above))
        return {"both": below and above, "below": below, "above": above}[manner]

    def sample(self):
        """Uniform where bounded on both sides, normal where unbounded, as gymnasium's Box."""
        r = self.np_random
        x = np.empty(self.shape, dtype=self.dtype)
        both = self.bounded_below & self.bounded_above
        x[both] = r.uniform(self.low[both], self.high[both])
        none = ~self.bounded_below & ~self.bounded_above
        x[none] = r.normal(size=int(none.sum()))
        low_only = self.bounded_below & ~self.bounded_above
        x[low_only] = self.low[low_only] + r.exponential(size=int(low_only.sum()))
        high_only = ~self.bounded_below & self.bounded_above
        x[high_only] = self.high[high_only] - r.exponential(size=int(high_only.sum()))
        return x

    def contains(self, x):
        x = np.asarray(x)
        return (x.shape == self.shape and np.can_cast(x.dtype, self.dtype) and bool(np.all(x >= self.low))
                and bool(np.all(x <= self.high)))

    __contains__ = contains

    def __repr__(self):
        return f"Box({self.low.min()}, {self.high.max()}, {self.shape}, {self.dtype})"


def _box(low, high):
    if _gym is not None:
        return _gym.spaces.Box(low=low, high=high, dtype=np.float64)
    return _Box(low, high)


class SwimEnv(_Base):
    """Hold the body level while paddling (see the module's help for spaces, reward and rendering)."""

    metadata = {"render_modes": ["rgb_array"], "render_fps": 20}
    render_mode = None
    spec = None

    def __init__(self, scene="alternate", episode_s=10.0, control_period=0.05, max_offset_rad=0.2,
                 initial_tilt_deg=5.0, max_tilt_deg=60.0, action_cost=0.01, offset_filter_hz=5.0,
                 render_mode=None, render_width=640, render_height=480):
        if render_mode is not None and render_mode not in self.metadata["render_modes"]:
            raise ValueError(f"SwimEnv: render_mode {render_mode!r} is not one of {self.metadata['render_modes']} or None")
        self._base = scene if isinstance(scene, castor.Scene) else castor.load_scene(scene)
        if not episode_s > 0 or not control_period > 0:
            raise ValueError("SwimEnv: episode_s and control_period must be > 0 s")
        self.control_steps = int(round(control_period / self._base.dt))
        if self.control_steps < 1 or abs(self.control_steps * self._base.dt - control_period) > 1e-9:
            raise ValueError(f"SwimEnv: control_period must be a whole number of steps of {self._base.dt} s")
        self.episode_s = float(episode_s)
        self.control_period = float(control_period)
        self.max_offset_rad = float(max_offset_rad)
        self.initial_tilt_deg = float(initial_tilt_deg)
        self.max_tilt_rad = math.radians(max_tilt_deg)
        self.action_cost = float(action_cost)
        self.offset_filter_hz = float(offset_filter_hz)
        self.render_mode = render_mode
        self.metadata = {"render_modes": ["rgb_array"], "render_fps": 1.0 / self.control_period}
        self._render_size = (int(render_width), int(render_height))
        self._renderer = None
        self.joint_names = self._base.joint_names
        n = len(self.joint_names)
        self.action_low = np.full(n, -self.max_offset_rad)
        self.action_high = np.full(n, self.max_offset_rad)
        m = 9 + 2 * n + 2
        self.observation_low = np.full(m, -np.inf)
        self.observation_high = np.full(m, np.inf)
        self.observation_low[-2:] = -1.0
        self.observation_high[-2:] = 1.0
        self.action_space = _box(self.action_low, self.action_high)
        self.observation_space = _box(self.observation_low, self.observation_high)
        self._frequency_hz = float(self._base["gait.frequency"])
        self.sim = None
        self._yaw0 = 0.0
        # The episode's scene: long enough, started level (reset sets the tilt).
        duration = max(self.episode_s, self._base.duration)
        self._episode_scene = self._base.with_({"simulation.duration": duration})
        if _gym is None:
            self._np_random = None

    if _gym is None:
        @property
        def np_random(self):
            """The environment's generator (numpy.random.Generator), seeded by reset(seed=...)."""
            if self._np_random is None:
                self._np_random, _ = _np_random(None)
            return self._np_random

        @np_random.setter
        def np_random(self, value):
            self._np_random = value

        @property
        def unwrapped(self):
            return self

    def _observe(self, s):
        rpy = s["posture_rad"]
        phase = 2.0 * math.pi * self._frequency_hz * s["t"]
        return np.concatenate([
            [rpy[0], rpy[1], rpy[2] - self._yaw0], s["velocity_B_mps"], s["omega_B_radps"], s["q_rad"], s["qd_radps"],
            [math.sin(phase), math.cos(phase)]]).astype(np.float64)

    def reset(self, seed=None, options=None):
        """A new episode; returns (observation, info)."""
        if _gym is not None:
            super().reset(seed=seed)
        elif seed is not None:
            self._np_random, _ = _np_random(seed)
        if options and "initial_rpy_deg" in options:
            roll, pitch = (float(v) for v in options["initial_rpy_deg"][:2])
        else:
            roll, pitch = (float(v) for v in self.np_random.uniform(-self.initial_tilt_deg, self.initial_tilt_deg, size=2))
        scene = self._episode_scene.with_({"robot.initial_rpy_deg": [roll, pitch, 0.0]})
        self.sim = castor.Simulation(scene, theory=False, offset_filter_hz=self.offset_filter_hz)
        self._renderer = None
        s = self.sim.state()
        self._yaw0 = float(s["posture_rad"][2])
        return self._observe(s), {"t": s["t"], "initial_rpy_deg": [roll, pitch, 0.0]}

    def step(self, action):
        """Applies the offsets for one control period; returns (obs, reward, terminated, truncated, info)."""
        a = np.asarray(action, dtype=np.float64)
        if a.shape != self.action_space.shape:
            raise ValueError(f"SwimEnv.step: the action has shape {a.shape}; expected {self.action_space.shape}, one target "
                             f"offset (rad) per joint of {self.joint_names}")
        if not np.all(np.isfinite(a)):
            raise ValueError("SwimEnv.step: the action has a NaN or infinite offset")
        if self.sim is None:
            raise RuntimeError("SwimEnv.step before reset()")
        a = np.clip(a, self.action_low, self.action_high)
        self.sim.set_joint_offsets(a)
        self.sim.step(self.control_steps)
        s = self.sim.state()
        rpy = s["posture_rad"]
        err = np.array([rpy[0], rpy[1], rpy[2] - self._yaw0])
        reward = -float(err @ err) / 0.1**2 - self.action_cost * float(a @ a) / self.max_offset_rad**2
        diverged = self.sim.status == "diverged"
        terminated = diverged or abs(rpy[0]) > self.max_tilt_rad or abs(rpy[1]) > self.max_tilt_rad
        truncated = not terminated and s["t"] >= self.episode_s - 0.5 * self._base.dt
        info = {"t": s["t"], "status": self.sim.status, "message": self.sim.message}
        return self._observe(s), float(reward), bool(terminated), bool(truncated), info

    def render(self):
        """render_mode "rgb_array": the present state as an (height, width, 3) uint8 array; None otherwise."""
        if self.render_mode is None:
            return None
        if self.sim is None:
            raise RuntimeError("SwimEnv.render before reset()")
        if self._renderer is None:
            self._renderer = castor.Renderer(self.sim, *self._render_size)
        return self._renderer.render()

    def close(self):
        self._renderer = None
        self.sim = None
