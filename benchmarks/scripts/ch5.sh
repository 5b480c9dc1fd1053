#!/bin/sh
# Regenerates the results of docs/benchmarks.md: the book's ch. 5 configs (benchmarks/configs/*.cfg)
# through `singularis benchmark`, one Planner Arena db (BUILD_DIR/ch5.db), the comparison table and
# box plots (docs/benchmarks/*.png).
#   benchmarks/scripts/ch5.sh [RUNS [TIME_LIMIT [BUILD_DIR]]]      (default 5 runs, 10 s, build)
set -eu
runs=${1:-5}
limit=${2:-10}
build=${3:-build}
root=$(cd "$(dirname "$0")/../.." && pwd)
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
for config in "$root"/benchmarks/configs/*.cfg; do
  name=$(basename "$config" .cfg)
  nice -n 19 "$build/apps/singularis" benchmark "$config" --run-count "$runs" --time-limit "$limit" \
    --output "$out/$name.log" --quiet
done
results="$out/results.md"
"$root/benchmarks/scripts/report.py" "$out"/*.log --db "$build/ch5.db" \
  --markdown "$results" --plots "$root/docs/benchmarks" --image-base benchmarks
{
  echo "Measured on $(lscpu | sed -n 's/^Model name: *//p') ($(nproc) cores, shared), commit"
  echo "$(git -C "$root" rev-parse --short HEAD), $(date -u +%Y-%m-%d), $runs runs of at most $limit s per planner."
  echo
  cat "$results"
} > "$out/section.md"
# Replace what lies between the markers of docs/benchmarks.md.
/usr/bin/python3 - "$root/docs/benchmarks.md" "$out/section.md" <<'PY'
import sys
doc, section = open(sys.argv[1]).read(), open(sys.argv[2]).read()
begin, end = "<!-- results begin -->\n", "<!-- results end -->"
head, rest = doc.split(begin)
open(sys.argv[1], "w").write(head + begin + section + end + rest.split(end, 1)[1])
PY
