#!/usr/bin/env bash
# Every backticked path in the repository's own .md files must exist (relative to the repo root or
# to the .md file's folder). Generated paths (build/, reports/latest|scratch, run outputs) and
# placeholders (<...>, *, $) are skipped.
cd "${1:-$(dirname "$0")/../..}" || exit 2
missing=0; checked=0
while IFS= read -r md; do
  dir=$(dirname "$md")
  while IFS= read -r tok; do
    p=${tok%%:*}; p=${p%%#*}; p=${p%/}
    case "$p" in
      ''|*' '*|*'<'*|*'*'*|*'$'*|*'{'*|*'='*|*'…'*|http*|-*) continue;;
      build/*|build|./build/*|reports/latest*|reports/scratch*|reports/py*|reports/mine*|shards/*|gen|gen/*|/tmp/*|../shared/*|d.json|my/*|solver.py) continue;;
    esac
    case "$p" in
      */*|*.cpp|*.hpp|*.json|*.md|*.py|*.sh|*.txt|*.svg|*.csv|*.cmake|*.gz|*.in|*.jsonl) ;;
      *) continue;;
    esac
    checked=$((checked+1))
    if [ -e "$p" ] || [ -e "$dir/$p" ] || [ -e "data/scenarios/$p" ] || [ -e "data/tables/$p" ] \
       || [ -n "$(git ls-files "*/$p" | head -1)" ]; then continue; fi
    echo "MISSING $md: $tok"; missing=$((missing+1))
  done < <(grep -o '`[^`]*`' "$md" | tr -d '`' | sort -u)
done < <(git ls-files '*.md' | grep -v -e '^reports/reference' -e '/golden/')
echo "checked $checked backticked paths, $missing missing"
[ "$missing" -eq 0 ]
