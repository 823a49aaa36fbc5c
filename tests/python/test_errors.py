"""Bad input raises ValueError whose message names the field, the value and the rule: the
loader's, the parameters', the path reader's and the manifest's messages, as the executable
prints them."""
import json

import pytest

import smoothbench
from conftest import run_cli

BASIC = {"name": "py-basic", "degree": 6,
         "start": {"position": [0, 0], "yaw_deg": 0}, "goal": {"position": [10, 6], "yaw_deg": 90}}


def test_scenario_from_dict_reads_a_scenario_as_the_file_loader_does(tmp_path):
    file = tmp_path / "py-basic.json"
    file.write_text(json.dumps(BASIC))
    from_dict = smoothbench.scenario_from_dict(BASIC)
    from_file = smoothbench.load_scenario(file)
    assert from_dict.to_dict() == from_file.to_dict()
    assert (from_dict.name, from_dict.dim, from_dict.degree) == ("py-basic", 2, 6)
    # to_dict writes every field out; it reads back to the same scenario.
    assert smoothbench.scenario_from_dict(from_dict.to_dict()).to_dict() == from_dict.to_dict()


def test_a_bad_field_names_the_field_the_value_and_the_rule(cli, tmp_path):
    bad = dict(BASIC, degree=2)
    with pytest.raises(ValueError) as error:
        smoothbench.scenario_from_dict(bad)
    assert str(error.value) == \
        "scenario_from_dict(): field 'degree' = 2: must be an integer in [3, 20]"
    file = tmp_path / "bad.json"
    file.write_text(json.dumps(bad))
    with pytest.raises(ValueError) as from_file:
        smoothbench.load_scenario(file)
    # The executable's message for the same file, after its "smoothbench solve: " prefix.
    code, _, stderr = run_cli(cli, "solve", "--scenario", str(file), "--solver", "composite")
    assert code == 1
    assert stderr.strip() == "smoothbench solve: " + str(from_file.value)
    assert f"{file}: field 'degree' = 2" in str(from_file.value)


def test_more_scenario_rules():
    with pytest.raises(ValueError, match=r"field 'start\.speed' = -1: .*> 0"):
        smoothbench.scenario_from_dict(dict(BASIC, start={"position": [0, 0], "speed": -1}))
    with pytest.raises(ValueError, match=r"field 'nmae' = .*unknown key"):
        smoothbench.scenario_from_dict(dict(BASIC, nmae="x"))
    with pytest.raises(ValueError, match=r"field 'start\.position\[1\]' = \"nan\""):
        smoothbench.scenario_from_dict(dict(BASIC, start={"position": [0, float("nan")]}))
    with pytest.raises(ValueError, match=r"field 'tags' = \{1, 2\}: has no JSON form"):
        smoothbench.scenario_from_dict(dict(BASIC, tags={1, 2}))
    with pytest.raises(ValueError, match=r"^/nonexistent/scenario.json: cannot read: not an existing regular file$"):
        smoothbench.load_scenario("/nonexistent/scenario.json")


def test_solve_names_a_bad_solver_or_parameter():
    scenario = smoothbench.scenario_from_dict(BASIC)
    with pytest.raises(ValueError, match=r"--solver 'compsite': unknown solver; known solvers: "
                                         r"composite, "):
        smoothbench.solve(scenario, "compsite")
    with pytest.raises(ValueError) as error:
        smoothbench.solve(scenario, "composite", w1=-1)
    assert str(error.value) == "solver 'composite': parameter 'w1' = -1: must be in [0, 1e+06]"
    with pytest.raises(ValueError, match=r"parameter 'w9': unknown; known parameters: "):
        smoothbench.solve(scenario, "composite", w9=1)
    with pytest.raises(ValueError, match=r"parameter 'w1' = 'abc': must be a number"):
        smoothbench.solve(scenario, "composite", w1="abc")


def test_measure_names_a_malformed_segment():
    scenario = smoothbench.scenario_from_dict(BASIC)
    with pytest.raises(ValueError, match=r"field 'segments\[0\]\.type' = \"spline\""):
        smoothbench.measure(scenario, [{"type": "spline", "control_points": [[0, 0], [1, 1]]}])
    with pytest.raises(ValueError, match=r"cannot be measured on scenario 'py-basic': .*the path has dim 3, the scenario 2"):
        smoothbench.measure(scenario, [{"type": "bezier",
                                        "control_points": [[0, 0, 0], [5, 3, 0], [10, 6, 0]]}])


def test_register_solver_checks_the_manifest_rules():
    def solve(request):
        return {"status": "ok", "segments": []}

    with pytest.raises(ValueError) as error:
        smoothbench.register_solver("py-bad", solve, "x", parameters=[
            {"name": "k", "type": "real", "default": 5, "min": 0, "max": 1, "description": "d"}])
    assert str(error.value) == \
        "register_solver('py-bad'): field 'parameters[0].default' = 5: must lie in [min, max]"
    with pytest.raises(ValueError, match=r"field 'name' = \"Py_Bad\": must be a string of "
                                         r"\[a-z0-9-\]"):
        smoothbench.register_solver("Py_Bad", solve)
    with pytest.raises(ValueError, match=r"field 'name' = \"composite\": is taken by a built-in"):
        smoothbench.register_solver("composite", solve)
    with pytest.raises(ValueError, match=r"field 'capabilities\.planr' = .*unknown key"):
        smoothbench.register_solver("py-bad", solve, capabilities={"planr": True})
    assert "py-bad" not in [s.name for s in smoothbench.solvers()]


def test_run_names_a_bad_option(tmp_path, corpus_dir):
    with pytest.raises(ValueError, match=r"--set 'composite\.w1=-1': solver 'composite': "
                                         r"parameter 'w1' = -1: must be in \[0, 1e\+06\]"):
        smoothbench.run(corpus_dir / "paper-ex4.json", tmp_path / "out", solvers="composite",
                        set=["composite.w1=-1"])
    with pytest.raises(ValueError, match=r"--jobs: 0 is not a whole number of jobs from 1 to "
                                         r"4096"):
        smoothbench.run(corpus_dir / "paper-ex4.json", tmp_path / "out", jobs=0)
    with pytest.raises(ValueError, match=r"no scenario could be loaded from the corpus"):
        smoothbench.run(tmp_path / "missing", tmp_path / "out")
    assert not (tmp_path / "out" / "results.csv").exists()
