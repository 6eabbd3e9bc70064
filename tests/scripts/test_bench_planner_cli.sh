#!/usr/bin/env bash
# `graphgain bench planner` end to end: problems saved by `graphgain explore --save-snapshots`,
# OMPL's Benchmark over ExplorationRRG (Graph / Unknown Gain), RRT, RRTConnect and PRM,
# runtime.db through ompl_benchmark_statistics with Planner Arena's schema, resuming, the same
# rows for every planner on a second run with the same seed, bad input, and the report.
# Usage: test_bench_planner_cli.sh GRAPHGAIN SOURCE_DIR OUT_DIR
set -uo pipefail
gg="$1"; src="$2"; out="$3"
data="$src/tests/data"
check="/usr/bin/python3 $src/tests/scripts/check_benchmark_db.py"
rm -rf "$out"; mkdir -p "$out"
fail() { echo "FAIL: $*" >&2; exit 1; }
planners="ExplorationRRG_GraphGain ExplorationRRG_UnknownGain RRT RRTConnect PRM"

# 1. An exploration saves its planning problems (map.bt + problem.yaml per iteration).
"$gg" explore --config "$data/explore_two_rooms_run.yaml" --save-snapshots 0,1 --no-pictures \
  --max-sim-time 20 --out "$out/explore" >"$out/explore.log" 2>&1 \
  || fail "explore exited $?: $(cat "$out/explore.log")"
n=$(ls -d "$out"/explore/problems/*/ 2>/dev/null | wc -l)
[ "$n" -eq 2 ] || fail "expected 2 saved problems, found $n"
for f in "$out"/explore/problems/*/problem.yaml; do
  d=$(dirname "$f")
  [ -s "$d/map.bt" ] || fail "$d lacks map.bt"
  grep -q '^viewpoint: \[' "$f" || fail "$f has no viewpoint"
  grep -q '^seeds:' "$f" || fail "$f has no seeds"
done
# Iteration 1 starts from the graph of iteration 0: seeds and carried V_ch are saved.
p2="$out/explore/problems/explore_two_rooms_graph_s1_it00001/problem.yaml"
[ -s "$p2" ] || fail "no problem of iteration 1"
[ "$(grep -c '^  - \[' "$p2")" -gt 10 ] || fail "iteration 1 saved no seeds"
grep -q 'label: ' "$p2" || fail "iteration 1 saved no carried V_ch"

# 2. The benchmark: 2 problems x 5 planners x 2 runs into runtime.db.
"$gg" bench planner --config "$data/planner_bench_smoke.yaml" --problems "$out/explore/problems" \
  --out "$out/bench" >"$out/bench.log" 2>&1 || fail "bench planner exited $?: $(cat "$out/bench.log")"
for f in runtime.db planner_logs/explore_two_rooms_graph_s1_it00000.log; do
  [ -s "$out/bench/$f" ] || fail "missing $f"
done
head -1 "$out/bench/planner_logs/explore_two_rooms_graph_s1_it00000.log" \
  | grep -q '^OMPL version graphgain-[0-9.]*_ompl-1\.' || fail "log header"
grep -q '\[2/2\]' "$out/bench.log" || fail "no problems done / total progress: $(cat "$out/bench.log")"
$check runtime "$out/bench/runtime.db" 2 2 $planners || fail "runtime schema"

# 3. Resumed: nothing runs again; forced into a second folder: ExplorationRRG repeats itself.
"$gg" bench planner --config "$data/planner_bench_smoke.yaml" --problems "$out/explore/problems" \
  --out "$out/bench" >"$out/again.log" 2>&1 || fail "resume exited $?"
grep -q "0 benchmarked now, 2 recorded before" "$out/again.log" || fail "resume: $(cat "$out/again.log")"
"$gg" bench planner --config "$data/planner_bench_smoke.yaml" --problems "$out/explore/problems" \
  --out "$out/bench2" >"$out/bench2.log" 2>&1 || fail "second bench exited $?"
$check same_rrg "$out/bench/runtime.db" "$out/bench2/runtime.db" || fail "not deterministic"

# 3b. Seeded before any random generator exists: an explore config with planner parameters makes
# the loader build a planner to check them, which once started OMPL's generation before
# ompl::RNG::setSeed ran (OMPL then says so and the stock planners ran unseeded). Two runs with the
# same seed give the same rows for every planner, apart from wall-clock columns. OMPL's PRM grows
# its roadmap in one thread while another looks for a solution every 10 ms, so its roadmap at the
# solution depends on timing: its rows are compared on status and success only.
printf 'name: planner_seeded\nexplore_configs: [%s, %s]\nplanners: [graph_gain, unknown_gain, rrt, rrt_connect, prm]\nruns: 2\ntime_limit_s: 1.0\nseed: 7\n' \
  "$data/explore_two_rooms_run.yaml" "$src/configs/explore/railing_room.yaml" >"$out/seeded.yaml"
for k in 1 2; do
  "$gg" bench planner --config "$out/seeded.yaml" --problems "$out/explore/problems" \
    --out "$out/seeded$k" >"$out/seeded$k.log" 2>&1 || fail "seeded bench $k exited $?: $(cat "$out/seeded$k.log")"
done
for f in "$out"/bench.log "$out"/bench2.log "$out"/seeded1.log "$out"/seeded2.log; do
  grep -q "Random number generation already started" "$f" && fail "$f: seeded too late: $(cat "$f")"
done
/usr/bin/python3 - "$out/seeded1/runtime.db" "$out/seeded2/runtime.db" $planners <<'PY' || fail "seeded runs differ"
import sqlite3, sys
WALL = {"id", "experimentid", "plannerid", "time", "memory", "tree_time", "gain_time", "hull_time",
        "ranking_time", "shadow_gain_time"}
PRM_ONLY = {"status", "solved"}
def rows(path):
    db = sqlite3.connect(path)
    cols = [r[1] for r in db.execute("PRAGMA table_info(runs)") if r[1] not in WALL]
    q = ("SELECT e.name, p.name, e.seed, %s FROM runs r JOIN experiments e ON r.experimentid=e.id "
         "JOIN plannerConfigs p ON r.plannerid=p.id ORDER BY r.id" % ",".join("r." + c for c in cols))
    out = []
    for r in db.execute(q):
        values = dict(zip(cols, r[3:]))
        if r[1] == "geometric_PRM":
            values = {c: v for c, v in values.items() if c in PRM_ONLY}
        out.append((r[0], r[1], r[2], sorted(values.items())))
    return out
a, b = rows(sys.argv[1]), rows(sys.argv[2])
have = {r[1] for r in a}
missing = ["geometric_" + p for p in sys.argv[3:] if "geometric_" + p not in have]
assert not missing, "no rows of %s" % missing
assert len(a) == len(b), "%d rows against %d" % (len(a), len(b))
for x, y in zip(a, b):
    assert x == y, "rows differ:\n%s\n%s" % (x, y)
print("seeded runs: the same %d rows for %s" % (len(a), sorted(have)))
PY

# 4. Bad input: a clear message naming the input, exit 2, no database.
expect_bad() {  # name, pattern, args...
  local name="$1" pattern="$2"; shift 2
  "$gg" bench planner "$@" --out "$out/bad_$name" >"$out/bad_$name.log" 2>&1
  local rc=$?
  [ $rc -eq 2 ] || fail "$name: exit status $rc: $(cat "$out/bad_$name.log")"
  grep -q "$pattern" "$out/bad_$name.log" || fail "$name: message: $(cat "$out/bad_$name.log")"
  [ -e "$out/bad_$name/runtime.db" ] && fail "$name: a database after bad input"
  return 0
}
printf 'explore_configs: [%s]\nrun: 3\n' "$data/explore_two_rooms_run.yaml" >"$out/bad_key.yaml"
expect_bad key "run" --config "$out/bad_key.yaml" --problems "$out/explore/problems"
# The problems were saved with another config: the hash names it.
cp "$data/explore_two_rooms_run.yaml" "$data/explore_two_rooms.yaml" "$out/"
echo "# changed" >>"$out/explore_two_rooms_run.yaml"
printf 'explore_configs: [explore_two_rooms_run.yaml]\n' >"$out/other_config.yaml"
expect_bad hash "none of explore_configs" --config "$out/other_config.yaml" \
  --problems "$out/explore/problems"
# A corrupt problem: a non-finite sensor position, a truncated map.
mkdir -p "$out/corrupt"
cp -r "$out/explore/problems/explore_two_rooms_graph_s1_it00000" "$out/corrupt/p"
sed -i 's/^sensor: \[\([^,]*\),/sensor: [nan,/' "$out/corrupt/p/problem.yaml"
expect_bad nan "sensor" --config "$data/planner_bench_smoke.yaml" --problems "$out/corrupt/p"
cp -r "$out/explore/problems/explore_two_rooms_graph_s1_it00000" "$out/corrupt/q"
head -c 100 "$out/explore/problems/explore_two_rooms_graph_s1_it00000/map.bt" >"$out/corrupt/q/map.bt"
expect_bad map "map.bt" --config "$data/planner_bench_smoke.yaml" --problems "$out/corrupt/q"
mkdir -p "$out/corrupt/empty"
expect_bad none "no problem.yaml" --config "$data/planner_bench_smoke.yaml" --problems "$out/corrupt/empty"

# 5. The report draws runtime.png from runtime.db alone.
if /usr/bin/python3 -c 'import matplotlib' 2>/dev/null; then
  "$src/scripts/report" "$out/bench" >"$out/report.log" 2>&1 || fail "report exited $?: $(cat "$out/report.log")"
  [ -s "$out/bench/report/runtime.png" ] || fail "report lacks runtime.png"
  grep -q "ExplorationRRG_GraphGain" "$out/bench/report/summary.md" || fail "summary without planners"
fi
echo "bench planner CLI: ok"
