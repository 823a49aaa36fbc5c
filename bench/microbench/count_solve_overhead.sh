#!/usr/bin/env bash
# Instructions per call (valgrind's callgrind: independent of machine load) of the composite
# Solver::solve end to end against the bare cold solve it wraps, n = 6, 2D (issue 7's target:
# at most 1.5x). Counts inclusive instructions per call of Solver::solve from
# BM_CompositeSolverSolve (plus the heap frees its loop makes destroying the Result) and of
# solveCompositeInPlace from BM_CompositeCold; then the whole benchmark functions per iteration
# (their loops, the Result's inlined destruction and the set-up).
#   bench/microbench/count_solve_overhead.sh [build/release/bench/smoothbench_microbench]
set -euo pipefail
bench=${1:-build/release/bench/smoothbench_microbench}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
valgrind --tool=callgrind --callgrind-out-file="$out/cg.out" "$bench" \
  --benchmark_filter='BM_Composite(Cold|SolverSolve)/n:6/dim:2$' --benchmark_min_time=0.3 \
  >"$out/run.log" 2>&1
callgrind_annotate --inclusive=yes --tree=caller --threshold=100 "$out/cg.out" >"$out/tree.txt" 2>/dev/null
python3 - "$out/tree.txt" <<'PY'
import re, sys
text = open(sys.argv[1]).read()
# "<cost> (<pct>)  < <file>:<caller> (<calls>x)" lines precede the "*" line of the callee.
def calls(callee, caller):
    cost = count = 0
    for block in text.split("\n\n"):
        lines = block.strip().splitlines()
        star = [l for l in lines if re.search(r"\*\s+\S*" + re.escape(callee), l)]
        if not star:
            continue
        for l in lines:
            m = re.match(r"\s*([\d,]+) .*<\s.*" + re.escape(caller) + r".*\((\d[\d,]*)x\)", l)
            if m:
                cost += int(m.group(1).replace(",", ""))
                count += int(m.group(2).replace(",", ""))
    return cost, count
cold_cost, cold_calls = calls("smoothbench::solveCompositeInPlace(Eigen::Matrix<double, -1, -1, 1, 21, 3>&, unsigned int, smoothbench::CompositeWeights const&)", "BM_CompositeCold")
solve_cost, solve_calls = calls("smoothbench::Solver::solve(", "BM_CompositeSolverSolve")
free_cost, _ = calls("operator delete(", "BM_CompositeSolverSolve")
if min(cold_calls, solve_calls) < 500:
    sys.exit(f"too few iterations ({cold_calls}, {solve_calls}) for a per-call figure: the machine "
             "is too slow under valgrind; raise --benchmark_min_time in this script")
cold = cold_cost / cold_calls
solve = (solve_cost + free_cost) / solve_calls
print(f"cold solve          {cold:8.0f} instructions per call ({cold_calls} calls)")
print(f"Solver::solve       {solve:8.0f} instructions per call ({solve_calls} calls,"
      f" {free_cost / solve_calls:.0f} of them freeing the Result)")
print(f"ratio               {solve / cold:8.3f}")
# The whole benchmark functions (loop, the Result's inlined destruction, set-up) per iteration.
def inclusive(function):
    m = re.search(r"^\s*([\d,]+) \([^)]*\)\s+\*\s+.*" + re.escape(function), text, re.M)
    return int(m.group(1).replace(",", "")) if m else 0
cold_loop = inclusive("BM_CompositeCold(") / cold_calls
solve_loop = inclusive("BM_CompositeSolverSolve(") / solve_calls
print(f"whole loops         {cold_loop:8.0f} / {solve_loop:.0f} per iteration, ratio"
      f" {solve_loop / cold_loop:.3f}")
PY
