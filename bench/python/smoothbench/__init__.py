"""smoothbench from Python: the harness's scenarios, solvers, runs and results in a notebook.

The same C++ code as the ``smoothbench`` executable (the extension module ``smoothbench._core``):
``solve`` and ``measure`` give the numbers of ``smoothbench solve`` / ``smoothbench measure`` bit
for bit, ``run`` is ``smoothbench run`` with the same options, and a solver written in Python
(``register_solver``) runs under the harness like a built-in one. Bad input raises ValueError
whose message names the field, the value and the rule (the command's message).

Names of this module are a contract: added to, never renamed (issue 22).
"""

import dataclasses
import functools
import math
import os
import pathlib
from typing import Any, Callable, Dict, List, Mapping, Optional, Sequence, Union

import numpy

from . import _core

__all__ = [
    "__version__",
    "Scenario",
    "Parameter",
    "SolverInfo",
    "Result",
    "solvers",
    "load_scenario",
    "scenario_from_dict",
    "solve",
    "measure",
    "register_solver",
    "run",
    "read_results",
    "result_columns",
]

#: The version of the smoothbench executable built from the same tree.
__version__ = _core.version

#: A validated scenario (data/README.md): ``.name``, ``.dim``, ``.degree``, ``.tags``,
#: ``.to_dict()`` (the file format; defaulted speeds are left out, as in the protocol).
Scenario = _core.Scenario

_NON_FINITE = {"nan": math.nan, "inf": math.inf, "-inf": -math.inf}

PathLike = Union[str, "os.PathLike[str]"]
ScenarioLike = Union[Scenario, PathLike, Mapping[str, Any]]


@dataclasses.dataclass(frozen=True)
class Parameter:
    """A solver parameter as ``smoothbench list`` shows it."""

    name: str
    type: str  # "real", "integer" or "choice"
    default: Union[float, int, str]
    range: Optional[str]  # "[0, 1e+06]", "(0, 1e+09]"; None for a choice
    description: str  # one line, with the unit
    choices: Optional[List[str]] = None  # a choice's values
    min: Optional[float] = None
    max: Optional[float] = None
    min_bound: Optional[str] = None  # "closed" or "open"
    max_bound: Optional[str] = None


@dataclasses.dataclass(frozen=True)
class SolverInfo:
    """A registered solver: built-in, registered from Python, in registration order."""

    name: str
    description: str
    parameters: List[Parameter]
    #: minimizes (the report's sentence), method ("direct" or "iterative"), thread_safe, planar,
    #: spatial, explicit_control_points, zero_curvature_ends, waypoints, obstacles
    capabilities: Dict[str, Any]


def result_columns() -> List[Dict[str, str]]:
    """The results schema (bench/results/result_schema.hpp): every column of results.csv in file
    order, each {"name", "type" ("text", "real", "integer"), "unit", "source" ("identity",
    "solver", "metric", "timing"), "description"}."""
    return _core.result_columns()


@functools.lru_cache(maxsize=None)
def _real_columns() -> frozenset:
    return frozenset(c["name"] for c in _core.result_columns() if c["type"] == "real")


def _numbers(values: Optional[Dict[str, Any]], reals: set) -> Optional[Dict[str, Any]]:
    # The project's JSON writes NaN and ±inf as "nan", "inf", "-inf": in Python they are floats.
    if values is None:
        return None
    return {
        key: _NON_FINITE[value] if key in reals and isinstance(value, str) and value in _NON_FINITE
        else value
        for key, value in values.items()
    }


def _with_arrays(segments: List[Dict[str, Any]]) -> List[Dict[str, Any]]:
    out = []
    for segment in segments:
        segment = dict(segment)
        if "control_points" in segment:
            segment["control_points"] = numpy.asarray(segment["control_points"], dtype=float)
        out.append(segment)
    return out


class Result:
    """One measured solve, as ``smoothbench solve --format json`` prints it.

    ``.status`` (the row's status name: a solver status, or the harness's own:
    constraint_violation, inaccurate_metric), ``.message`` ("" when ok), ``.segments`` (the path
    JSON's segment dicts, Bézier control points as numpy arrays of shape (n + 1, dim)),
    ``.metrics`` (the results schema's metric columns; None without a measured path),
    ``.diagnostics``, ``.summary`` (iterations, evaluations, objective, path_kind), and
    ``.scenario``, ``.solver``, ``.params``, ``.time_us`` (the single cold solve's wall time;
    None for measure), ``.control_points`` (one Bézier curve only, else None),
    ``.planning_time_us`` / ``.planned_path`` (after a plan block). ``.to_dict()`` is the JSON
    object itself, as Python values.
    """

    def __init__(self, document: Dict[str, Any]):
        reals = _real_columns()
        self._document = document
        self.scenario: str = document["scenario"]
        self.solver: str = document["solver"]
        self.params: Dict[str, Any] = document["params"]
        self.status: str = document["status"]
        self.message: str = document["message"]
        self.segments: List[Dict[str, Any]] = _with_arrays(document["segments"])
        points = document.get("control_points")
        self.control_points: Optional[numpy.ndarray] = (
            None if points is None else numpy.asarray(points, dtype=float))
        self.metrics: Optional[Dict[str, Any]] = _numbers(document["metrics"], reals)
        self.diagnostics: Dict[str, Any] = document["diagnostics"]
        self.time_us: Optional[float] = document["time_us"]
        self.summary: Dict[str, Any] = _numbers(document["summary"], reals)
        self.planning_time_us: Optional[float] = document.get("planning_time_us")
        self.planned_path: Optional[List[Dict[str, Any]]] = document.get("planned_path")

    @property
    def ok(self) -> bool:
        return self.status == "ok"

    def to_dict(self) -> Dict[str, Any]:
        return self._document

    def __repr__(self) -> str:
        text = f"Result({self.scenario!r}, {self.solver!r}, status={self.status!r}"
        if self.metrics:
            text += (f", length={self.metrics['length']:.6g}"
                     f", max_curvature={self.metrics['max_curvature']:.6g}")
        if self.message:
            text += f", message={self.message!r}"
        return text + ")"


def solvers() -> List[SolverInfo]:
    """Every registered solver (built-in, then those registered from Python) with its
    parameters and capabilities."""
    out = []
    for entry in _core.solvers():
        parameters = [Parameter(**p) for p in entry["parameters"]]
        out.append(SolverInfo(entry["name"], entry["description"], parameters,
                              entry["capabilities"]))
    return out


def load_scenario(path: PathLike) -> Scenario:
    """Reads and validates a scenario file; ValueError names the file, field, value and rule."""
    return _core.load_scenario(os.fspath(path))


def scenario_from_dict(scenario: Mapping[str, Any], source: str = "scenario_from_dict()") -> Scenario:
    """A scenario from a dict in the file format (data/README.md), by the loader's rules; the
    ValueError names `source`, the field, the value and the rule."""
    return _core.scenario_from_dict(dict(scenario), source)


def _scenario(scenario: ScenarioLike) -> Scenario:
    if isinstance(scenario, Scenario):
        return scenario
    if isinstance(scenario, Mapping):
        return scenario_from_dict(scenario)
    return load_scenario(scenario)


def _value_text(value: Any) -> str:
    # The text `--set name=value` would be given: floats in shortest round-trip form.
    if isinstance(value, bool):
        raise TypeError(f"a parameter value must be a number or a string, not {value!r}")
    if isinstance(value, (float, numpy.floating)):
        return repr(float(value))
    return str(value)


def solve(scenario: ScenarioLike, solver: str, **params: Any) -> Result:
    """Solves `scenario` (a Scenario, a file path or a dict) with `solver` as ``smoothbench solve
    --scenario F --solver S --set name=value ...`` does: the scenario's first setting, each
    keyword overriding one parameter; measured as a run measures a row. ValueError for an unknown
    solver or a bad parameter; RuntimeError when the scenario's plan block finds no path."""
    assignments = [f"{name}={_value_text(value)}" for name, value in params.items()]
    return Result(_core.solve(_scenario(scenario), solver, assignments))


def measure(scenario: ScenarioLike, segments: Any) -> Result:
    """The harness's metrics and constraint check of a path computed elsewhere, as ``smoothbench
    measure`` prints them: `segments` is a list of segment dicts (bench/io/path_json.hpp; numpy
    arrays welcome), a dict with "segments" (and optionally "solver"), or a Result. ValueError
    for a malformed segment or a path that cannot be measured."""
    origin = "measured"
    if isinstance(segments, Result):
        origin, segments = segments.solver, segments.segments
    elif isinstance(segments, Mapping):
        origin = segments.get("solver", origin)
        segments = segments["segments"]
    return Result(_core.measure(_scenario(scenario), list(segments), origin))


def register_solver(name: str, solve: Callable[[Dict[str, Any]], Dict[str, Any]],
                    description: str = "", parameters: Sequence[Mapping[str, Any]] = (),
                    capabilities: Optional[Mapping[str, Any]] = None) -> None:
    """Registers a solver written in Python for solve(), run() and solvers().

    `solve(request) -> response` speaks the external protocol (baselines/README.md, "The
    protocol") with dicts instead of JSON lines: request {"id", "scenario" (the file
    format; defaulted speeds left out), "params" (every declared parameter, defaults filled in)};
    response {"status", "message", "segments", optional "diagnostics", "summary",
    "solve_time_us"}. `parameters` and `capabilities` are those of an external solver's manifest
    (same keys, rules and messages). The answer is judged like any solver's: an ok path that
    misses the scenario's poses is constraint_violation; an exception raised by `solve` is an
    internal_error row naming it; in an isolated run (the default) each solve runs in a forked
    worker process, so a crash or a hang costs one row. Registering a name again replaces the
    earlier Python solver; a built-in name is refused."""
    manifest: Dict[str, Any] = {
        "name": name,
        "description": description or f"Python solver {getattr(solve, '__qualname__', name)}",
        "command": ["(a Python callable)"],
        "parameters": [dict(p) for p in parameters],
    }
    if capabilities is not None:
        manifest["capabilities"] = dict(capabilities)
    _core.register_solver(manifest, solve)


def _option_words(flag: str, value: Any) -> List[str]:
    if value is True:
        return [flag]
    if value is False or value is None:
        return []
    if isinstance(value, (list, tuple)):
        words: List[str] = []
        for item in value:
            words += [flag, _value_text(item)]
        return words
    return [flag, _value_text(value)]


def run(corpus: Union[PathLike, Sequence[PathLike], None], out: Optional[PathLike],
        solvers: Union[str, Sequence[str], None] = None, repetitions: int = 5,
        tables: Union[bool, PathLike] = True, **options: Any) -> pathlib.Path:
    """``smoothbench run`` in this process, registered Python solvers included; returns the
    output directory (results.csv, results.json, the report).

    `corpus`: a directory or file, or a list of them (None: the default corpus); `out`: the
    output directory (None: reports/latest); `solvers`: names (None: all); `repetitions`: timing
    samples per row (0: quality only); `tables`: True for the source tree's data/tables, False
    for --no-tables, a directory for --tables DIR. Every other option of
    ``smoothbench run`` by its name with "_" for "-": ``jobs=2``, ``isolate="off"`` (or False),
    ``set=["composite.w1=0.2"]``, ``sweep=[...]``, ``external=[...]``, ``min_time_ms=5``,
    ``solve_timeout=30``, ``solve_memory_mb=0``, ``shard="1/2"``, ``no_report=True``,
    ``figures="none"``, ``progress="never"``, ``resume=True``. A list value repeats the option. ValueError with the command's messages for bad options or a
    skipped corpus file (exit code 1); KeyboardInterrupt after SIGINT (the journal is kept)."""
    words = ["run"]
    if corpus is not None:
        corpora = [corpus] if isinstance(corpus, (str, os.PathLike)) else list(corpus)
        for item in corpora:
            words += ["--corpus", os.fspath(item)]
    if out is not None:
        words += ["--out", os.fspath(out)]
    if solvers is not None:
        names = [solvers] if isinstance(solvers, str) else list(solvers)
        words += ["--solvers", ",".join(names)]
    words += ["--repetitions", str(repetitions)]
    if tables is False:
        words.append("--no-tables")
    elif tables is not True:
        words += ["--tables", os.fspath(tables)]
    if "isolate" in options and isinstance(options["isolate"], bool):
        options["isolate"] = "on" if options["isolate"] else "off"
    for name, value in options.items():
        words += _option_words("--" + name.replace("_", "-"), value)
    in_process = options.get("isolate", "on") == "off"
    code, errors = _core.run_command(words, in_process)
    message = "\n".join(errors)
    if code == 0:
        return pathlib.Path(out if out is not None else "reports/latest")
    if code in (130, 143):
        raise KeyboardInterrupt(message)
    if code == 1:
        raise ValueError(message)
    raise RuntimeError(f"smoothbench run exited with code {code}: {message}")


_PANDAS_TYPES = {"real": "float64", "integer": "Int64", "text": "string"}


def read_results(directory: PathLike):
    """results.csv of a run (its directory, or the file), one row per CSV row, columns and types
    from the results schema (result_columns()): a pandas DataFrame when pandas is importable
    (real: float64 with NaN for absent, integer: nullable Int64, text: string; df.attrs["units"]
    and df.attrs["schema"]), else a list of dicts (absent values None)."""
    schema, values = _core.read_result_columns(os.fspath(directory))
    names = [column["name"] for column in schema]
    try:
        import pandas
    except ImportError:
        return [dict(zip(names, row)) for row in zip(*values)]
    data = {}
    for column, cells in zip(schema, values):
        if column["type"] == "real":
            cells = [math.nan if cell is None else cell for cell in cells]
        # A column type this package does not know yet keeps its Python values (object).
        data[column["name"]] = pandas.array(cells, dtype=_PANDAS_TYPES.get(column["type"], object))
    frame = pandas.DataFrame(data, columns=names)
    frame.attrs["units"] = {column["name"]: column["unit"] for column in schema}
    frame.attrs["schema"] = schema
    return frame
