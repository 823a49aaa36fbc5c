#!/usr/bin/env python3
"""Time per segment of the composite chain's joint solve, 10 to 10^6 segments (issue 24, item 1).

Runs BM_ChainJointSolve of smoothbench_microbench (Google Benchmark, JSON output), or reads a JSON
file it wrote, and writes an SVG figure: CPU time per segment (ns) against the number of segments
(log scale), with the peak heap per segment (counter bytes_per_segment) as labels. Python standard
library only.

  python3 bench/microbench/chain_scaling_figure.py \
      --microbench build/release/bench/smoothbench_microbench \
      --json reports/chain-scaling/chain_joint_solve.json \
      --svg reports/chain-scaling/chain_time_per_segment.svg
  (with --from-json the benchmark is not run; the JSON file is read)
"""
import argparse
import json
import math
import subprocess
import sys


def run_benchmark(microbench, json_path, repetitions, min_time):
    command = [
        microbench,
        "--benchmark_filter=BM_ChainJointSolve/",
        f"--benchmark_repetitions={repetitions}",
        "--benchmark_report_aggregates_only=true",
        f"--benchmark_min_time={min_time}",
        "--benchmark_format=json",
        f"--benchmark_out={json_path}",
        "--benchmark_out_format=json",
    ]
    subprocess.run(command, check=True, stdout=subprocess.DEVNULL)


def read_points(json_path):
    with open(json_path) as f:
        data = json.load(f)
    points = {}
    for b in data["benchmarks"]:
        name = b["name"]
        if not name.startswith("BM_ChainJointSolve/segments:"):
            continue
        if b.get("run_type") == "aggregate" and b.get("aggregate_name") != "median":
            continue
        segments = int(name.split("segments:")[1].split("_")[0].split("/")[0])
        scale = {"ns": 1.0, "us": 1e3, "ms": 1e6, "s": 1e9}[b.get("time_unit", "ns")]
        points[segments] = {
            "ns_per_segment": b["cpu_time"] * scale / segments,
            "bytes_per_segment": b.get("bytes_per_segment", float("nan")),
        }
    return data.get("context", {}), [(s, points[s]) for s in sorted(points)]


def svg_figure(context, points):
    width, height = 720, 440
    left, right, top, bottom = 80, 30, 60, 70
    xs = [math.log10(s) for s, _ in points]
    ys = [p["ns_per_segment"] for _, p in points]
    # Half a decade of margin on both sides, so that no point or label sits on an axis.
    x_min, x_max = math.floor(min(xs)) - 0.5, math.ceil(max(xs)) + 0.5
    y_max = max(ys) * 1.25
    step = 10 ** math.floor(math.log10(y_max / 5))
    step = next(k * step for k in (1, 2, 5, 10) if y_max / (k * step) <= 6)
    y_max = step * math.ceil(y_max / step)

    def px(x):
        return left + (x - x_min) / (x_max - x_min) * (width - left - right)

    def py(y):
        return top + (1 - y / y_max) * (height - top - bottom)

    out = [
        f'<svg xmlns="http://www.w3.org/2000/svg" width="{width}" height="{height}" '
        f'viewBox="0 0 {width} {height}" font-family="sans-serif" font-size="13">',
        f'<rect width="{width}" height="{height}" fill="white"/>',
        f'<text x="{width / 2}" y="24" text-anchor="middle" font-size="16">'
        "Composite chain, joint solve: CPU time per segment</text>",
        f'<text x="{width / 2}" y="44" text-anchor="middle" font-size="12" fill="#555">'
        "degree 8, 2D, w = (0.2, 0.8); assemble + banded Cholesky + solve + control points "
        "(BM_ChainJointSolve, median)</text>",
    ]
    y = 0.0
    while y <= y_max + 1e-9:
        out.append(f'<line x1="{left}" y1="{py(y):.1f}" x2="{width - right}" y2="{py(y):.1f}" '
                   'stroke="#ddd"/>')
        out.append(f'<text x="{left - 8}" y="{py(y) + 4:.1f}" text-anchor="end">{y:g}</text>')
        y += step
    for e in range(math.ceil(x_min), math.floor(x_max) + 1):
        out.append(f'<line x1="{px(e):.1f}" y1="{top}" x2="{px(e):.1f}" y2="{height - bottom}" '
                   'stroke="#ddd"/>')
        out.append(f'<text x="{px(e):.1f}" y="{height - bottom + 20}" text-anchor="middle">'
                   f'10<tspan dy="-6" font-size="10">{e}</tspan></text>')
    out.append(f'<line x1="{left}" y1="{height - bottom}" x2="{width - right}" '
               f'y2="{height - bottom}" stroke="black"/>')
    out.append(f'<line x1="{left}" y1="{top}" x2="{left}" y2="{height - bottom}" stroke="black"/>')
    out.append(f'<text x="{(left + width - right) / 2}" y="{height - 22}" text-anchor="middle">'
               "segments (log scale)</text>")
    out.append(f'<text x="22" y="{(top + height - bottom) / 2}" text-anchor="middle" '
               f'transform="rotate(-90 22 {(top + height - bottom) / 2})">'
               "CPU time per segment (ns)</text>")
    path = " ".join(f"{'M' if i == 0 else 'L'}{px(x):.1f},{py(y):.1f}"
                    for i, (x, y) in enumerate(zip(xs, ys)))
    out.append(f'<path d="{path}" fill="none" stroke="#1f5fa8" stroke-width="2"/>')
    for i, ((s, p), x, y) in enumerate(zip(points, xs, ys)):
        # Neighbours closer than a label's width alternate their labels' heights.
        close = i > 0 and px(x) - px(xs[i - 1]) < 60 and i % 2 == 1
        out.append(f'<circle cx="{px(x):.1f}" cy="{py(y):.1f}" r="4" fill="#1f5fa8"/>')
        out.append(f'<text x="{px(x):.1f}" y="{py(y) - (26 if close else 10):.1f}" '
                   f'text-anchor="middle" font-size="11">{y:.0f} ns</text>')
        out.append(f'<text x="{px(x):.1f}" y="{py(y) + (32 if close else 18):.1f}" '
                   f'text-anchor="middle" font-size="10" fill="#777">'
                   f'{p["bytes_per_segment"]:.0f} B</text>')
    host = context.get("host_name", "?")
    load = context.get("load_avg", [])
    load_text = ", load " + "/".join(f"{v:.1f}" for v in load) if load else ""
    out.append(f'<text x="{width - right}" y="{height - 6}" text-anchor="end" font-size="10" '
               f'fill="#777">labels below the points: peak heap per segment; '
               f'{context.get("num_cpus", "?")} CPUs{load_text}</text>')
    out.append("</svg>")
    return "\n".join(out) + "\n"


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--microbench", default="build/release/bench/smoothbench_microbench")
    parser.add_argument("--json", default="reports/chain-scaling/chain_joint_solve.json")
    parser.add_argument("--svg", default="reports/chain-scaling/chain_time_per_segment.svg")
    parser.add_argument("--from-json", action="store_true", help="read --json, do not run")
    parser.add_argument("--repetitions", type=int, default=3)
    parser.add_argument("--min-time", type=float, default=1.0)
    args = parser.parse_args()
    if not args.from_json:
        run_benchmark(args.microbench, args.json, args.repetitions, args.min_time)
    context, points = read_points(args.json)
    if not points:
        sys.exit(f"no BM_ChainJointSolve results in {args.json}")
    with open(args.svg, "w") as f:
        f.write(svg_figure(context, points))
    for s, p in points:
        print(f"{s:>8} segments: {p['ns_per_segment']:8.1f} ns/segment, "
              f"{p['bytes_per_segment']:6.0f} bytes/segment")


if __name__ == "__main__":
    main()
