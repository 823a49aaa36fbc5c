#!/usr/bin/env python3
"""A test-only external solver that fills every optional field of the response (message, summary
with iterations, evaluations and objective, solve_time_us, diagnostics of each type) and echoes
the request's scenario fields and params in its diagnostics (as JSON text), so a test can check
that each field is sent and that each answered field reaches the result row."""
import json
import sys

for line in sys.stdin:
    request = json.loads(line)
    scenario, params = request["scenario"], request["params"]
    points = [scenario["start"]["position"]]
    points += [w["position"] for w in scenario.get("waypoints", [])]
    points.append(scenario["goal"]["position"])
    segments = [{"type": "line", "start": a, "end": b} for a, b in zip(points, points[1:])]
    answer = {"id": request["id"], "status": params["status"],
              "message": "answered " + params["status"], "segments": segments,
              "diagnostics": {"an_integer": 3, "a_number": 0.25, "a_text": "hello",
                              "echo_scenario": json.dumps(scenario, sort_keys=True),
                              "echo_params": json.dumps(params, sort_keys=True)},
              "solve_time_us": 12.5}
    if params["summary"] == "full":
        answer["summary"] = {"iterations": 7, "evaluations": 11, "objective": 2.5}
    elif params["summary"] == "non-finite":
        answer["summary"] = {"objective": "inf"}
    sys.stdout.write(json.dumps(answer) + "\n")
    sys.stdout.flush()
