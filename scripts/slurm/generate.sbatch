#!/usr/bin/env bash
# One task of a Slurm job array: shard K of N of a grid into OUTDIR/part-K.h5,
# K and N taken from Slurm (swerve generate --shard auto). Submit all N with
#
#   sbatch --array=0-$((N-1)) scripts/slurm/generate.sbatch GRID.toml OUTDIR
#
# or let scripts/slurm/submit.sh do it and queue `swerve merge` after the array.
# The array must be contiguous (0-(N-1), no step); %LIMIT is fine.
#
# Resources per task (override any of them on the sbatch command line):
#   --cpus-per-task  cases solved at once (--threads); a case is serial, so a
#                    task uses up to this many cores fully. 4 by default.
#   --mem-per-cpu    a thread holds one case (population, trajectory, history)
#                    and the task one batch of committed cases: a whole task
#                    peaks at about 21 MB (measured, 2 threads, smoke and band
#                    cases), so 256M per CPU is a wide margin.
#   --time           the task's share of the grid: `swerve generate GRID
#                    --dry-run --shard 0/N --threads C` prints an upper bound
#                    for one shard (shards are balanced to within a few %).
#                    A task killed at its limit keeps every committed case;
#                    resubmitting continues it (--resume).
# The swerve binary: $SWERVE, else `swerve` on PATH (the job inherits the
# submitting shell's environment).
#SBATCH --job-name=swerve-generate
#SBATCH --cpus-per-task=4
#SBATCH --mem-per-cpu=256M
#SBATCH --time=04:00:00
#SBATCH --requeue
set -euo pipefail
if [ "$#" -ne 2 ]; then
  echo "usage: sbatch --array=0-\$((N-1)) $0 GRID.toml OUTDIR" >&2
  exit 2
fi
if [ -z "${SLURM_ARRAY_TASK_ID:-}" ]; then
  echo "$0: not a job array task: submit with sbatch --array=0-\$((N-1))" >&2
  exit 2
fi
grid=$1
outdir=$2
shard=$((SLURM_ARRAY_TASK_ID - ${SLURM_ARRAY_TASK_MIN:-0}))
part=$(printf '%s/part-%05d.h5' "$outdir" "$shard")
# --resume: a requeued or resubmitted task continues from its journal, and a
# task whose part is already complete has nothing to do.
exec "${SWERVE:-swerve}" generate "$grid" -o "$part" --shard auto --resume --threads "${SLURM_CPUS_PER_TASK:-1}"
