#!/usr/bin/env python3
"""A tour of smoothbench from Python: one solve, a baseline written in Python registered with the
harness, a run over a corpus with sweeps of both, and the length-curvature trade-off drawn from
the results DataFrame.

    PYTHONPATH=build/release/python python3 bench/python/examples/tour.py [--corpus F ...]
        [--out DIR] [--repetitions N]

The plot (DIR/tradeoff.png) needs matplotlib (Debian python3-matplotlib); without it the tour
prints the table it would have drawn.
"""
import argparse
import pathlib

import numpy

import smoothbench

# Composite weightings w1 (stretch) against w2 = 1 (bend), and blends of the Python baseline.
W1 = [0, 0.05, 0.2, 0.5, 1, 2, 5, 20]
BLENDS = [0, 0.25, 0.5, 0.75, 1]


def heading(pose, dim):
    yaw = numpy.radians(pose.get("yaw_deg", 0.0))
    pitch = numpy.radians(pose.get("pitch_deg", 0.0)) if dim == 3 else 0.0
    u = numpy.array([numpy.cos(pitch) * numpy.cos(yaw), numpy.cos(pitch) * numpy.sin(yaw),
                     numpy.sin(pitch)])
    return u[:dim]


def hermite_blend(request):
    """A baseline in numpy: the degree-n Bézier whose end points and end tangents are the
    scenario's (p0, p1, p_{n-1}, p_n as the composite method fixes them), and whose interior
    points blend the elevated Hermite cubic (blend 0) with evenly spaced points on the segment
    p1 -> p_{n-1} (blend 1, shorter, sharper at the ends)."""
    scenario, blend = request["scenario"], request["params"]["blend"]
    start, goal, n = scenario["start"], scenario["goal"], scenario["degree"]
    p0, pn = numpy.array(start["position"], float), numpy.array(goal["position"], float)
    dim = len(p0)
    chord = numpy.linalg.norm(pn - p0)
    if chord == 0:
        return {"status": "invalid_input", "message": "start and goal coincide", "segments": []}
    v_s, v_f = start.get("speed", chord), goal.get("speed", chord)
    cubic = [p0, p0 + v_s / 3 * heading(start, dim), pn - v_f / 3 * heading(goal, dim), pn]
    points = [numpy.array(p) for p in cubic]
    while len(points) - 1 < n:  # degree elevation: the same curve
        m = len(points) - 1
        points = [points[0]] + [i / (m + 1) * points[i - 1] + (1 - i / (m + 1)) * points[i]
                                for i in range(1, m + 1)] + [points[m]]
    p1, pm = p0 + v_s / n * heading(start, dim), pn - v_f / n * heading(goal, dim)
    points[1], points[n - 1] = p1, pm  # exactly the fixed points the harness checks
    for i in range(2, n - 1):
        straight = p1 + (i - 1) / (n - 2) * (pm - p1)
        points[i] = (1 - blend) * points[i] + blend * straight
    return {"status": "ok", "message": "",
            "segments": [{"type": "bezier", "control_points": numpy.array(points)}],
            "summary": {"objective": float(blend)}}


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--corpus", action="append", help="scenario file or directory "
                        "(repeatable; default: data/scenarios/paper-ex1.json and paper-ex4.json)")
    parser.add_argument("--out", default="reports/tour", help="output directory")
    parser.add_argument("--repetitions", type=int, default=3, help="timing samples per row")
    args = parser.parse_args()
    source = pathlib.Path(smoothbench._core.source_directory)
    corpus = args.corpus or [source / "data/scenarios/paper-ex1.json",
                             source / "data/scenarios/paper-ex4.json"]
    print(f"smoothbench {smoothbench.__version__}; solvers:",
          ", ".join(s.name for s in smoothbench.solvers()))

    # One solve, the numbers of `smoothbench solve`.
    scenario = smoothbench.load_scenario(corpus[0])
    result = smoothbench.solve(scenario, "composite", w1=0.5, w2=0.5)
    print(result)
    print("control points:\n", result.control_points)

    # A baseline in Python, then a run with sweeps of both.
    smoothbench.register_solver(
        "py-hermite-blend", hermite_blend,
        "Hermite cubic elevated to degree n, interior points blended towards the chord (Python)",
        parameters=[{"name": "blend", "type": "real", "default": 0, "min": 0, "max": 1,
                     "description": "0: the Hermite cubic; 1: interior points on p1 -> p_{n-1}"}],
        capabilities={"method": "direct", "minimizes": "nothing: a blend of two fixed shapes"})
    checked = smoothbench.measure(scenario, hermite_blend(
        {"scenario": scenario.to_dict(), "params": {"blend": 0.5}})["segments"])
    print("measured blend 0.5:", checked.status, f"length {checked.metrics['length']:.4f} m")

    out = smoothbench.run(
        corpus, args.out, solvers=["composite", "dubins", "py-hermite-blend"],
        repetitions=args.repetitions, tables=False, figures="none", progress="never",
        sweep=["composite.w1=" + ",".join(map(str, W1)),
               "py-hermite-blend.blend=" + ",".join(map(str, BLENDS))],
        set=["composite.w2=1"])
    frame = smoothbench.read_results(out)
    # Every ok row: the scenarios' own settings, the sweeps (w1 against w2 = 1; the blends) and
    # dubins, a trade-off per scenario.
    rows = frame[frame.status == "ok"]
    table = rows[["scenario", "solver", "params", "length", "max_curvature", "time_median_us"]]
    print(table.to_string(index=False))

    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("matplotlib is not installed (Debian python3-matplotlib): no plot drawn")
        return
    scenarios = sorted(rows.scenario.unique())
    figure, axes = plt.subplots(1, len(scenarios), figsize=(5 * len(scenarios), 4), squeeze=False)
    for axis, name in zip(axes[0], scenarios):
        mine = rows[rows.scenario == name]
        for solver, marker in (("composite", "o-"), ("py-hermite-blend", "s--"), ("dubins", "^")):
            points = mine[mine.solver == solver].sort_values("length")
            axis.plot(points.length, points.max_curvature, marker, label=solver)
        axis.set_title(name)
        axis.set_xlabel(f"length [{frame.attrs['units']['length']}]")
        axis.set_ylabel(f"max curvature [{frame.attrs['units']['max_curvature']}]")
        axis.legend()
    figure.tight_layout()
    figure.savefig(pathlib.Path(out) / "tradeoff.png", dpi=100)
    print("wrote", pathlib.Path(out) / "tradeoff.png")


if __name__ == "__main__":
    main()
