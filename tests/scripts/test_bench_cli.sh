#!/usr/bin/env bash
# `graphgain bench explore|merge` end to end: a tiny campaign through ompl_benchmark_statistics,
# Planner Arena's schema, resuming, 2 shards merged = the unsharded campaign, a timeout and a
# crash recorded as rows with their status, a parameter sweep, bad input, and the report.
# Usage: test_bench_cli.sh GRAPHGAIN SOURCE_DIR OUT_DIR
set -uo pipefail
gg="$1"; src="$2"; out="$3"
data="$src/tests/data"
check="/usr/bin/python3 $src/tests/scripts/check_benchmark_db.py"
rm -rf "$out"; mkdir -p "$out"
fail() { echo "FAIL: $*" >&2; exit 1; }

# 1. The smoke campaign (2 runs), unsharded, 2 jobs: both runs explore the world out (status 6).
"$gg" bench explore --campaign "$data/campaign_smoke.yaml" --out "$out/all" --jobs 2 \
  >"$out/all.log" 2>&1 || fail "campaign exited $?: $(cat "$out/all.log")"
for f in coverage.db logs/explore_two_rooms_run.log runs/explore_two_rooms_run/graph_s3/status.yaml \
         runs/explore_two_rooms_run/unknown_s3/metrics.json; do
  [ -s "$out/all/$f" ] || fail "missing $f"
done
head -1 "$out/all/logs/explore_two_rooms_run.log" | grep -q '^OMPL version graphgain-[0-9.]*_ompl-1\.' \
  || fail "log header: $(head -1 "$out/all/logs/explore_two_rooms_run.log")"
grep -q '\[2/2\]' "$out/all.log" || fail "no runs done / total progress: $(cat "$out/all.log")"
$check schema "$out/all/coverage.db" 2 6 6 || fail "schema"

# 2. Resumed: nothing runs again, the database is rebuilt from the same records.
"$gg" bench explore --campaign "$data/campaign_smoke.yaml" --out "$out/all" >"$out/again.log" 2>&1 \
  || fail "resume exited $?"
grep -q "2 recorded before, 0 now" "$out/again.log" || fail "resume ran runs: $(cat "$out/again.log")"
$check schema "$out/all/coverage.db" 2 6 6 || fail "schema after resume"

# 3. Two shards (as two Slurm array tasks) merged give the unsharded campaign.
for i in 1 2; do
  "$gg" bench explore --campaign "$data/campaign_smoke.yaml" --out "$out/shard$i" --shard "$i/2" \
    >"$out/shard$i.log" 2>&1 || fail "shard $i exited $?: $(cat "$out/shard$i.log")"
  grep -q "1 of shard $i/2" "$out/shard$i.log" || fail "shard $i size: $(cat "$out/shard$i.log")"
done
"$gg" bench merge --campaign "$data/campaign_smoke.yaml" --out "$out/merged" \
  --from "$out/shard1" "$out/shard2" >"$out/merge.log" 2>&1 || fail "merge exited $?: $(cat "$out/merge.log")"
$check schema "$out/merged/coverage.db" 2 || fail "merged schema"
$check same "$out/all/coverage.db" "$out/merged/coverage.db" || fail "merged != unsharded"
# A merge that lacks a shard says so and fails unless told otherwise.
"$gg" bench merge --campaign "$data/campaign_smoke.yaml" --out "$out/half" --from "$out/shard1" \
  >"$out/half.log" 2>&1 && fail "a merge with a missing shard succeeded"
grep -q "not recorded yet" "$out/half.log" || fail "missing-run message: $(cat "$out/half.log")"

# 4. A run beyond its wall-clock limit is a row with status Timeout (4), not a missing row.
"$gg" bench explore --campaign "$data/campaign_timeout.yaml" --out "$out/timeout" >"$out/timeout.log" 2>&1 \
  || fail "timeout campaign exited $?: $(cat "$out/timeout.log")"
$check schema "$out/timeout/coverage.db" 1 4 || fail "timeout row"

# 5. A crash (the second run killed by SIGSEGV while it explores) is a row with status Crash
#    (7), and the first run is kept; the two runs are the sweep's two experiments.
"$gg" bench explore --campaign "$data/campaign_crash.yaml" --out "$out/crash" >"$out/crash.log" 2>&1 &
bench_pid=$!
victim=""
for _ in $(seq 1 600); do
  victim=$(pgrep -f "$out/crash/runs/railing_room_v2/graph_s1" | head -1)
  [ -n "$victim" ] && break
  sleep 0.1
done
[ -n "$victim" ] || { kill $bench_pid; fail "the second run never started: $(cat "$out/crash.log")"; }
sleep 1
kill -SEGV "$victim"
wait $bench_pid || fail "crash campaign exited $?: $(cat "$out/crash.log")"
$check schema "$out/crash/coverage.db" 2 5 7 || fail "crash row"
/usr/bin/python3 - "$out/crash/coverage.db" <<'PY' || fail "sweep parameters"
import sqlite3, sys
db = sqlite3.connect(sys.argv[1])
rows = db.execute("SELECT name, loop_max_sim_time_s FROM experiments ORDER BY id").fetchall()
assert rows == [("railing_room_v1", 3.0), ("railing_room_v2", 1000.0)], rows
PY

# 6. Bad input: a clear message, exit 2, no database.
printf 'name: bad\nworlds: [explore_two_rooms_run.yaml]\nseeds: [1]\nmethod: [graph]\n' >"$out/bad.yaml"
cp "$data/explore_two_rooms_run.yaml" "$data/explore_two_rooms.yaml" "$out/"
"$gg" bench explore --campaign "$out/bad.yaml" --out "$out/bad" >"$out/bad.log" 2>&1
[ $? -eq 2 ] || fail "unknown key: exit status"
grep -q "method" "$out/bad.log" || fail "unknown key not named: $(cat "$out/bad.log")"
[ -e "$out/bad/coverage.db" ] && fail "a database after bad input"
"$gg" bench explore --campaign "$data/campaign_smoke.yaml" --out "$out/bad2" --shard 3/2 \
  >"$out/bad2.log" 2>&1
[ $? -eq 2 ] || fail "bad shard: exit status"
grep -q "shard" "$out/bad2.log" || fail "bad shard not named"

# 7. The report draws from the database alone.
if /usr/bin/python3 -c 'import matplotlib' 2>/dev/null; then
  "$src/scripts/report" "$out/all" >"$out/report.log" 2>&1 || fail "report exited $?: $(cat "$out/report.log")"
  for f in summary.md coverage_vs_time.png exploration_time.png distance.png gain_time.png; do
    [ -s "$out/all/report/$f" ] || fail "report lacks $f"
  done
  grep -q "GraphGain" "$out/all/report/summary.md" || fail "summary without methods"
fi
echo "bench CLI: ok"
