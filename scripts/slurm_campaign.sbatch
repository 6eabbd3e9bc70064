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
# The merge joins every recorded run into $OUT/logs/*.log and $OUT/coverage.db (a run that
# crashed or timed out is a row with its status); scripts/report "$OUT" draws the report.
# GNU parallel is an alternative on plain hosts: one `--shard i/N` per host via --sshloginfile.
#SBATCH --job-name=graphgain-campaign
#SBATCH --cpus-per-task=2
#SBATCH --time=04:00:00
#SBATCH --output=graphgain-campaign-%A_%a.out
set -euo pipefail
: "${CAMPAIGN:?set CAMPAIGN to the campaign YAML}"
: "${OUT:?set OUT to the campaign directory (shared by every task)}"
: "${SLURM_ARRAY_TASK_ID:?submit as a job array: sbatch --array=1-N}"
count=${SLURM_ARRAY_TASK_COUNT:-$(( SLURM_ARRAY_TASK_MAX - SLURM_ARRAY_TASK_MIN + 1 ))}
exec "${GRAPHGAIN:-graphgain}" bench explore --campaign "$CAMPAIGN" --out "$OUT" \
  --shard "$SLURM_ARRAY_TASK_ID/$count" --jobs "${SLURM_CPUS_PER_TASK:-1}"
