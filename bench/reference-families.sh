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
#    --jobs 1), so that the serial timing pass of each shard has a core of its own,
# 3. merges the shards into reports/reference-families/ (results.csv, results.json, report.md
#    with the claims section, CSVs, figures of the first 20 scenarios).
#
# Timing: --repetitions 1 --min-time-ms 0. Every ok row gets the harness's untimed solve and its
# calibration (batches doubled until one takes >= 20 us) and then one sample: time_median_us is
# that sample's time per solve. The iterative baselines take 3 solves each in the timing pass
# instead of 7 (warm-up, calibration and the default --repetitions 5); claim (6) compares ratios of 1000x, far above the
# spread of one sample. Two timing loops run at once (one per shard, on a core each): compare
# timings within this run only.
#
# Environment: SMOOTHBENCH (the executable; default build/run/bench/smoothbench, else
# build/release/bench/smoothbench), COUNT, SEED, SHARDS, OUT (default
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
out="${OUT:-reports/reference-families}"
work="${WORK:-build/reference-families}"

rm -rf "$work"
mkdir -p "$work/corpus"
for family in random-2d random-3d; do
  "$binary" generate --family "$family" --count "$count" --seed "$seed" \
    --out "$work/corpus/$family"
done

started=$SECONDS
pids=()
for ((k = 1; k <= shards; ++k)); do
  "$binary" run --corpus "$work/corpus" --shard "$k/$shards" --jobs 1 \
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
"$binary" merge --out "$out" "${shard_dirs[@]}"
echo "reference-families: $((2 * count)) scenarios, $shards shards, runs and merge took" \
  "$((SECONDS - started)) s; wrote $out"
