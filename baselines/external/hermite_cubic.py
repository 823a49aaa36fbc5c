#!/usr/bin/env python3
"""An external smoothbench solver in Python (standard library only): the cubic Bezier Hermite
curve of the scenario's end poses, optionally degree-elevated to the scenario's degree.

Protocol (baselines/README.md, "The protocol"): one JSON object per line on stdin,
{"id": N, "scenario": {...}, "params": {...}}; one JSON object per line on stdout, flushed,
{"id": N, "status": "...", "message": "...", "segments": [...], "diagnostics": {...},
"solve_time_us": T}. The process serves requests until its stdin ends.

The curve: p0 = start, p3 = goal, p1 = p0 + (v_s / 3) u_s, p2 = p3 - (v_f / 3) u_f, so that
P'(0) = v_s u_s and P'(1) = v_f u_f, with u(yaw, pitch) = (cos pitch cos yaw, cos pitch sin yaw,
sin pitch) (2D: (cos yaw, sin yaw)) and v the pose's speed, or the chord |goal - start|.
"""
import json
import math
import sys
import time


def heading(pose, dim):
    yaw = math.radians(pose.get("yaw_deg", 0.0))
    pitch = math.radians(pose.get("pitch_deg", 0.0)) if dim == 3 else 0.0
    u = [math.cos(pitch) * math.cos(yaw), math.cos(pitch) * math.sin(yaw), math.sin(pitch)]
    return u[:dim]


def elevate(points, degree):
    """Degree elevation: the same curve with one more control point, repeated up to `degree`."""
    while len(points) - 1 < degree:
        n = len(points) - 1
        dim = len(points[0])
        raised = [points[0]]
        for i in range(1, n + 1):
            a = i / (n + 1)
            raised.append([a * points[i - 1][k] + (1 - a) * points[i][k] for k in range(dim)])
        raised.append(points[n])
        points = raised
    return points


def solve(scenario, params):
    start, goal = scenario["start"], scenario["goal"]
    p0, p3 = start["position"], goal["position"]
    dim = len(p0)
    if scenario.get("waypoints"):
        return "unsupported", "waypoints are not handled by the cubic Hermite curve", None
    chord = math.dist(p0, p3)
    v_s = start.get("speed", chord)
    v_f = goal.get("speed", chord)
    if v_s <= 0 or v_f <= 0:
        return "invalid_input", "an end speed is 0 (start and goal coincide)", None
    u_s, u_f = heading(start, dim), heading(goal, dim)
    p1 = [p0[k] + v_s / 3 * u_s[k] for k in range(dim)]
    p2 = [p3[k] - v_f / 3 * u_f[k] for k in range(dim)]
    points = [list(p0), p1, p2, list(p3)]
    if params.get("elevate") == "yes":
        points = elevate(points, scenario["degree"])
    return "ok", "", points


def main():
    for line in sys.stdin:
        if not line.strip():
            continue
        request = json.loads(line)
        began = time.perf_counter()
        status, message, points = solve(request["scenario"], request.get("params", {}))
        answer = {
            "id": request["id"],
            "status": status,
            "message": message,
            "segments": [{"type": "bezier", "control_points": points}] if points else [],
            "diagnostics": {"control_points": len(points) if points else 0},
            "solve_time_us": (time.perf_counter() - began) * 1e6,
        }
        sys.stdout.write(json.dumps(answer) + "\n")
        sys.stdout.flush()


if __name__ == "__main__":
    main()
