#!/bin/bash
# A submission handed in again with one file changed: `grader grade --reuse` grades that exercise
# (and those built on it) and keeps the others, against grading it all, in the same run, in the
# sandbox, under a seed, as `grader batch` grades it. ROUNDS of each, alternating; prints medians
# and their ratio.
# Usage: bench/resubmission.sh [ROUNDS] [FILE]  (default 5, matrices.cpp: an exercise nothing builds on)
set -eu
rounds=${1:-5}
file=${2:-matrices.cpp}
repository=$(git -C "$(dirname "$0")/.." rev-parse --show-toplevel)
grader=$repository/build/grader
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
chmod 711 "$work"
cp -r "$repository/solutions" "$work/submission"
grade() { "$grader" grade --source "$work/submission" --out "$work/out" --seed alice --sandbox auto --summary "$@" > "$work/log" 2>&1; }
seconds() { local start end; start=$(date +%s.%N); "$@"; end=$(date +%s.%N); awk -v e="$end" -v s="$start" 'BEGIN { print e - s }'; }
median() { sort -n | awk '{ v[NR] = $1 } END { print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }'; }
grade
whole=() again=()
for round in $(seq "$rounds"); do
  cp "$work/out/report.json" "$work/out/earlier.json"
  echo "// handed in again ($round)" >> "$work/submission/$file"
  again+=("$(seconds grade --reuse "$work/out/earlier.json")")
  grep -q "kept from the earlier report" "$work/log" || { echo "nothing was kept:"; cat "$work/log"; exit 1; }
  whole+=("$(seconds grade)")
done
w=$(printf '%s\n' "${whole[@]}" | median)
a=$(printf '%s\n' "${again[@]}" | median)
printf '%s rounds, %s cores, medians: the whole submission %.2f s; one file (%s) changed, with --reuse, %.2f s: %.1fx faster\n' \
  "$rounds" "$(nproc)" "$w" "$file" "$a" "$(awk -v w="$w" -v a="$a" 'BEGIN { print w / a }')"
