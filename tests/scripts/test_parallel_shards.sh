#!/usr/bin/env bash
# The GNU parallel path of a campaign beyond one machine: one `graphgain bench explore --shard i/N`
# per parallel job, dispatched through an --sshloginfile (here one line ":", GNU parallel's name
# for the local machine, so no ssh is needed), all shards writing into one shared campaign
# directory at the same time, then `graphgain bench merge`. Proves that concurrent shards in one
# directory and their merge give the unsharded campaign's coverage.db (compared by content with
# tests/scripts/compare_coverage_db.py, which says which columns legitimately differ).
# Skips (exit 77) when GNU parallel is not installed (scripts/setup installs it).
# Usage: test_parallel_shards.sh GRAPHGAIN SOURCE_DIR OUT_DIR
set -euo pipefail
gg="$1"; src="$2"; out="$3"
campaign="$src/tests/data/campaign_cluster.yaml"
runs=4      # the campaign's runs (1 world x 2 methods x 2 seeds)
shards=2
compare=(/usr/bin/python3 "$src/tests/scripts/compare_coverage_db.py")
start_s=$SECONDS

fail() { echo "FAIL: test_parallel_shards: $*" >&2; exit 1; }
command -v parallel >/dev/null \
  || { echo "SKIP: test_parallel_shards: GNU parallel is not installed (scripts/setup installs it)"; exit 77; }
parallel --will-cite --version 2>/dev/null | head -1 | grep -q "GNU parallel" \
  || { echo "SKIP: test_parallel_shards: 'parallel' is not GNU parallel (moreutils?); install the parallel package"; exit 77; }

# Two invocations at once (e.g. ctest -L cluster while scripts/test runs) take turns: each
# starts by removing the output directory.
mkdir -p "$(dirname "$out")"
exec {lock_fd}>"$out.lock"
flock -w 120 "$lock_fd" || { echo "FAIL: test_parallel_shards: $out.lock held for 120 s by another run" >&2; exit 1; }
start_s=$SECONDS
rm -rf "$out"; mkdir -p "$out"
out=$(cd "$out" && pwd)

# 1. The campaign unsharded, for the comparison.
"$gg" bench explore --campaign "$campaign" --out "$out/unsharded" --jobs 2 \
  >"$out/unsharded.log" 2>&1 || fail "unsharded campaign exited $?: $(cat "$out/unsharded.log")"

# 2. The shards as GNU parallel jobs on the sshlogins of the file (":" = this machine), all of
#    them at once, each running its runs one at a time into the shared directory. --timeout ends
#    a hung shard (SIGTERM: graphgain keeps its finished runs); --halt stops on the first failure.
echo ":" >"$out/sshlogins"
shard_cmd="$(printf '%q ' "$gg" bench explore --campaign "$campaign" --out "$out/campaign" --jobs 1)"
shard_cmd+="--shard {}/$shards >$(printf '%q' "$out")/shard{}.log 2>&1"
parallel --will-cite --sshloginfile "$out/sshlogins" --jobs "$shards" --timeout 240 \
  --halt now,fail=1 --joblog "$out/joblog" "$shard_cmd" ::: $(seq 1 "$shards") \
  >"$out/parallel.log" 2>&1 || {
  for i in $(seq 1 "$shards"); do
    [ -e "$out/shard$i.log" ] && echo "== shard $i: $(cat "$out/shard$i.log")" >&2
  done
  fail "parallel exited $?: $(cat "$out/parallel.log" "$out/joblog" 2>/dev/null)"
}
# The job log: one line per shard, run on the sshlogin ":", exit value 0.
/usr/bin/python3 - "$out/joblog" "$shards" <<'PY' || fail "parallel's job log: $(cat "$out/joblog")"
import sys
lines = [l.rstrip("\n").split("\t") for l in open(sys.argv[1])]
head, rows = lines[0], lines[1:]
host, exitval = head.index("Host"), head.index("Exitval")
assert len(rows) == int(sys.argv[2]), "%d jobs, expected %s" % (len(rows), sys.argv[2])
assert all(r[host] == ":" and r[exitval] == "0" for r in rows), rows
PY
for i in $(seq 1 "$shards"); do
  grep -q "2 of shard $i/$shards: 0 recorded before, 2 now (0 failed)" "$out/shard$i.log" \
    || fail "shard $i did not run its 2 runs: $(cat "$out/shard$i.log")"
done

# 3. The merge of the shared directory, then the comparison.
"$gg" bench merge --campaign "$campaign" --out "$out/campaign" >"$out/merge.log" 2>&1 \
  || fail "merge exited $?: $(cat "$out/merge.log")"
"${compare[@]}" "$out/unsharded/coverage.db" "$out/campaign/coverage.db" "$runs" \
  || fail "merged coverage.db of the parallel shards differs from the unsharded campaign's"
echo "parallel shards: ok ($(( SECONDS - start_s )) s)"
