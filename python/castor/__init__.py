"""castor: swimming posture dynamics of a beaver-like paddling robot, from Python.

The same pipeline as the command line (``castor run``): a Bullet reference simulation and the
paper's analytic posture model ("theory") stepping in lockstep, sampled at the scene's output
rate, compared online and summarised.

    import castor
    scene = castor.load_scene("scenes/alternate.toml", set={"gait.frequency": 1.2})
    sim = castor.Simulation(scene)           # reference and theory
    rec = sim.run()                          # dict of numpy arrays (reference.csv's columns, theory_*)
    sim.summary()["reference"]["amplitude_deg"]
    sim.write("out/alternate")               # the files `castor run` writes, byte for byte

Units are SI and angles radians throughout (degrees only in the summary, as in summary.json).
Every array returned is a fresh copy that numpy owns: none aliases the simulation's memory, so
it stays valid after further steps and after the Simulation is gone.

Bad input raises ``castor.InputError`` (a ValueError) with the message the command line prints.
"""

import json as _json
import math as _math
import os as _os

from . import _castor
from ._castor import InputError, data_dir, has_render, scene_path

__all__ = ["InputError", "Scene", "load_scene", "Simulation", "State", "Record", "Renderer", "view", "run", "has_render",
           "data_dir", "scene_path", "scenes"]


def scenes():
    """The shipped scenes as {name: path} (``castor scenes`` on the command line), from data_dir()."""
    return {name: path for name, path, _ in _castor._shipped_scenes()}


def _toml_value(key, value):
    """A Python value as TOML text for an override (what `--set key=VALUE` would read)."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, int):
        return str(value)
    if isinstance(value, float):
        if _math.isnan(value):
            return "nan"
        if _math.isinf(value):
            return "inf" if value > 0 else "-inf"
        return repr(value)
    if isinstance(value, str):
        return _json.dumps(value)  # a TOML basic string
    if isinstance(value, (list, tuple)):
        return "[" + ", ".join(_toml_value(key, v) for v in value) + "]"
    try:  # numpy scalars and arrays
        import numpy as np

        if isinstance(value, np.ndarray):
            return _toml_value(key, value.tolist())
        if isinstance(value, np.generic):
            return _toml_value(key, value.item())
    except ImportError:  # pragma: no cover
        pass
    raise InputError(f"--set {key}: a {type(value).__name__} is not a scene value; expected a number, a bool, a string or a list")


def _override_texts(overrides):
    """{key: TOML text} from {key: Python value} or from ["key=VALUE", ...] as `--set` takes them."""
    if overrides is None:
        return {}
    if isinstance(overrides, str):
        overrides = [overrides]
    if isinstance(overrides, (list, tuple)):
        texts = {}
        for item in overrides:
            if not isinstance(item, str) or "=" not in item:
                raise InputError(f"--set {item}: expected KEY=VALUE, e.g. gait.frequency=1.2")
            key, value = item.split("=", 1)
            texts[key.strip()] = value.strip()
        return texts
    texts = {}
    for key, value in dict(overrides).items():
        if not isinstance(key, str):
            raise InputError(f"--set: key {key!r} is not a string; expected a dotted scene key such as 'gait.frequency'")
        texts[key] = _toml_value(key, value)
    return texts


class Scene:
    """A loaded and validated scene: its keys after the overrides, read like a nested dict.

    ``scene["gait"]["frequency"]`` or ``scene["gait.frequency"]``; ``dict(scene)``,
    ``scene.keys()``, ``scene.to_dict()``. Variants: ``scene.with_({"gait.frequency": 1.3})`` or
    ``scene.with_(gait__frequency=1.3)`` (``__`` stands for the dot) reloads the scene file with
    these overrides on top of this scene's own.
    """

    def __init__(self, native, path, override_texts):
        self._native = native
        self._path = path
        self._overrides = dict(override_texts)
        self._dict = _json.loads(native.as_run_json)

    @property
    def path(self):
        """The scene file."""
        return self._path

    @property
    def overrides(self):
        """The overrides this scene was loaded with, {dotted key: value as TOML text}."""
        return dict(self._overrides)

    dt = property(lambda self: self._native.dt, doc="Internal time step, s.")
    duration = property(lambda self: self._native.duration, doc="Simulated duration, s.")
    sample_rate_hz = property(lambda self: self._native.sample_rate_hz, doc="Output sample rate, Hz.")
    settle_time = property(lambda self: self._native.settle_time, doc="Start-up time left out of the statistics, s.")
    joint_names = property(lambda self: list(self._native.joint_names), doc="Actuated joints, in the robot's order.")
    foot_names = property(lambda self: list(self._native.foot_names), doc="Webbed feet (URDF link names).")
    leg_names = property(lambda self: list(self._native.leg_names),
                         doc="The paddling legs: [gait.legs.NAME] in file order, else left and right.")
    joint_legs = property(lambda self: list(self._native.joint_legs),
                          doc="Per joint (joint_names order), the leg whose phase moves it; None if held.")
    foot_legs = property(lambda self: list(self._native.foot_legs),
                         doc="Per foot (foot_names order), the leg whose web schedule it follows.")

    def to_dict(self):
        """The scene table after overrides (summary.json's "scene"), as a new nested dict."""
        return _json.loads(self._native.as_run_json)

    def __getitem__(self, key):
        if key in self._dict:
            return self._dict[key]
        node = self._dict
        for part in key.split("."):
            if not isinstance(node, dict) or part not in node:
                raise KeyError(key)
            node = node[part]
        return node

    def __contains__(self, key):
        try:
            self[key]
            return True
        except KeyError:
            return False

    def get(self, key, default=None):
        return self[key] if key in self else default

    def keys(self):
        return self._dict.keys()

    def items(self):
        return self._dict.items()

    def values(self):
        return self._dict.values()

    def __iter__(self):
        return iter(self._dict)

    def __len__(self):
        return len(self._dict)

    def with_(self, overrides=None, **kw):
        """A variant of this scene: the file reloaded with these overrides on top of this one's.

        A shorter run needs a shorter settle time as well: the statistics leave out the first
        ``analysis.settle_time`` seconds (10 s in the shipped scenes) and a duration not longer
        than it is refused, so ``scene.with_(simulation__duration=5, analysis__settle_time=2)``.
        """
        merged = dict(self._overrides)
        merged.update(_override_texts(overrides))
        merged.update(_override_texts({k.replace("__", "."): v for k, v in kw.items()}))
        return _load(self._path, merged)

    def __repr__(self):
        o = f", set={[f'{k}={v}' for k, v in self._overrides.items()]!r}" if self._overrides else ""
        return f"castor.load_scene({self._path!r}{o})"


def load_scene(path, set=None):  # noqa: A002 (the command line's word)
    """Loads and validates a scene file (TOML), with overrides as ``castor run --set`` takes them.

    ``path``: a scene file, or the name of a shipped scene ("alternate", see ``scenes()``) where
    no such file exists, as the command line takes it.

    ``set``: {dotted key: value}, e.g. ``{"gait.frequency": 1.2, "fluid.current": [0.1, 0, 0]}``,
    or the command line's strings, ``["gait.frequency=1.2", "gait.type=synchronous"]`` (TOML
    values; a bare word is a string). Later overrides of the same key win.
    Raises InputError naming the file, the key and its line, what was found and what was expected.
    """
    return _load(_castor._resolve_scene(_os.fspath(path)), _override_texts(set))


def _load(path, texts):
    native = _castor._load_scene(path, [f"{k}={v}" for k, v in texts.items()])
    return Scene(native, path, texts)


class Record(dict):
    """A run's samples as {column: 1-D numpy array}, one entry per sample at the scene's output rate.

    Keys: reference.csv's columns (t s, x y z m world, roll pitch yaw rad Z-Y-X, u v w m/s and p q r
    rad/s in the body frame, q_<joint>_rad, tau_<joint>_Nm, per foot the world-frame drag and lift
    in N, alpha rad and area m^2), then theory.csv's as ``theory_<column>`` (the theory's t is the
    same and left out) when the theory ran and has as many rows. ``record.theory`` holds
    theory.csv's columns on their own (None without the theory), for a theory that stopped early.
    """

    theory = None

    def to_dataframe(self):
        """The record as a pandas.DataFrame (needs pandas)."""
        try:
            import pandas as pd
        except ImportError as e:
            raise ImportError("Record.to_dataframe needs pandas (Debian: python3-pandas)") from e
        return pd.DataFrame(dict(self))


class State:
    """A Simulation's state at one instant (``Simulation.get_state``), for ``Simulation.set_state``.

    ``t`` (s), ``steps_done``, ``seed`` (the ``reset`` seed, None for the scene's), ``inputs``
    (offsets and wrenches given since the reset) and ``arrays``: ``state()``'s dict at that
    instant (copies).
    """

    def __init__(self, native, arrays):
        self._native = native
        self.arrays = arrays
        self.t = float(arrays["t"])
        self.steps_done = native.steps_done
        self.seed = native.seed
        self.inputs = native.inputs

    def __repr__(self):
        return f"<castor.State t={self.t:g} s, step {self.steps_done}, {self.inputs} inputs>"


class Simulation(_castor._Simulation):
    """A scene's run that Python steps: the reference (Bullet) and, unless theory=False, the theory.

    Simulation(scene, theory=True, controller=None, controller_rate_hz=100, observer=None,
               observer_rate_hz=100, offset_filter_hz=5)

    - ``step(n=1)``: n internal steps of scene.dt (fewer at the end of the scene).
    - ``reset(seed=None)``: the scene again from t = 0 (seed: the sensors' noise, see its help).
    - ``get_state()`` / ``set_state(state)``: come back to an instant, bit for bit.
    - ``apply_wrench(link, force_W, point_W=None)``: push a link during the next step.
    - ``run(until=None)``: on to ``until`` seconds (default the scene's end); returns ``record()``.
    - ``t``, ``steps_done``, ``total_steps``, ``finished``, ``status`` ("running", "completed",
      "diverged", "interrupted"), ``message`` (why it stopped early).
    - ``state()``: the state now, a dict of new arrays: ``t`` (s); ``position_W_m`` (3,) world;
      ``posture_rad`` (3,) roll, pitch, yaw (Z-Y-X); ``velocity_B_mps`` (3,) and ``omega_B_radps``
      (3,) in the body frame; ``q_rad``, ``qd_radps``, ``tau_Nm`` (torque applied over the last
      step), ``target_offset_rad`` (the filtered controller offset), ``power_W`` (tau qd), each
      (n_joints,) in ``joint_names`` order; with the scene's sensors, their held readings
      ``imu_gyro_radps``, ``imu_acc_mps2`` (3,) in sensor axes and ``depth_m``;
      ``foot_drag_W_N``, ``foot_lift_W_N`` (n_feet, 3) world frame,
      ``foot_alpha_rad``, ``foot_area_m2`` (n_feet,) in ``foot_names`` order; with the theory,
      ``theory_position_W_m``, ``theory_posture_rad``, ``theory_velocity_B_mps``,
      ``theory_omega_B_radps`` at the same instant.
    - ``summary()``: the dict summary.json holds; ``write(out_dir)``: reference.csv, theory.csv and
      summary.json as ``castor run`` writes them (the same bytes but for the wall times). Both end
      the run: one that has not reached its end stops there as an interrupted ``castor run`` does
      (status "interrupted"), and stepping afterwards raises.

    Callbacks, called between steps every 1/rate seconds from t = 0 (the rate must divide the
    step rate):
    - ``controller(t, sensors) -> offsets``: ``sensors`` is ``state()``'s dict; ``offsets`` is
      None (keep the last) or one target offset per joint (rad) added to the gait's target. The
      drive follows a new offset through a critically damped second-order filter of
      ``offset_filter_hz`` (angle and rate continuous, the fed-forward acceleration finite), not
      by a jump. The theory prescribes the joints from the gait alone, so a controller requires
      theory=False (the constructor says so otherwise). ``set_joint_offsets(offsets)`` sets
      them directly.
    - ``observer(t, state)``: sees ``state()``; its return value is ignored.

    The GIL is released while the simulators step. Ctrl-C (SIGINT) during ``step``/``run`` raises
    KeyboardInterrupt between two steps; the simulation stays consistent and can go on.
    """

    def __init__(self, scene, theory=True, controller=None, controller_rate_hz=100.0, observer=None,
                 observer_rate_hz=100.0, offset_filter_hz=5.0):
        if not isinstance(scene, Scene):
            raise TypeError("Simulation: scene must be a castor.Scene (castor.load_scene)")
        super().__init__(scene._native, theory, controller, controller_rate_hz, observer, observer_rate_hz,
                         offset_filter_hz)
        self.scene = scene

    def get_state(self):
        """This instant, to come back to with ``set_state``: a ``castor.State``.

        With ``set_state`` it round-trips bit for bit: whatever ran after ``get_state`` runs the
        same again after ``set_state``, to the last bit of every state, record and summary value.
        """
        return State(self._get_state(), self.state())

    def set_state(self, state):
        """Back to a ``State`` that ``get_state`` returned, on this Simulation or another of the
        same scene (the same file and overrides, the same ``theory``).

        The simulators are deterministic, so the state is reproduced by running the scene again
        from t = 0 with the same inputs (``reset``'s seed, every offset and wrench, at the same
        steps) to the same step, without calling the callbacks; forward along this simulation's
        own history it only steps on. It therefore costs the simulated time up to the state
        (about as long as ``run`` to that time) and checks afterwards that every position,
        velocity, torque and force it reproduced equals the saved one. The callbacks' own
        Python state is theirs to keep. A state taken after ``summary()`` or ``write()`` ended
        the run cannot be set.
        """
        if not isinstance(state, State):
            raise TypeError("set_state: expected a castor.State from get_state()")
        self._set_state(state._native)

    def run(self, until=None):
        """Steps on to `until` seconds (default: the scene's end) and returns ``record()``."""
        self._run(until)
        return self.record()

    def record(self):
        """All samples so far as a Record (new arrays)."""
        rec = Record(self._reference_record())
        theory = self._theory_record()
        if theory is not None:
            rec.theory = theory
            if len(theory.get("t", ())) == len(rec.get("t", ())):
                for k, v in theory.items():
                    if k != "t":
                        rec["theory_" + k] = v
        return rec

    def summary(self):
        """summary.json's dict (ends the run, see the class help)."""
        return _json.loads(self._summary_json())

    def write(self, out_dir):
        """Publishes reference.csv, theory.csv and summary.json into out_dir as one run, as
        ``castor run`` does: the folder is locked while it is written (another process writing
        there raises InputError naming it), the files are staged and replace a previous run's
        together, and summary.json gains the run's id and each file's size and SHA-256 (which
        ``summary()`` does not hold). Returns summary.json's path."""
        return self._write(_os.fspath(out_dir))

    def __repr__(self):
        return f"<castor.Simulation {self.scene!r} t={self.t:g} s {self.status}>"


class Renderer:
    """Pictures of a Simulation as it is now, drawn off-screen (no display, no GPU needed) by the
    renderer ``castor render`` uses: the reference robot, the theory's posture as a translucent
    ghost, the feet's force arrows, the heads-up overlay.

        r = castor.Renderer(sim, 640, 480)
        sim.step(500)
        rgb = r.render()          # numpy uint8 array, (480, 640, 3), top row first

    ``camera``: "follow", "side", "top" or "fixed" (default: the scene's [render] camera),
    ``distance`` (m, the tracking cameras), ``hud``, ``forces``, ``gl`` ("egl", "osmesa", "auto").
    width and height: even, 16 to 8192. The first Renderer loads castor's live module.
    """

    def __init__(self, sim, width=640, height=480, camera="", distance=1.3, hud=True, forces=True, gl="auto"):
        if not isinstance(sim, Simulation):
            raise TypeError("Renderer: sim must be a castor.Simulation")
        if not has_render:
            raise InputError("Renderer: this build has no renderer (CASTOR_BUILD_RENDER=OFF)")
        self.sim = sim
        self._native = _castor._Renderer(sim, int(width), int(height), camera, float(distance), bool(hud), bool(forces), gl)

    width = property(lambda self: self._native.width)
    height = property(lambda self: self._native.height)

    def render(self):
        """The simulation now, as a new (height, width, 3) uint8 RGB array."""
        return self._native.render()


def view(sim, width=960, height=540, camera="", distance=1.3, speed=1.0, paused=False, pause_at=None, screenshot="",
         close=False, gl="auto"):
    """A live window on ``sim`` (``castor view`` on the command line): steps it in real time times
    ``speed`` (0.25 to 4) and draws it as it goes, the reference robot with the theory's ghost and
    the heads-up overlay; the callbacks run as in ``step``. Returns when the window is closed.

    In the window: space pauses, the right arrow steps once, + and - change the speed, a left drag
    orbits about the body, a right drag pans, the wheel zooms, r restores the scene's camera, s
    writes a screenshot, q closes. ``pause_at`` (s) runs to that time and pauses; with
    ``screenshot`` the window's picture there is written to that PNG (and ``close`` then closes).
    A machine without a display raises InputError saying so.
    """
    if not isinstance(sim, Simulation):
        raise TypeError("view: sim must be a castor.Simulation")
    if not has_render:
        raise InputError("view: this build has no renderer (CASTOR_BUILD_RENDER=OFF)")
    _castor._view(sim, int(width), int(height), camera, float(distance), float(speed), bool(paused), pause_at,
                  _os.fspath(screenshot), bool(close), gl)


def run(scene_path, out="out", set=None, video=False, theory=True, camera=""):  # noqa: A002
    """The command line's ``castor run SCENE --out OUT [--set ...] [--no-theory] [--video]`` as a
    call: writes the same files into ``out`` and returns summary.json's dict.

    Ctrl-C stops the run as the command line's SIGINT does: the data up to there is written
    (status "interrupted") and KeyboardInterrupt is raised. ``video=True`` renders
    ``out/video.mp4`` and the scene's stills afterwards (needs a build with the renderer).
    """
    if video and not has_render:
        raise InputError("--video: this build has no renderer (CASTOR_BUILD_RENDER=OFF)")
    if camera and not video:
        raise InputError("--camera: is only used with --video")
    sim = Simulation(load_scene(scene_path, set=set), theory=theory)
    try:
        sim.run()
    except KeyboardInterrupt:
        sim.write(out)
        raise
    summary_path = sim.write(out)
    if video and sim.status != "interrupted":
        _castor._render(_os.fspath(out), sim.scene._native, camera)  # adds the video to summary.json
    with open(summary_path) as f:
        return _json.load(f)


def _register_with_gymnasium():
    """castor/Swim-v0 for gymnasium.make, when gymnasium is importable (Debian 12 has none)."""
    try:
        import gymnasium
    except ImportError:
        return False
    if "castor/Swim-v0" not in gymnasium.registry:
        gymnasium.register(id="castor/Swim-v0", entry_point="castor.env:SwimEnv")
    return True


_register_with_gymnasium()
