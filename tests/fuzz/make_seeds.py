#!/usr/bin/env python3
"""Writes the fuzzers' small seed files under tests/fuzz/seeds/ from reports/reference/.

The reference results.json is ~0.7 MB: too large an input to mutate quickly, so the seeds are
single rows (one of each solver, status and path shape) in the same file format, and a few rows
of results.csv. Scenario and table seeds are data/ itself. Run from the repository root after the
reference changes:  python3 tests/fuzz/make_seeds.py
"""
import json
import pathlib

root = pathlib.Path(__file__).resolve().parents[2]
seeds = root / "tests" / "fuzz" / "seeds"
reference = json.loads((root / "reports" / "reference" / "results.json").read_text())

picked, seen = [], set()
for row in reference["rows"]:
    key = (row["solver"], row["status"], len(row["path"] or []) > 1)
    if key not in seen:
        seen.add(key)
        picked.append(row)

for folder in ("results_json", "results_csv", "path_json"):
    (seeds / folder).mkdir(parents=True, exist_ok=True)
    for old in (seeds / folder).iterdir():
        old.unlink()

for i, row in enumerate(picked):
    one = {"header": reference["header"], "schema": reference["schema"], "rows": [row]}
    name = f"{i:02d}-{row['solver']}-{row['status']}"
    (seeds / "results_json" / f"{name}.json").write_text(json.dumps(one, separators=(",", ":")))
    if row["path"]:
        (seeds / "path_json" / f"{name}.json").write_text(
            json.dumps(row["path"], separators=(",", ":")))

lines = (root / "reports" / "reference" / "results.csv").read_text().splitlines(True)
step = max(1, (len(lines) - 1) // 8)
for i in range(8):
    chunk = lines[1 + i * step: 1 + i * step + 3]
    (seeds / "results_csv" / f"rows-{i}.csv").write_text(lines[0] + "".join(chunk))
