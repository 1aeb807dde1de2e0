# Tests that bad input reaches Python as castor.InputError with the command line's message.
import subprocess

import pytest

import castor


def cli_message(exe, *args):
    r = subprocess.run([str(exe), *map(str, args)], capture_output=True, text=True)
    assert r.returncode == 2, r.stderr
    assert r.stderr.startswith("castor: ")
    return r.stderr[len("castor: "):].strip()


def test_unknown_key_message_matches_command_line(scenes, castor_exe):
    expected = cli_message(castor_exe, "run", scenes / "alternate.toml", "--set", "gait.frequncy=1.2", "--out", "/tmp/never")
    with pytest.raises(castor.InputError) as e:
        castor.load_scene(scenes / "alternate.toml", set={"gait.frequncy": 1.2})
    assert str(e.value) == expected
    assert "did you mean 'gait.frequency'" in str(e.value)
    assert isinstance(e.value, ValueError)


def test_out_of_range_value_message_matches_command_line(scenes, castor_exe):
    expected = cli_message(castor_exe, "run", scenes / "alternate.toml", "--set", "gait.frequency=-2", "--out", "/tmp/never")
    with pytest.raises(castor.InputError) as e:
        castor.load_scene(scenes / "alternate.toml", set={"gait.frequency": -2})
    assert str(e.value) == expected


def test_unstable_time_step_is_refused_at_load_as_on_the_command_line(scenes, castor_exe):
    expected = cli_message(castor_exe, "run", scenes / "alternate.toml", "--set", "simulation.dt=0.01", "--out", "/tmp/never")
    with pytest.raises(castor.InputError) as e:
        castor.load_scene(scenes / "alternate.toml", set={"simulation.dt": 0.01})
    assert str(e.value) == expected
    assert "too large for the joint drive" in str(e.value)


def test_missing_scene_file(tmp_path, castor_exe):
    missing = tmp_path / "nope.toml"
    expected = cli_message(castor_exe, "run", missing)
    with pytest.raises(castor.InputError) as e:
        castor.load_scene(missing)
    assert str(e.value) == expected and str(missing) in str(e.value)


def test_output_folder_that_is_a_file(tmp_path, scenes, castor_exe):
    blocker = tmp_path / "file"
    blocker.write_text("x")
    sets = ["--set", "simulation.duration=1", "--set", "analysis.settle_time=0.5"]
    expected = cli_message(castor_exe, "run", scenes / "alternate.toml", *sets, "--out", blocker)
    sim = castor.Simulation(castor.load_scene(scenes / "alternate.toml",
                                              set={"simulation.duration": 1, "analysis.settle_time": 0.5}))
    sim.run()
    with pytest.raises(castor.InputError) as e:
        sim.write(blocker)
    assert str(e.value) == expected


def test_python_values_that_are_not_scene_values(scenes):
    with pytest.raises(castor.InputError, match="gait.frequency: a dict is not a scene value"):
        castor.load_scene(scenes / "alternate.toml", set={"gait.frequency": {"a": 1}})


def test_bad_arguments_are_value_errors(scenes):
    sc = castor.load_scene(scenes / "alternate.toml")
    with pytest.raises(ValueError, match="theory cannot follow|prescribes the joints"):
        castor.Simulation(sc, controller=lambda t, s: None)
    with pytest.raises(ValueError, match="divide the step rate"):
        castor.Simulation(sc, theory=False, observer=lambda t, s: None, observer_rate_hz=300.0)
    sim = castor.Simulation(sc, theory=False)
    with pytest.raises(ValueError, match="one target offset per joint"):
        sim.set_joint_offsets([0.1, 0.2])
    with pytest.raises(ValueError, match="finite"):
        sim.set_joint_offsets([float("nan")] * len(sim.joint_names))
    with pytest.raises(TypeError):
        castor.Simulation("scenes/alternate.toml")


def test_arguments_of_the_wrong_kind_are_type_errors_naming_the_argument(scenes):
    sc = castor.load_scene(scenes / "alternate.toml", set={"simulation.duration": 1, "analysis.settle_time": 0.5})
    sim = castor.Simulation(sc, theory=False)
    with pytest.raises(TypeError, match=r"^run: until must be a time in seconds or None, not str$"):
        sim.run(until="x")
    with pytest.raises(TypeError, match=r"^reset: seed must be an integer or None, not str$"):
        sim.reset(seed="one")
    with pytest.raises(TypeError, match=r"^apply_wrench: link must be a link's name or index, not float"):
        sim.apply_wrench(1.5, [1.0, 0.0, 0.0])


def test_an_offset_filter_too_fast_for_the_step_is_refused_as_the_scenes_is(scenes):
    sc = castor.load_scene(scenes / "alternate.toml")
    with pytest.raises(ValueError, match=r"offset_filter_hz is 1e\+09 Hz: its filter is stepped at simulation.dt = 0.001 s"):
        castor.Simulation(sc, theory=False, offset_filter_hz=1e9)
