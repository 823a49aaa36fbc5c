"""A solver written in Python, registered with register_solver, runs under the harness like a
built-in one: its ok answers are measured (the same rows as the same code run as a JSON-Lines
external process), a raised exception is an internal_error row naming it, a wrong answer is
flagged constraint_violation, a crash in an isolated run is a crashed row, and its ok rows are
timed."""
import importlib.util
import json
import os

import pytest

import smoothbench

SCENARIOS = ["paper-ex4", "ex-basic-3d-deg7", "corpus-deg12", "paper-fig9"]


@pytest.fixture(scope="module")
def hermite_cubic(source_dir):
    """baselines/external/hermite_cubic.py, the external example solver, imported."""
    spec = importlib.util.spec_from_file_location(
        "hermite_cubic", source_dir / "baselines" / "external" / "hermite_cubic.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


@pytest.fixture(scope="module")
def registered(hermite_cubic):
    def hermite(request):
        status, message, points = hermite_cubic.solve(request["scenario"], request["params"])
        return {"status": status, "message": message,
                "segments": [{"type": "bezier", "control_points": points}] if points else [],
                "diagnostics": {"control_points": len(points) if points else 0}}

    def raises(request):
        return 1 / 0

    def moves_the_goal(request):
        answer = hermite(request)
        answer["segments"][0]["control_points"][-1][0] += 0.5
        return answer

    def aborts(request):
        os.abort()

    def not_a_dict(request):
        return [1, 2]

    elevate = [{"name": "elevate", "type": "choice", "choices": ["no", "yes"], "default": "no",
                "description": "yes: degree-elevated to the scenario's degree"}]
    smoothbench.register_solver("py-hermite", hermite, "cubic Hermite curve (Python)", elevate,
                                {"method": "direct", "minimizes": "nothing: the Hermite cubic"})
    smoothbench.register_solver("py-raises", raises, "raises ZeroDivisionError")
    smoothbench.register_solver("py-wrong", moves_the_goal, "moves the goal by 0.5 m")
    smoothbench.register_solver("py-aborts", aborts, "calls abort()")
    smoothbench.register_solver("py-not-a-dict", not_a_dict, "returns a list")
    return ["py-hermite", "py-raises", "py-wrong", "py-aborts", "py-not-a-dict"]


def corpus(corpus_dir):
    return [corpus_dir / f"{name}.json" for name in SCENARIOS]


def rows_by(frame, solver):
    return frame[frame.solver == solver].set_index("scenario")


def test_registered_solvers_are_listed_with_their_declarations(registered):
    listed = {s.name: s for s in smoothbench.solvers()}
    assert set(registered) <= set(listed)
    hermite = listed["py-hermite"]
    assert hermite.description == "cubic Hermite curve (Python)"
    assert [(p.name, p.type, p.default, p.choices) for p in hermite.parameters] == \
        [("elevate", "choice", "no", ["no", "yes"])]
    assert hermite.capabilities["method"] == "direct"
    assert hermite.capabilities["thread_safe"] is False
    assert hermite.capabilities["waypoints"] is False
    assert listed["py-raises"].capabilities["method"] == "iterative"  # the manifest default
    # Built-ins first, in their order, then the Python ones.
    names = list(listed)
    assert names[0] == "composite" and names.index("py-hermite") > names.index("dubins")


def test_solve_calls_a_registered_solver(registered, corpus_dir):
    result = smoothbench.solve(corpus_dir / "paper-ex4.json", "py-hermite", elevate="yes")
    assert result.status == "ok", result.message
    assert result.control_points.shape == (smoothbench.load_scenario(
        corpus_dir / "paper-ex4.json").degree + 1, 2)
    assert result.diagnostics == {"control_points": len(result.control_points)}
    raised = smoothbench.solve(corpus_dir / "paper-ex4.json", "py-raises")
    assert raised.status == "internal_error"
    assert raised.message == "python solver 'py-raises' raised ZeroDivisionError: division by zero"
    garbage = smoothbench.solve(corpus_dir / "paper-ex4.json", "py-not-a-dict")
    assert garbage.status == "internal_error"
    assert garbage.message.startswith("python solver 'py-not-a-dict' returned list, not a dict")


@pytest.mark.parametrize("isolate", ["on", "off"])
def test_a_run_with_python_solvers(registered, corpus_dir, tmp_path, isolate):
    solvers = ["composite", "py-hermite", "py-raises", "py-wrong"]
    if isolate == "on":
        solvers.append("py-aborts")  # in process it would end the test run
    out = smoothbench.run(corpus(corpus_dir), tmp_path / "out", solvers=solvers, repetitions=2,
                          min_time_ms=0, tables=False, no_report=True, isolate=isolate,
                          sweep=["py-hermite.elevate=yes"], progress="never")
    assert out == tmp_path / "out"
    frame = smoothbench.read_results(out)

    hermite = frame[frame.solver == "py-hermite"]
    no_waypoints = [name for name in SCENARIOS if name != "paper-fig9"]
    for name in no_waypoints:
        rows = hermite[hermite.scenario == name]
        assert list(rows.params) == ["", "elevate=yes"]  # the scenario's setting: defaults
        assert list(rows.status) == ["ok", "ok"], list(rows.message)
        assert (rows.time_median_us > 0).all() and (rows.repetitions >= 2).all()
        # The elevated cubic is the same curve: the same length to round-off.
        assert abs(rows.length.iloc[0] - rows.length.iloc[1]) <= 1e-12 * rows.length.iloc[0]
    waypoints = hermite[hermite.scenario == "paper-fig9"]
    assert set(waypoints.status) == {"unsupported"}  # no waypoints capability: never called

    raised = rows_by(frame, "py-raises")
    assert set(raised.loc[no_waypoints].status) == {"internal_error"}
    assert set(raised.loc[no_waypoints].message) == \
        {"python solver 'py-raises' raised ZeroDivisionError: division by zero"}
    assert raised.loc[no_waypoints].length.isna().all()

    wrong = rows_by(frame, "py-wrong")
    for name in no_waypoints:
        assert wrong.loc[name].status == "constraint_violation"
        assert "goal" in wrong.loc[name].message
        assert wrong.loc[name].goal_position_error == pytest.approx(0.5, rel=1e-12)

    if isolate == "on":
        aborted = rows_by(frame, "py-aborts")
        assert set(aborted.loc[no_waypoints].status) == {"crashed"}
        assert all("SIGABRT" in m for m in aborted.loc[no_waypoints].message)

    # The composite rows are those of a run without the Python solvers.
    alone = smoothbench.read_results(smoothbench.run(
        corpus(corpus_dir), tmp_path / "alone", solvers="composite", repetitions=0, tables=False,
        no_report=True, isolate=isolate, progress="never"))
    mine = frame[frame.solver == "composite"].reset_index(drop=True)
    for column in ("scenario", "params", "status", "length", "max_curvature", "e2"):
        assert list(mine[column].astype(str)) == list(alone[column].astype(str)), column


def test_the_python_solver_gives_the_external_process_rows(registered, corpus_dir, source_dir,
                                                          tmp_path):
    manifest = source_dir / "baselines" / "external" / "hermite-cubic.json"
    common = dict(repetitions=0, tables=False, no_report=True, progress="never")
    python = smoothbench.read_results(smoothbench.run(
        corpus(corpus_dir), tmp_path / "python", solvers="py-hermite",
        **dict(common, sweep=["py-hermite.elevate=yes"])))
    external = smoothbench.read_results(smoothbench.run(
        corpus(corpus_dir), tmp_path / "external", solvers="hermite-cubic",
        external=[str(manifest)], **dict(common, sweep=["hermite-cubic.elevate=yes"])))
    assert len(python) == len(external) == 2 * len(SCENARIOS)
    metrics = [c["name"] for c in smoothbench.result_columns() if c["source"] == "metric"]
    for column in ["scenario", "params", "status"] + metrics:
        assert list(python[column].astype(str)) == list(external[column].astype(str)), column


IN_WORKER = {"forked": 0}
os.register_at_fork(after_in_child=lambda: IN_WORKER.update(forked=1))


@pytest.mark.parametrize("isolate", ["on", "off"])
def test_an_isolated_worker_runs_the_interpreters_fork_protocol(hermite_cubic, corpus_dir,
                                                                tmp_path, isolate):
    """Workers are forked as os.fork() forks (PyOS_AfterFork_Child): the at-fork callbacks run
    in each worker, none in process."""
    def fork_aware(request):
        status, message, points = hermite_cubic.solve(request["scenario"], request["params"])
        return {"status": status, "message": message,
                "segments": [{"type": "bezier", "control_points": points}],
                "diagnostics": {"forked": IN_WORKER["forked"], "pid": os.getpid()}}

    smoothbench.register_solver("py-fork-aware", fork_aware, "reports whether it was forked")
    out = smoothbench.run(corpus_dir / "paper-ex4.json", tmp_path / "out",
                          solvers="py-fork-aware", repetitions=0, tables=False, no_report=True,
                          progress="never", isolate=isolate)
    rows = json.loads((out / "results.json").read_text())["rows"]
    assert [row["status"] for row in rows] == ["ok"]
    diagnostics = rows[0]["diagnostics"]
    assert diagnostics["forked"] == (1 if isolate == "on" else 0)
    assert (diagnostics["pid"] != os.getpid()) == (isolate == "on")
    assert IN_WORKER["forked"] == 0  # the parent's copy is untouched
