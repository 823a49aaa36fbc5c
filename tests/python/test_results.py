"""read_results: one row per results.csv row, the columns and types of the results schema; the
module's version and solver list are the executable's."""
import csv
import math
import subprocess
import sys

import pytest

import smoothbench
from conftest import run_cli


@pytest.fixture(scope="module")
def run_dir(corpus_dir, tmp_path_factory):
    out = tmp_path_factory.mktemp("run") / "out"
    return smoothbench.run([corpus_dir / "paper-ex4.json", corpus_dir / "ex-basic-3d-deg7.json",
                            corpus_dir / "paper-fig9.json"], out,
                           solvers=["composite", "dubins", "ompl-smoothing"], repetitions=1,
                           min_time_ms=0, tables=False, progress="never", figures="none")


def csv_rows(run_dir):
    with open(run_dir / "results.csv", newline="") as f:
        return list(csv.DictReader(f))


def expected_cell(column_type, text):
    if column_type == "text":
        return text
    if text == "":
        return None
    return float(text) if column_type == "real" else int(text)


def test_the_schema_is_the_executables(run_dir):
    schema = smoothbench.result_columns()
    with open(run_dir / "results.csv", newline="") as f:
        header = next(csv.reader(f))
    assert [c["name"] for c in schema] == header
    assert {c["type"] for c in schema} == {"text", "real", "integer"}
    # The contract's first columns (bench/results/result_schema.hpp), by name and position.
    assert header[:17] == ["scenario", "solver", "params", "status", "message", "length",
                           "max_curvature", "bending_energy", "e1", "e2", "e3", "curvature_jumps",
                           "iterations", "time_median_us", "time_min_us", "time_max_us",
                           "repetitions"]


def test_a_data_frame_with_the_schemas_types(run_dir):
    import pandas
    frame = smoothbench.read_results(run_dir)
    assert isinstance(frame, pandas.DataFrame)
    rows = csv_rows(run_dir)
    assert len(frame) == len(rows) > 9  # composite runs each scenario's weight settings
    assert set(frame.solver) == {"composite", "dubins", "ompl-smoothing"}
    schema = smoothbench.result_columns()
    assert list(frame.columns) == [c["name"] for c in schema]
    dtypes = {"real": "float64", "integer": "Int64", "text": "string"}
    for column in schema:
        name = column["name"]
        assert str(frame[name].dtype) == dtypes[column["type"]], name
        for i, row in enumerate(rows):
            want = expected_cell(column["type"], row[name])
            got = frame[name].iloc[i]
            if want is None:
                assert pandas.isna(got), (name, i)
            elif isinstance(want, float) and math.isnan(want):
                assert math.isnan(got), (name, i)
            else:
                assert got == want, (name, i)
    assert frame.attrs["units"]["length"] == "m"
    assert set(frame.status) >= {"ok"}
    assert (frame[frame.status == "ok"].time_median_us > 0).all()


def test_without_pandas_a_list_of_dicts(run_dir, monkeypatch):
    monkeypatch.setitem(sys.modules, "pandas", None)  # import pandas raises ImportError
    rows = smoothbench.read_results(run_dir / "results.csv")
    assert isinstance(rows, list) and len(rows) == len(csv_rows(run_dir))
    schema = smoothbench.result_columns()
    for got, text in zip(rows, csv_rows(run_dir)):
        assert list(got) == [c["name"] for c in schema]
        for column in schema:
            want = expected_cell(column["type"], text[column["name"]])
            if isinstance(want, float) and math.isnan(want):
                assert math.isnan(got[column["name"]])
            else:
                assert got[column["name"]] == want


def test_a_missing_results_file_is_a_value_error(tmp_path):
    with pytest.raises(ValueError, match="results.csv"):
        smoothbench.read_results(tmp_path)


def test_version_and_solvers_are_the_executables(cli):
    done = subprocess.run([cli, "--version"], capture_output=True, text=True, check=True)
    assert done.stdout.strip() == "smoothbench " + smoothbench.__version__
    _, listed, _ = run_cli(cli, "list", "--format", "json")
    mine = [s for s in smoothbench.solvers() if not s.name.startswith("py-")]
    assert [s.name for s in mine] == [s["name"] for s in listed["solvers"]]
    for solver, printed in zip(mine, listed["solvers"]):
        assert solver.description == printed["description"]
        assert [p.name for p in solver.parameters] == [p["name"] for p in printed["parameters"]]
        for parameter, p in zip(solver.parameters, printed["parameters"]):
            assert parameter.default == p["default"] and parameter.type == p["type"]
            if p["type"] != "choice":
                assert (parameter.min, parameter.max) == (p["min"], p["max"])
                assert parameter.range.startswith("[" if p["min_bound"] == "closed" else "(")
        assert solver.capabilities["minimizes"]
