#!/usr/bin/env bash
# Queues a grid on a Slurm cluster as an N-task job array, and `swerve merge`
# to run once every task has succeeded:
#
#   scripts/slurm/submit.sh GRID.toml N OUTDIR [sbatch options...]
#
# Task K writes OUTDIR/part-K.h5 (shard K of N, generate.sbatch); the merge
# job writes OUTDIR/data.h5, the file an unsharded run writes. Options after
# OUTDIR go to both sbatch calls (--partition, --account, --time,
# --cpus-per-task ...). If a task fails, the merge is cancelled: submit the same
# command again and the finished shards are skipped, the others resumed.
# The swerve binary: $SWERVE, else `swerve` on PATH; OUTDIR must be on a file
# system every node sees.
set -euo pipefail
if [ "$#" -lt 3 ]; then
  echo "usage: $0 GRID.toml N OUTDIR [sbatch options...]" >&2
  exit 2
fi
grid=$1
n=$2
outdir=$3
shift 3
if ! [[ $n =~ ^[1-9][0-9]*$ ]]; then
  echo "$0: N must be a positive integer (got '$n')" >&2
  exit 2
fi
swerve=${SWERVE:-$(command -v swerve || true)}
if [ -z "$swerve" ] || [ ! -x "$swerve" ]; then
  echo "$0: no swerve binary: put it on PATH or set SWERVE" >&2
  exit 2
fi
here=$(cd "$(dirname "$0")" && pwd)
# A bad grid, or more shards than cases, is reported now rather than by N jobs.
"$swerve" generate "$grid" --dry-run --shard "0/$n" >/dev/null
mkdir -p "$outdir"
grid=$(realpath "$grid")
outdir=$(realpath "$outdir")
swerve=$(realpath "$swerve")
name=$(basename "$grid" .toml)
export SWERVE="$swerve"
array=$(sbatch --parsable --array="0-$((n - 1))" --job-name="swerve-$name" --output="$outdir/slurm-%A_%a.out" \
  "$@" "$here/generate.sbatch" "$grid" "$outdir")
array=${array%%;*}
merge=$(sbatch --parsable --dependency="afterok:$array" --kill-on-invalid-dep=yes --job-name="swerve-$name-merge" \
  --output="$outdir/slurm-%j-merge.out" "$@" --cpus-per-task=1 --requeue \
  --wrap="exec '$swerve' merge -o '$outdir/data.h5' '$outdir'/part-*.h5")
merge=${merge%%;*}
echo "array job $array: $n tasks writing $outdir/part-*.h5"
echo "merge job $merge: $outdir/data.h5 once every task has succeeded"
