#!/usr/bin/env bash
# One shard of a hydroarm sweep per Slurm array task:
#
#   sbatch --array=0-63 scripts/sweep_slurm.sh SCENARIO 64 [more `hydroarm sweep` options]
#
# Task J runs `hydroarm sweep -s SCENARIO --shard J/64` on $SLURM_CPUS_PER_TASK threads into
# target/hydroarm/sweep/slurm/<scenario>.shard-J-of-64.json (resuming from its checkpoint
# when requeued); `hydroarm sweep-merge` of those files then gives the unsharded result.
# Run from the repository (sbatch starts the job in the submission directory), with the
# FMUs packaged and target/release/hydroarm built, on a file system every node sees.
#SBATCH --job-name=hydroarm-sweep
#SBATCH --cpus-per-task=1
set -euo pipefail
scenario="${1:?usage: sweep_slurm.sh SCENARIO SHARDS [hydroarm sweep options]}"
k="${2:?usage: sweep_slurm.sh SCENARIO SHARDS [hydroarm sweep options]}"
shift 2
j="${SLURM_ARRAY_TASK_ID:?not a Slurm array task: sbatch --array=0-$((k - 1)) $0 $scenario $k}"
cd "${SLURM_SUBMIT_DIR:-.}"
name="$(basename "$scenario" .toml)"
exec "${HYDROARM:-target/release/hydroarm}" sweep -s "$scenario" --shard "$j/$k" --threads "${SLURM_CPUS_PER_TASK:-1}" \
    --out "target/hydroarm/sweep/slurm/$name.shard-$j-of-$k.json" "$@"
