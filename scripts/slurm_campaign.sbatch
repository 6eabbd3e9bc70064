#!/bin/bash
# One shard of a graphgain exploration campaign per Slurm array task. Every task runs its share
# of the campaign's runs (run k belongs to shard (k mod N) + 1) into the same directory on a
# shared file system; runs already recorded there are skipped, so a requeued task resumes.
#
#   export CAMPAIGN=$PWD/configs/campaigns/demo.yaml OUT=/shared/bench_demo
#   jid=$(sbatch --parsable --array=1-4 --export=ALL scripts/slurm_campaign.sbatch)
#   sbatch --dependency=afterany:$jid --export=ALL --wrap \
#     'graphgain bench merge --campaign "$CAMPAIGN" --out "$OUT"'
#
# - graphgain must be on the jobs' PATH (exported with --export=ALL), or export
#   GRAPHGAIN=/path/to/graphgain for the tasks and write "$GRAPHGAIN" in the merge's --wrap.
# - CAMPAIGN and OUT must be absolute paths that every node sees (a shared file system).
# - The array must be 1-N, N the number of shards (a throttle such as 1-4%2 is fine); other
#   task ids (0-3, 1-7:2, 1,3) are refused. Each task uses its --cpus-per-task as --jobs.
# - Options given to sbatch override the #SBATCH lines below, e.g. --time=12:00:00 for long
#   campaigns (a task killed at its time limit keeps its finished runs: submit it again).
# - afterany: the merge runs even if a task failed, and then fails listing the runs that are
#   not recorded; a run that crashed or timed out is recorded (a row with its status), so it
#   does not fail its task.
# - Outputs: graphgain-campaign-<job>_<task>.out per task and slurm-<job>.out of the merge, in
#   the directory sbatch was called from.
#
# The merge joins every recorded run into $OUT/logs/*.log and $OUT/coverage.db (a run that
# crashed or timed out is a row with its status); scripts/report "$OUT" draws the report.
# GNU parallel is an alternative on plain hosts (a line per host in the sshloginfile; ":" is
# this machine), with OUT on a shared file system:
#   parallel --will-cite --sshloginfile hosts --jobs 1 \
#     graphgain bench explore --campaign "$CAMPAIGN" --out "$OUT" --shard {}/4 ::: 1 2 3 4
#   graphgain bench merge --campaign "$CAMPAIGN" --out "$OUT"
# (tests/scripts/test_slurm.sh and test_parallel_shards.sh run both on one machine.)
#SBATCH --job-name=graphgain-campaign
#SBATCH --cpus-per-task=2
#SBATCH --time=04:00:00
#SBATCH --output=graphgain-campaign-%A_%a.out
set -euo pipefail
: "${CAMPAIGN:?set CAMPAIGN to the campaign YAML}"
: "${OUT:?set OUT to the campaign directory (shared by every task)}"
: "${SLURM_ARRAY_TASK_ID:?submit as a job array: sbatch --array=1-N}"
count=${SLURM_ARRAY_TASK_COUNT:-$(( SLURM_ARRAY_TASK_MAX - SLURM_ARRAY_TASK_MIN + 1 ))}
if [ "${SLURM_ARRAY_TASK_MIN:-1}" -ne 1 ] || [ "${SLURM_ARRAY_TASK_MAX:-$count}" -ne "$count" ]; then
  echo "slurm_campaign.sbatch: submit the array as --array=1-N (one task per shard 1..N); this" \
       "one has task ids ${SLURM_ARRAY_TASK_MIN:-?}-${SLURM_ARRAY_TASK_MAX:-?} in $count tasks" >&2
  exit 2
fi
exec "${GRAPHGAIN:-graphgain}" bench explore --campaign "$CAMPAIGN" --out "$OUT" \
  --shard "$SLURM_ARRAY_TASK_ID/$count" --jobs "${SLURM_CPUS_PER_TASK:-1}"
