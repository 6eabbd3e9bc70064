#!/usr/bin/env bash
# The office world (24 rooms behind standard 0.9 m doors) at the shipped settings, unchanged:
# both gains explore it to 99 % observed coverage without a collision (issue #22, section 1).
# Usage: test_office_cli.sh GRAPHGAIN SOURCE_DIR OUT_DIR
set -uo pipefail
gg="$1"; src="$2"; out="$3"
rm -rf "$out"; mkdir -p "$out"
fail() { echo "FAIL: $*" >&2; exit 1; }
for gain in graph unknown; do
  "$gg" explore --config "$src/configs/explore/office.yaml" --gain "$gain" --seed 1 \
    --no-pictures --out "$out/$gain" >"$out/$gain.log" 2>&1 ||
    fail "$gain exited $?: $(tail -5 "$out/$gain.log")"
  /usr/bin/python3 - "$out/$gain/metrics.json" <<'PY' || fail "$gain: metrics.json"
import json, sys
m = json.load(open(sys.argv[1]))
assert m["world"] == "office", m["world"]
assert m["termination_reason"] == "no_candidates", m["termination_reason"]
assert m["observed_coverage"] >= 0.99, m["observed_coverage"]
assert m["collisions"] == 0, m["collision_events"]
print(m["method"], "observed", round(100 * m["observed_coverage"], 2), "% in",
      round(m["sim_time_s"]), "s")
PY
done
echo "office: both gains explored it"
