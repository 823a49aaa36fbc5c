#!/usr/bin/env bash
# Mutation run over tests/mutation/mutants.txt (see run_mutants.py for what it does and the
# options). Not part of ctest: a manual check of the suite's strength (tests/README.md,
# "Mutation testing").
#   tests/mutation/run_mutants.sh            all mutants
#   tests/mutation/run_mutants.sh M03 M17    these only
#   tests/mutation/run_mutants.sh --check    every original snippet found exactly once
#   tests/mutation/run_mutants.sh --mutants=tests/mutation/mutants-issue25.txt   another set
set -euo pipefail
exec python3 "$(dirname "${BASH_SOURCE[0]}")/run_mutants.py" "$@"
