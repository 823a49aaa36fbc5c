#!/usr/bin/env bash
# Regenerates reports/reference-families/: the paper's claims at scale (issue 11 item 5).
#
#   bash bench/reference-families.sh            # from anywhere; needs a built smoothbench
#
# 1. generates the families random-2d and random-3d, COUNT scenarios each (default 1000, seed 1;
#    the same files on every platform),
# 2. runs every solver on them (each scenario's settings: composite at the four weightings the
#    families carry, one row of every other solver; plus any table of data/tables that names the
#    scenarios) with timing, as SHARDS shards side by side (default 2, one per core, each
#    --jobs 1), so that the serial timing pass of each shard has a core of its own; the tables
#    are data/tables plus a generated frontier table for claim (8) (see below),
# 3. merges the shards into reports/reference-families/ (results.csv, results.json, report.md
#    with the claims section and the verdicts, CSVs, figures of the first 20 scenarios), and
#    compresses results.csv and claim_evaluations.csv (.gz: what is committed of them).
#
# Timing: --repetitions 1 --min-time-ms 0. Every ok row gets the harness's untimed solve and its
# calibration (batches doubled until one takes >= 20 us) and then one sample: time_median_us is
# that sample's time per solve. The iterative baselines take 3 solves each in the timing pass
# instead of 7 (warm-up, calibration and the default --repetitions 5); claim (6) compares ratios of 1000x, far above the
# spread of one sample. Two timing loops run at once (one per shard, on a core each): compare
# timings within this run only.
#
# Environment: SMOOTHBENCH (the executable; default build/run/bench/smoothbench, else
# build/release/bench/smoothbench), COUNT, SEED, SHARDS, FRONTIER_COUNT, OUT (default
# reports/reference-families), WORK (default build/reference-families: the generated corpus,
# the shards and their logs, git-ignored). Extra arguments are passed to every `run`.
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$root"

binary="${SMOOTHBENCH:-}"
if [[ -z "$binary" ]]; then
  for candidate in build/run/bench/smoothbench build/release/bench/smoothbench; do
    if [[ -x "$candidate" ]]; then
      binary="$candidate"
      break
    fi
  done
fi
if [[ -z "$binary" || ! -x "$binary" ]]; then
  echo "reference-families: no smoothbench executable; build one first" \
    "(cmake --preset run && cmake --build --preset run) or set SMOOTHBENCH" >&2
  exit 1
fi

count="${COUNT:-1000}"
seed="${SEED:-1}"
shards="${SHARDS:-2}"
frontier_count="${FRONTIER_COUNT:-250}"
out="${OUT:-reports/reference-families}"
work="${WORK:-build/reference-families}"

rm -rf "$work"
mkdir -p "$work/corpus"
for family in random-2d random-3d; do
  "$binary" generate --family "$family" --count "$count" --seed "$seed" \
    --out "$work/corpus/$family"
done

# The tables: data/tables, plus one generated `distance` table naming every generated scenario,
# so that claim (8) (frontier-excess-below-5-percent) is decided on the families: for the
# balanced composite setting (w1, w2) = (0.5, 0.5), a bounded-curvature row with kappa_max = that
# row's max curvature (the derived-parameter mechanism of data/tables/frontier.json; untimed).
# One setting, not all four, and on the first FRONTIER_COUNT scenarios of each family (default
# 250): the bound is active there, which makes these solves far dearer than the scenario setting's
# (on all 2000 scenarios they took ~7.5 min of the 2 cores' quality passes, 2026-12-24).
mkdir -p "$work/tables"
cp data/tables/*.json "$work/tables/"
python3 - "$work/corpus" "$work/tables/frontier-families.json" "$frontier_count" <<'PY'
import json, pathlib, sys
corpus, out, count = pathlib.Path(sys.argv[1]), sys.argv[2], int(sys.argv[3])
names = []
for family in sorted(d for d in corpus.iterdir() if d.is_dir()):
    family_names = sorted(json.loads(f.read_text())["name"] for f in family.glob("*.json"))
    names += family_names[:count]
composite = "Proposed, w1 = 0.5, w2 = 0.5"
frontier = "Frontier at κmax of w1 = 0.5, w2 = 0.5"
table = {
    "id": "frontier-families",
    "kind": "distance",
    "title": "Distance to the frontier on the families: the balanced composite setting against "
             "the shortest curve of the family at the same κmax",
    "paper_reference": "Cao et al. 2025, section 8 (the composite energy balances length and "
                       "smoothness); claim frontier-excess-below-5-percent",
    "notes": f"Written by bench/reference-families.sh for the first {count} generated scenarios "
             "of each family: the frontier "
             "row is bounded-curvature with kappa_max = the max curvature of the composite row "
             "(w1 = 0.5, w2 = 0.5) on the same scenario. The frontier rows are not timed.",
    "scenarios": names,
    "columns": ["length", "max_curvature"],
    "rows": [
        {"label": composite, "solver": "composite", "params": {"w1": 0.5, "w2": 0.5},
         "excess_over": [frontier]},
        {"label": frontier, "solver": "bounded-curvature",
         "params": {"kappa_max": {"from_row": composite, "metric": "max_curvature",
                                  "transform": "identity"}},
         "timed": False},
    ],
}
pathlib.Path(out).write_text(json.dumps(table, indent=2, ensure_ascii=False) + "\n")
PY

started=$SECONDS
pids=()
for ((k = 1; k <= shards; ++k)); do
  "$binary" run --corpus "$work/corpus" --tables "$work/tables" --shard "$k/$shards" --jobs 1 \
    --repetitions 1 --min-time-ms 0 --progress always --out "$work/shard-$k" "$@" \
    >"$work/shard-$k.log" 2>&1 &
  pids+=($!)
done
failed=0
for ((k = 1; k <= shards; ++k)); do
  if ! wait "${pids[k - 1]}"; then
    echo "reference-families: shard $k/$shards failed; see $work/shard-$k.log" >&2
    failed=1
  fi
done
((failed == 0)) || exit 1

shard_dirs=()
for ((k = 1; k <= shards; ++k)); do shard_dirs+=("$work/shard-$k"); done
"$binary" merge --tables "$work/tables" --out "$out" "${shard_dirs[@]}"
# What is committed of it (reports/README.md): report.md, the claims and the summary tables; the
# per-row files as deterministic gzip (-n: no name or date in the header), the rest git-ignored.
for file in results.csv claim_evaluations.csv; do
  gzip -n -9 -c "$out/$file" >"$out/$file.gz"
done
echo "reference-families: $((2 * count)) scenarios, $shards shards, runs and merge took" \
  "$((SECONDS - started)) s; wrote $out"
