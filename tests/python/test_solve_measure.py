"""solve() and measure() give the numbers of `smoothbench solve` / `smoothbench measure`, bit for
bit: every member of the printed JSON object (timings aside) equals the Python result's, over the
default corpus. Python parses the executable's shortest round-trip decimals back to the same
doubles, so == on the floats is a bitwise comparison."""
import json
import math

import numpy
import pytest

import smoothbench
from conftest import run_cli

# Fast solvers on every scenario; the iterative ones on a few (their solves take up to seconds).
FAST = ["composite", "dubins", "ph-quintic", "cubic-spline", "ompl-smoothing"]
SLOW = {"exact-bending": ["paper-ex1", "ex-basic-3d-deg7"],
        "exact-length": ["paper-ex2"],
        "bounded-curvature": ["paper-ex4"]}
TIMINGS = ("time_us", "planning_time_us")
REALS = {c["name"] for c in smoothbench.result_columns() if c["type"] == "real"}


def corpus_files(corpus_dir):
    return sorted(corpus_dir.glob("*.json"))


def without_timings(document):
    return {key: value for key, value in document.items() if key not in TIMINGS}


def cases(corpus_dir):
    for file in corpus_files(corpus_dir):
        for solver in FAST:
            yield file, solver
    for solver, names in SLOW.items():
        for name in names:
            yield corpus_dir / f"{name}.json", solver


def test_the_corpus_has_scenarios(corpus_dir):
    assert len(corpus_files(corpus_dir)) >= 20


def test_solve_equals_the_cli_bit_for_bit(cli, corpus_dir):
    compared = 0
    for file, solver in cases(corpus_dir):
        code, expected, stderr = run_cli(cli, "solve", "--scenario", str(file), "--solver", solver)
        assert expected is not None, stderr
        result = smoothbench.solve(smoothbench.load_scenario(file), solver)
        assert without_timings(result.to_dict()) == without_timings(expected), (file.name, solver)
        assert result.status == expected["status"]
        assert (code == 0) == (result.status == "ok"), (file.name, solver, stderr)
        # The typed views hold the same bits: control points as arrays, metrics as floats.
        for segment, printed in zip(result.segments, expected["segments"]):
            if printed["type"] == "bezier":
                assert isinstance(segment["control_points"], numpy.ndarray)
                assert segment["control_points"].tolist() == printed["control_points"]
        if expected["metrics"] is not None:
            for name, value in expected["metrics"].items():
                got = result.metrics[name]
                if name in REALS and isinstance(value, str):  # "nan", "inf", "-inf" in JSON
                    assert isinstance(got, float) and str(got) == value, name
                else:
                    assert got == value, name
        compared += 1
    assert compared == len(list(cases(corpus_dir)))


def test_solve_with_parameters_equals_the_cli_with_set(cli, corpus_dir):
    file = corpus_dir / "paper-ex4.json"
    for settings in ({"w1": 0.2, "w2": 0.8}, {"w1": 1e-7, "w2": 1, "w3": 0.1}):
        args = []
        for name, value in settings.items():
            args += ["--set", f"{name}={value!r}"]
        _, expected, _ = run_cli(cli, "solve", "--scenario", str(file), "--solver", "composite",
                                 *args)
        result = smoothbench.solve(file, "composite", **settings)
        assert without_timings(result.to_dict()) == without_timings(expected)
        assert result.params == expected["params"]
    _, expected, _ = run_cli(cli, "solve", "--scenario", str(file), "--solver", "dubins",
                             "--set", "radius=0.75")
    assert without_timings(smoothbench.solve(file, "dubins", radius=0.75).to_dict()) == \
        without_timings(expected)


def test_measure_equals_the_cli_bit_for_bit(cli, corpus_dir, tmp_path):
    measured = 0
    for file in corpus_files(corpus_dir):
        for solver in ("composite", "dubins", "ompl-smoothing"):
            _, solved, _ = run_cli(cli, "solve", "--scenario", str(file), "--solver", solver)
            if not solved["segments"]:
                continue
            path_file = tmp_path / "path.json"
            path_file.write_text(json.dumps(solved))
            _, expected, stderr = run_cli(cli, "measure", "--scenario", str(file), "--path",
                                          str(path_file))
            assert expected is not None, stderr
            scenario = smoothbench.load_scenario(file)
            # From the CLI's own JSON, and from a Python Result (numpy arrays) of the same path.
            from_json = smoothbench.measure(scenario, solved)
            from_result = smoothbench.measure(scenario, smoothbench.solve(scenario, solver))
            assert from_json.to_dict() == expected, (file.name, solver)
            assert from_result.to_dict() == expected, (file.name, solver)
            assert from_json.time_us is None and from_json.solver == solver
            measured += 1
    assert measured >= 40


def test_measure_of_a_moved_end_point_is_a_constraint_violation(corpus_dir):
    scenario = smoothbench.load_scenario(corpus_dir / "paper-ex4.json")
    result = smoothbench.solve(scenario, "composite")
    points = result.segments[0]["control_points"].copy()
    points[-1] += [0.0, 1e-3]
    moved = smoothbench.measure(scenario, [{"type": "bezier", "control_points": points}])
    assert moved.status == "constraint_violation"
    assert "goal" in moved.message
    assert moved.solver == "measured"
    # The metrics are kept and are those of the moved curve, not the solved one.
    assert moved.metrics["length"] != result.metrics["length"]
    assert math.isclose(moved.metrics["goal_position_error"], 1e-3, rel_tol=1e-9)


def test_a_plan_block_plans_before_the_solve(cli, corpus_dir):
    planned = [f for f in corpus_files(corpus_dir) if "plan" in json.loads(f.read_text())]
    assert planned, "the corpus has a scenario with a plan block"
    _, expected, _ = run_cli(cli, "solve", "--scenario", str(planned[0]), "--solver", "composite")
    result = smoothbench.solve(planned[0], "composite")
    assert result.planning_time_us > 0
    assert result.to_dict()["planned_path"] == expected["planned_path"]
