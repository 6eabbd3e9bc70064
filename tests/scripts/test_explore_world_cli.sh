#!/usr/bin/env bash
# A shipped world explored at the shipped settings, unchanged, with both gains, seed 1: each run
# ends explored out (no_candidates) with 99 % observed coverage and no collision (issue #22:
# the office's 0.9 m doors, the narrow passage). The short form, for a world too large to explore
# out in a test (the outdoor field), stops at MAX_SIM_TIME and requires MIN_OBSERVED.
# Usage: test_explore_world_cli.sh GRAPHGAIN SOURCE_DIR OUT_DIR CONFIG [MAX_SIM_TIME MIN_OBSERVED]
# (CONFIG names configs/explore/CONFIG.yaml)
set -uo pipefail
gg="$1"; src="$2"; out="$3"; name="$4"; cap="${5:-}"; min="${6:-0.99}"
extra=()
[ -n "$cap" ] && extra=(--max-sim-time "$cap")
rm -rf "$out"; mkdir -p "$out"
fail() { echo "FAIL: $*" >&2; exit 1; }
for gain in graph unknown; do
  "$gg" explore --config "$src/configs/explore/$name.yaml" --gain "$gain" --seed 1 \
    --no-pictures ${extra[@]+"${extra[@]}"} --out "$out/$gain" >"$out/$gain.log" 2>&1 ||
    fail "$gain exited $?: $(tail -5 "$out/$gain.log")"
  /usr/bin/python3 - "$out/$gain/metrics.json" "$name" "$cap" "$min" <<'PY' || fail "$gain: metrics.json"
import json, sys
m = json.load(open(sys.argv[1]))
assert m["world"] == sys.argv[2], m["world"]
if sys.argv[3]:
    assert m["termination_reason"] in ("no_candidates", "sim_time_cap"), m["termination_reason"]
else:
    assert m["termination_reason"] == "no_candidates", m["termination_reason"]
assert m["observed_coverage"] >= float(sys.argv[4]), m["observed_coverage"]
assert m["collisions"] == 0, m["collision_events"]
print(m["method"], "observed", round(100 * m["observed_coverage"], 2), "% in",
      round(m["sim_time_s"]), "s")
PY
done
echo "$name: both gains explored it${cap:+ (short form: $cap s, $min observed)}"
