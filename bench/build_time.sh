#!/bin/bash
# The harness's build time at some commits, one after the other: a fresh clone of this repository
# each, no ccache, `cmake --build --target grader` then everything (tests, benchmarks). A commit
# may be REV+unity: the revision with f113924's unity build of each exercise's judge applied (how
# the layout by exercise was measured against a10d769 in the README).
# Usage: bench/build_time.sh REV... (e.g. a10d769 4f53fd2+unity HEAD); prints a line per commit.
set -u
repository=$(git -C "$(dirname "$0")/.." rev-parse --show-toplevel)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
for rev in "$@"; do
  d=$work/clone; rm -rf "$d"; git clone -q "$repository" "$d"
  git -C "$d" checkout -q "${rev%+unity}"
  if [ "$rev" != "${rev%+unity}" ]; then
    sed -i 's|^  grader_mark_trusted(${name}_judge)|  set_target_properties(${name}_judge PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 0)\n  grader_mark_trusted(${name}_judge)|' \
      "$d/harness/exercises/CMakeLists.txt"
  fi
  CCACHE_DISABLE=1 cmake -S "$d" -B "$d/build" -G Ninja -DCMAKE_BUILD_TYPE=Release > /dev/null 2>&1
  start=$(date +%s.%N)
  CCACHE_DISABLE=1 cmake --build "$d/build" --target grader > "$work/grader.log" 2>&1
  middle=$(date +%s.%N)
  CCACHE_DISABLE=1 cmake --build "$d/build" > "$work/all.log" 2>&1; status=$?
  end=$(date +%s.%N)
  printf '%s: grader %.0f s, everything %.0f s (exit %d)\n' "$rev" "$(echo "$middle - $start" | bc)" \
    "$(echo "$end - $start" | bc)" "$status"
done
