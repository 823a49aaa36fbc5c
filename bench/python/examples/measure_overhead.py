#!/usr/bin/env python3
"""What the Python layer costs, measured (issue 22, item 5):

1. A registered Python solver against the same solver as a JSON-Lines external process: the
   example external solver baselines/external/hermite_cubic.py, once through its manifest
   (hermite-cubic) and once registered in process (py-hermite, calling the same solve()), timed
   by the same run (its timing pass: time_median_us is the solve() call the harness sees).
2. smoothbench.solve() from Python against the C++ Solver::solve of the same row (the run's
   time_median_us) and against the executable `smoothbench solve` as a process.

    PYTHONPATH=build/release/python python3 bench/python/examples/measure_overhead.py \
        [--cli build/release/bench/smoothbench] [--out DIR]
"""
import argparse
import importlib.util
import pathlib
import statistics
import subprocess
import tempfile
import time

import smoothbench


def per_call_us(function, min_seconds=1.0):
    """Median over 5 samples of the per-call time, each sample >= min_seconds / 5."""
    calls = 1
    while True:
        began = time.perf_counter()
        for _ in range(calls):
            function()
        if time.perf_counter() - began >= min_seconds / 5:
            break
        calls *= 2
    samples = []
    for _ in range(5):
        began = time.perf_counter()
        for _ in range(calls):
            function()
        samples.append((time.perf_counter() - began) / calls * 1e6)
    return statistics.median(samples)


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("--cli", help="the smoothbench executable (for the process comparison)")
    parser.add_argument("--out", default=None, help="run directory (default: a temporary one)")
    args = parser.parse_args()
    source = pathlib.Path(smoothbench._core.source_directory)
    out = pathlib.Path(args.out or tempfile.mkdtemp(prefix="smoothbench-overhead-"))

    spec = importlib.util.spec_from_file_location(
        "hermite_cubic", source / "baselines/external/hermite_cubic.py")
    hermite_cubic = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(hermite_cubic)

    def hermite(request):
        status, message, points = hermite_cubic.solve(request["scenario"], request["params"])
        return {"status": status, "message": message,
                "segments": [{"type": "bezier", "control_points": points}] if points else [],
                "diagnostics": {"control_points": len(points) if points else 0}}

    smoothbench.register_solver(
        "py-hermite", hermite, "hermite_cubic.py's solve() registered in process",
        [{"name": "elevate", "type": "choice", "choices": ["no", "yes"], "default": "no",
          "description": "yes: degree-elevated"}], {"method": "direct"})

    frame = smoothbench.read_results(smoothbench.run(
        None, out, solvers=["composite", "hermite-cubic", "py-hermite"], tables=False,
        no_report=True, progress="never", repetitions=20, min_time_ms=20,
        external=[str(source / "baselines/external/hermite-cubic.json")],
        sweep=["hermite-cubic.elevate=yes", "py-hermite.elevate=yes"]))
    ok = frame[frame.status == "ok"]

    def medians(solver):
        rows = ok[ok.solver == solver].set_index(["scenario", "params"])
        return rows.time_median_us

    external, python = medians("hermite-cubic"), medians("py-hermite")
    both = external.index.intersection(python.index)
    ratios = (external[both] / python[both]).sort_values()
    print(f"1. {len(both)} rows, time_median_us per solve (median over rows [min, max]):")
    for name, series in (("external process (JSON Lines)", external[both]),
                         ("registered Python solver", python[both])):
        print(f"   {name:32} {series.median():8.2f} us  [{series.min():.2f}, {series.max():.2f}]")
    print(f"   external / registered: median {ratios.median():.2f}x "
          f"[{ratios.min():.2f}, {ratios.max():.2f}]")

    print("2. composite on paper-ex4 and ex-basic-2d-deg6 (first setting):")
    composite = ok[(ok.solver == "composite") & (ok.setting == "scenario[0]")].set_index(
        "scenario")
    for name in ("paper-ex4", "ex-basic-2d-deg6"):
        file = source / "data/scenarios" / f"{name}.json"
        scenario = smoothbench.load_scenario(file)
        core = composite.loc[name].time_median_us
        total = per_call_us(lambda: smoothbench.solve(scenario, "composite"))
        bare = per_call_us(lambda: smoothbench._core.solve(scenario, "composite", []))
        document = smoothbench._core.solve(scenario, "composite", [])
        wrap = per_call_us(lambda: smoothbench.Result(document))
        segments = document["segments"]
        metrics = per_call_us(lambda: smoothbench._core.measure(scenario, segments, "x"))
        line = (f"   {name}: Solver::solve {core:.3f} us (the run's time_median_us); "
                f"smoothbench.solve {total:.1f} us = _core.solve {bare:.1f} us + Result "
                f"{wrap:.1f} us; _core.measure of the same path (the harness's metrics, the "
                f"JSON object, its conversion) {metrics:.1f} us")
        if args.cli:
            process = per_call_us(lambda: subprocess.run(
                [args.cli, "solve", "--scenario", str(file), "--solver", "composite"],
                capture_output=True, check=True), min_seconds=2.0)
            line += f"; `smoothbench solve` process {process / 1000:.1f} ms"
        print(line)


if __name__ == "__main__":
    main()
