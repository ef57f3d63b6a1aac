#!/usr/bin/env bash
# A class larger than one machine, on Slurm: one array task per shard, then one merge.
#
#   sbatch --array=1-8 deploy/slurm/grade-class.sbatch class/ graded/ [grader batch's options]
#   sbatch --dependency=afterany:JOBID deploy/slurm/grade-class.sbatch --merge class/ graded/
#
# Task i of N grades every N-th submission (`grader batch --shard i/N`) into graded/shard-i/; a
# shard run again resumes (only what changed is graded). The merge writes graded/summary.csv,
# summary.json and index.html. Run from the repository, on a file system every node sees; the
# grader must have been built there (./setup.sh) on a machine like the nodes.
#SBATCH --job-name=grade-class
#SBATCH --cpus-per-task=4
#SBATCH --mem=8G
#SBATCH --time=02:00:00
#SBATCH --output=grade-class-%A_%a.log
set -euo pipefail
grader=${GRADER:-build/grader}

merge=false
if [[ ${1:-} == --merge ]]; then merge=true; shift; fi
if (($# < 2)); then
  echo "usage: sbatch --array=1-N $0 CLASS OUT [OPTIONS], then sbatch --dependency=afterany:JOBID $0 --merge CLASS OUT" >&2
  exit 2
fi
class=$1 out=$2
shift 2

if $merge; then
  shards=("$out"/shard-*)
  exec "$grader" merge "${shards[@]}" --out "$out" "$@"
fi
: "${SLURM_ARRAY_TASK_ID:?run it as an array job: sbatch --array=1-N}"
count=${SLURM_ARRAY_TASK_COUNT:-$SLURM_ARRAY_TASK_MAX}
exec "$grader" batch "$class" --out "$out/shard-$SLURM_ARRAY_TASK_ID" --shard "$SLURM_ARRAY_TASK_ID/$count" \
  --jobs "${SLURM_CPUS_PER_TASK:-1}" "$@"
