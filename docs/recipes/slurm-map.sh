#!/bin/bash
# An (rk, ω) map on a Slurm cluster: each task of the array computes one shard
# (rows K, K+16, ...) into its own file; a second job, started once every
# task has succeeded, merges them into the file one `hypoid map` run writes:
#
#   jobid=$(sbatch --parsable slurm-map.sh)
#   sbatch --dependency=afterok:$jobid --wrap 'hypoid merge map.*.csv -o map.csv'
#
# Submit from a directory every node sees (the shards are written there),
# with `hypoid` on the nodes' PATH. Arguments after the script replace the
# map's: sbatch slurm-map.sh --preset fig03 --y rk=0.5:1.5:0.05
# A shard that failed or was cut off reruns alone, from the rows it had
# written (--resume), given the same arguments: sbatch --array=7 slurm-map.sh
#SBATCH --job-name=hypoid-map
#SBATCH --array=0-15
#SBATCH --cpus-per-task=1
#SBATCH --time=01:00:00
#SBATCH --output=hypoid-map.%A.%a.log
set -euo pipefail

# The shard count, the size of --array above. (The tests run a small map as
# sbatch --array=0-3 with HYPOID_SHARDS=4: options given to sbatch override
# the #SBATCH lines.)
shards=${HYPOID_SHARDS:-16}
(($#)) || set -- --preset fig05d --y rk=0.25:2:0.05

hypoid map "$@" --threads "${SLURM_CPUS_PER_TASK:-1}" --resume \
    --shard "$SLURM_ARRAY_TASK_ID/$shards" -o "map.$SLURM_ARRAY_TASK_ID.csv"
