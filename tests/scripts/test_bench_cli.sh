#!/usr/bin/env bash
# `graphgain bench explore|merge` end to end: a tiny campaign through ompl_benchmark_statistics,
# Planner Arena's schema and every run's values against its metrics.json, resuming, 2 shards
# merged = the unsharded campaign, a timeout and a crash recorded as rows with their status, a
# parameter sweep, bad input, the report's ratios recomputed from the database, and copies of the
# database with one value broken, each of which the checks must reject.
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
$check values "$out/all/coverage.db" || fail "values"

# 2. Resumed: nothing runs again, the database is rebuilt from the same records.
"$gg" bench explore --campaign "$data/campaign_smoke.yaml" --out "$out/all" >"$out/again.log" 2>&1 \
  || fail "resume exited $?"
grep -q "2 recorded before, 0 now" "$out/again.log" || fail "resume ran runs: $(cat "$out/again.log")"
$check schema "$out/all/coverage.db" 2 6 6 || fail "schema after resume"
$check values "$out/all/coverage.db" || fail "values after resume"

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
$check values "$out/merged/coverage.db" "$out/shard1" "$out/shard2" || fail "merged values"
# A merge that lacks a shard says so and fails unless told otherwise.
"$gg" bench merge --campaign "$data/campaign_smoke.yaml" --out "$out/half" --from "$out/shard1" \
  >"$out/half.log" 2>&1 && fail "a merge with a missing shard succeeded"
grep -q "not recorded yet" "$out/half.log" || fail "missing-run message: $(cat "$out/half.log")"

# 4. A run beyond its wall-clock limit is a row with status Timeout (4), not a missing row. The
#    run explores indoor_corridors (about 60 s of wall time here to explore out) with a 1 s
#    limit: no machine finishes it in time. A slow or busy one may kill it while it still loads
#    the world, before it can write partial results: then its row has the record's columns only.
printf 'name: timeout\nworlds: [%s]\nmethods: [graph]\nseeds: [1]\ntimeout_s: 1.0\n' \
  "$src/configs/explore/indoor_corridors.yaml" >"$out/campaign_timeout.yaml"
"$gg" bench explore --campaign "$out/campaign_timeout.yaml" --out "$out/timeout" >"$out/timeout.log" 2>&1 \
  || fail "timeout campaign exited $?: $(cat "$out/timeout.log")"
$check runs "$out/timeout/coverage.db" 1 4 || fail "timeout row"
$check values "$out/timeout/coverage.db" || fail "timeout values"

# 5. A crash (the second run killed by SIGSEGV while it explores) is a row with status Crash
#    (7), and the first run is kept; the two runs are the sweep's two experiments. The signal
#    goes when the second run's log reports its 50th iteration, of about 850 (indoor_corridors):
#    it cannot have ended by then, nor by the time the signal arrives.
printf 'name: crash\nworlds: [%s]\nmethods: [graph]\nseeds: [1]\ntimeout_s: 600\nsweep:\n  loop.max_sim_time_s: [3.0, 7200.0]\n' \
  "$src/configs/explore/indoor_corridors.yaml" >"$out/campaign_crash.yaml"
"$gg" bench explore --campaign "$out/campaign_crash.yaml" --out "$out/crash" >"$out/crash.log" 2>&1 &
bench_pid=$!
run2="$out/crash/runs/indoor_corridors_v2/graph_s1"
until grep -qs 'iteration 50, ' "$run2/explore.log"; do
  kill -0 "$bench_pid" 2>/dev/null || fail "the campaign ended before its second run explored: $(cat "$out/crash.log")"
  sleep 0.1
done
victim=$(pgrep -f -- "--out $run2" | head -1)
[ -n "$victim" ] || { kill "$bench_pid"; fail "no process of the second run: $(cat "$run2/explore.log")"; }
kill -SEGV "$victim"
wait $bench_pid || fail "crash campaign exited $?: $(cat "$out/crash.log")"
$check schema "$out/crash/coverage.db" 2 5 7 || fail "crash row"
$check values "$out/crash/coverage.db" || fail "crash values"
/usr/bin/python3 - "$out/crash/coverage.db" <<'PY' || fail "sweep parameters"
import sqlite3, sys
db = sqlite3.connect(sys.argv[1])
rows = db.execute("SELECT name, loop_max_sim_time_s FROM experiments ORDER BY id").fetchall()
assert rows == [("indoor_corridors_v1", 3.0), ("indoor_corridors_v2", 7200.0)], rows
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

# 7. The report draws from the database alone, and its Graph/Unknown ratios and status counts
#    are the database's (recomputed in SQL by the checker): on the smoke campaign, and on one of
#    two seeds per method, whose ratios are of means over two runs. Without matplotlib the report
#    writes summary.md only (exit 3).
printf 'name: ratios\nworlds: [%s]\nmethods: [graph, unknown]\nseeds: [3, 4]\ntimeout_s: 300.0\n' \
  "$data/explore_two_rooms_run.yaml" >"$out/campaign_ratios.yaml"
"$gg" bench explore --campaign "$out/campaign_ratios.yaml" --out "$out/ratios" --jobs 2 \
  >"$out/ratios.log" 2>&1 || fail "ratios campaign exited $?: $(cat "$out/ratios.log")"
$check schema "$out/ratios/coverage.db" 4 || fail "ratios schema"
$check values "$out/ratios/coverage.db" || fail "ratios values"
for c in all ratios; do
  "$src/scripts/report" "$out/$c" >"$out/report_$c.log" 2>&1
  rc=$?
  [ "$rc" -eq 0 ] || [ "$rc" -eq 3 ] || fail "report exited $rc: $(cat "$out/report_$c.log")"
  grep -q "GraphGain" "$out/$c/report/summary.md" || fail "summary without methods"
  $check report "$out/$c/coverage.db" "$out/$c/report/summary.md" || fail "report of $c"
done
if /usr/bin/python3 -c 'import matplotlib' 2>/dev/null; then
  for f in summary.md coverage_vs_time.png exploration_time.png distance.png gain_time.png; do
    [ -s "$out/all/report/$f" ] || fail "report lacks $f"
  done
fi

# 8. The checks catch what they check: a copy of a database with one value broken is rejected,
#    for that reason. Each line: the check, a name, SQL on the copy, a part of the expected
#    message.
mkdir -p "$out/mutants"
graph="(SELECT id FROM plannerConfigs WHERE name = 'geometric_GraphGain')"
reject() {  # CHECK NAME SQL MESSAGE [ROOT]: `check CHECK` on a copy of $from's database changed by
            # SQL (from: the smoke campaign unless set) must fail with MESSAGE
  local kind="$1" name="$2" sql="$3" msg="$4" from="${from:-$out/all}"
  local root="${5:-$from}" db="$out/mutants/$name.db"
  cp "$from/coverage.db" "$db"
  /usr/bin/python3 -c 'import sqlite3, sys; d = sqlite3.connect(sys.argv[1]); d.executescript(sys.argv[2]); d.commit()' \
    "$db" "$sql" || fail "mutant $name: the SQL failed"
  if [ "$kind" = values ]; then
    $check values "$db" "$root" >"$out/mutants/$name.log" 2>&1 && fail "values accepted mutant $name ($sql)"
  else
    $check report "$db" "$from/report/summary.md" >"$out/mutants/$name.log" 2>&1 \
      && fail "report accepted mutant $name ($sql)"
  fi
  grep -q -- "$msg" "$out/mutants/$name.log" || fail "mutant $name rejected, but not for '$msg': $(cat "$out/mutants/$name.log")"
}
reject values coverage_high "UPDATE runs SET observed_coverage = 1.5 WHERE id = 1" "observed_coverage 1.5 outside \[0, 1\]"
reject values floor_negative "UPDATE runs SET floor_coverage = -0.1 WHERE id = 2" "floor_coverage -0.1 outside"
reject values reach_high "UPDATE runs SET graph_reach = 1.01 WHERE id = 1" "graph_reach 1.01 outside"
reject values reach_missing "UPDATE runs SET graph_reach = NULL WHERE id = 2" "no graph reach"
reject values t99_late "UPDATE runs SET time_to_99 = sim_time + 1 WHERE id = 1" "t99 .* beyond sim time"
reject values t95_late "UPDATE runs SET time_to_95 = sim_time, time_to_99 = sim_time - 0.5 WHERE id = 1" "t95 .*, t99 "
reject values t99_missing "UPDATE runs SET time_to_99 = NULL, observed_coverage = 1.0 WHERE id = 1" "without t99"
reject values status "UPDATE runs SET status = 5, solved = 0 WHERE id = 1" "status 5, but metrics.json ended as"
reject values solved "UPDATE runs SET solved = 0 WHERE id = 2" "solved 0 with status 6"
reject values termination "UPDATE runs SET termination_reason = 'stalled' WHERE id = 1" "termination_reason 'stalled', metrics.json termination_reason"
reject values final_coverage "UPDATE runs SET observed_coverage = observed_coverage - 0.01 WHERE id = 1" "observed_coverage [0-9.]*, metrics.json observed_coverage"
reject values sim_time "UPDATE runs SET sim_time = sim_time + 0.1 WHERE id = 2" "sim_time .*, metrics.json sim_time_s"
reject values gain_time "UPDATE runs SET gain_time = gain_time + 1 WHERE id = 1" "gain_time .*, metrics.json wall.final_gain_ms.mean"
reject values relocations "UPDATE runs SET watchdog_relocations = watchdog_relocations + 1 WHERE id = 1" "watchdog_relocations [0-9]*, metrics.json watchdog_relocations"
reject values progress_high "UPDATE progress SET observed_coverage = 1.5 WHERE rowid = (SELECT MIN(rowid) FROM progress)" "progress coverage 1.5"
reject values progress_end "DELETE FROM progress WHERE runid = 1 AND time = (SELECT MAX(time) FROM progress WHERE runid = 1)" "progress ends at"
# A finished run without its metrics.json (a copy of the run folders without one).
mkdir -p "$out/mutants/runs_root"
cp -r "$out/all/runs" "$out/mutants/runs_root/"
rm "$out/mutants/runs_root/runs/explore_two_rooms_run/graph_s3/metrics.json"
reject values no_metrics "SELECT 1" "status 6 without" "$out/mutants/runs_root"
reject report ratio_distance "UPDATE runs SET distance = 2 * distance WHERE plannerid = $graph" "distance ratio"
reject report ratio_coverage "UPDATE runs SET observed_coverage = 0.5 WHERE plannerid = $graph" "observed_coverage ratio"
reject report ratio_time "UPDATE runs SET sim_time = sim_time + 1 WHERE plannerid = $graph" "sim_time ratio"
reject report ratio_same_trees "UPDATE runs SET shadow_gain_time = 3 * shadow_gain_time" "same_trees ratio"
reject report status_count "UPDATE runs SET status = 5 WHERE id = 1" "runs of status 6, database 0"
reject report reach_ratio "UPDATE runs SET graph_reach = graph_reach - 0.2 WHERE id = 1" "graph_reach ratio"
# Both methods' reach halved: the ratio stands, the means do not.
reject report reach_mean "UPDATE runs SET graph_reach = 0.5 * graph_reach" "graph_reach mean"
# A second copy of a run (without gain times, so that every mean and ratio stays the same).
reject report run_count "CREATE TEMP TABLE t AS SELECT * FROM runs WHERE id = 1; UPDATE t SET id = (SELECT MAX(id) + 1 FROM runs), gain_time = NULL, shadow_gain_time = NULL; INSERT INTO runs SELECT * FROM t" "GraphGain: 1 runs, database 2"
# On the 2-seed campaign: the longer Graph Gain run 1 m longer, the other 1 m shorter, keep the
# mean distance and widen its std by 1.4 m.
from="$out/ratios" reject report distance_std "UPDATE runs SET distance = distance + (CASE WHEN id = (SELECT id FROM runs WHERE plannerid = $graph ORDER BY distance DESC, id LIMIT 1) THEN 1 ELSE -1 END) WHERE plannerid = $graph" "GraphGain distance std"
echo "bench CLI: ok"
