#!/usr/bin/env bash
# `graphgain explore` end to end: outputs, byte-identical determinism, SIGINT, bad input.
# Usage: test_explore_cli.sh GRAPHGAIN SOURCE_DIR OUT_DIR
set -uo pipefail
gg="$1"; src="$2"; out="$3"
data="$src/tests/data"
rm -rf "$out"; mkdir -p "$out"
fail() { echo "FAIL: $*" >&2; exit 1; }

# 1. A short exploration, twice with the same config and seed.
for run in a b; do
  "$gg" explore --config "$data/explore_two_rooms_run.yaml" --out "$out/$run" --seed 3 \
    --snapshots 0,2 --no-pictures >"$out/$run.log" 2>&1 || fail "run $run exited $?: $(cat "$out/$run.log")"
done
for f in metrics.json coverage.csv trajectory.csv iterations.csv phase_times.csv map.bt \
         top/raster.json top/truth.png top/map.png snapshots/iter_00000/nodes.csv \
         snapshots/iter_00002/hull.csv snapshots/iter_00002/map.png; do
  [ -s "$out/a/$f" ] || fail "missing $f"
done
ls "$out/a" | grep -q '\.tmp$' && fail "a temporary file was left behind"
/usr/bin/python3 - "$out/a/metrics.json" <<'PY' || fail "metrics.json content"
import json, sys
m = json.load(open(sys.argv[1]))
assert m["completed"] is True and m["termination_reason"] == "no_candidates", m
assert m["observed_coverage"] >= 0.99 and m["collisions"] == 0, m
assert m["seed"] == 3 and m["method"] == "graph" and m["world"] == "explore_two_rooms", m
for k in ("sim_time_s", "distance_m", "floor_coverage", "graph_reach", "explored_volume_m3",
          "time_to_95_s", "time_to_99_s", "iterations", "config_hash"):
    assert k in m, k
assert m["wall"]["sim_speed"] > 0, m["wall"]
PY
strip_wall() { /usr/bin/python3 -c 'import json,sys; m=json.load(open(sys.argv[1])); m.pop("wall"); print(json.dumps(m, sort_keys=True))' "$1"; }
[ "$(strip_wall "$out/a/metrics.json")" = "$(strip_wall "$out/b/metrics.json")" ] || fail "metrics.json differs outside wall"
cmp -s <(sed '/"wall"/,$d' "$out/a/metrics.json") <(sed '/"wall"/,$d' "$out/b/metrics.json") || fail "metrics.json bytes differ before wall"
for f in trajectory.csv iterations.csv coverage.csv snapshots/iter_00002/nodes.csv; do
  cmp -s "$out/a/$f" "$out/b/$f" || fail "$f differs between two runs of one seed"
done

# 2. SIGINT stops cleanly and writes partial results marked as such. The signal goes when the run
#    reports its 50th iteration (its progress line on stderr), not after some wall time: the world
#    (indoor_corridors) takes about 850 iterations and 2300 s simulated to explore, so no machine
#    finishes the run in the moment the signal takes, and none reaches the signal too early.
"$gg" explore --config "$src/configs/explore/indoor_corridors.yaml" --out "$out/int" --no-pictures \
  >"$out/int.log" 2>&1 &
pid=$!
until grep -q 'iteration 50, ' "$out/int.log"; do
  kill -0 "$pid" 2>/dev/null || { wait "$pid"; fail "the run ended ($?) before its 50th iteration: $(cat "$out/int.log")"; }
  sleep 0.1
done
kill -INT "$pid"
wait "$pid"; rc=$?
[ "$rc" -eq 130 ] || fail "SIGINT exit status $rc, expected 130: $(cat "$out/int.log")"
grep -q 'interrupted; partial results' "$out/int.log" || fail "no interrupted message: $(cat "$out/int.log")"
for f in metrics.json coverage.csv trajectory.csv iterations.csv phase_times.csv map.bt top/map.png; do
  [ -s "$out/int/$f" ] || fail "interrupted run lacks $f"
done
find "$out/int" -name '*.tmp' | grep -q . && fail "the interrupted run left a temporary file"
# The files are complete and agree: every iteration is a row, and the coverage and the trajectory
# end at the run's final time, past the 50th iteration's report.
reported=$(sed -n 's/.*sim \([0-9.]*\) s, .*iteration 50, .*/\1/p' "$out/int.log" | head -1)
/usr/bin/python3 - "$out/int" "$reported" <<'PY' || fail "interrupted run's files"
import csv, json, os, sys
d, reported = sys.argv[1], float(sys.argv[2])
m = json.load(open(os.path.join(d, "metrics.json")))
assert m["completed"] is False and m["termination_reason"] == "interrupted", m
rows = lambda f: list(csv.DictReader(open(os.path.join(d, f))))
it, cov, traj = rows("iterations.csv"), rows("coverage.csv"), rows("trajectory.csv")
assert m["iterations"] > 50 and len(it) == m["iterations"], (m["iterations"], len(it))
assert [int(r["iteration"]) for r in it] == list(range(len(it))), "iterations.csv not whole"
assert len(rows("phase_times.csv")) == len(it), "phase_times.csv rows"
sim = m["sim_time_s"]
assert reported <= sim, (reported, sim)
assert abs(float(cov[-1]["t_s"]) - sim) < 0.006, (cov[-1], sim)
assert abs(float(traj[-1]["t_s"]) - sim) < 0.006, (traj[-1], sim)
assert abs(float(cov[-1]["observed"]) - m["observed_coverage"]) < 1e-6, (cov[-1], m)
assert 0.0 < m["observed_coverage"] <= 1.0, m["observed_coverage"]
PY

# 3. Bad input: a clear message, exit status 2, nothing that looks complete.
check_bad() {  # name, expected message part
  "$gg" explore --config "$data/$1.yaml" --out "$out/$1" --no-pictures >"$out/$1.log" 2>&1
  local rc=$?
  [ "$rc" -eq 2 ] || fail "$1: exit status $rc, expected 2"
  grep -q "$2" "$out/$1.log" || fail "$1: message lacks '$2': $(cat "$out/$1.log")"
  [ -e "$out/$1/metrics.json" ] && fail "$1: metrics.json written"
  return 0
}
check_bad bad_explore_unknown_key "max_sped_mps"
check_bad bad_explore_negative_speed "max_speed_mps"
check_bad bad_explore_missing_world "no_such_world.yaml"
check_bad bad_explore_start_in_wall "start"
check_bad bad_explore_start_outside "outside"
"$gg" explore --config "$data/explore_two_rooms_run.yaml" --snapshots every:x --out "$out/snap" \
  >"$out/snap.log" 2>&1 && fail "--snapshots every:x accepted"
"$gg" explore --config "$data/explore_two_rooms_run.yaml" --save-snapshots 1,,2 --out "$out/snap2" \
  >"$out/snap2.log" 2>&1 && fail "--save-snapshots 1,,2 accepted"
# --set: a key of the file by its dotted path, with the file's checks.
for bad in robot.no_such_key=1 loop.max_speed_mps=-2 planner.max_extenson=1 robot.radius; do
  "$gg" explore --config "$data/explore_two_rooms_run.yaml" --set "$bad" --out "$out/set" \
    --no-pictures >"$out/set.log" 2>&1
  rc=$?
  [ "$rc" -eq 2 ] || fail "--set $bad: exit status $rc, expected 2"
  grep -q "${bad%%=*}" "$out/set.log" || fail "--set $bad not named: $(cat "$out/set.log")"
  [ -e "$out/set/metrics.json" ] && fail "--set $bad: metrics.json written"
done
"$gg" explore --config "$data/explore_two_rooms_run.yaml" --set loop.max_sim_time_s=3 \
  --no-pictures --out "$out/set_ok" >"$out/set_ok.log" 2>&1 || fail "--set loop.max_sim_time_s=3 failed"
grep -q '"termination_reason": "sim_time_cap"' "$out/set_ok/metrics.json" \
  || fail "--set did not reach the loop: $(grep termination "$out/set_ok/metrics.json")"
echo "explore CLI: all checks passed"
