#!/usr/bin/env bash
# metrics.json against its one definition, docs/metrics.schema.json: a real run's file, the
# plotting fixture's, and the keys scripts/plot_exploration reads; then the checker itself on
# broken copies (a missing key, an extra key, a wrong type, an out-of-range coverage, an
# unknown termination reason), each of which it must reject.
# Usage: test_metrics_schema.sh GRAPHGAIN SOURCE_DIR OUT_DIR
set -euo pipefail
exe="$1"; src="$2"; out="$3"
here="$src/tests/scripts"
schema="$src/docs/metrics.schema.json"
check="$here/check_metrics_schema.py"
rm -rf "$out"; mkdir -p "$out"

"$exe" explore --config "$src/configs/explore/railing_room.yaml" --max-sim-time 15 \
  --no-pictures --shadow-gain --out "$out/run" > "$out/run.log" 2>&1 \
  || { cat "$out/run.log"; echo "FAILED: the exploration run"; exit 1; }
"$here/make_explore_fixture.py" "$out/fixture" > /dev/null
python3 "$check" "$schema" --script "$src/scripts/plot_exploration" "$out/run/metrics.json" \
  "$out/fixture/metrics.json" || { echo "FAILED: files or scripts off the schema"; exit 1; }

# Each broken copy must be rejected, naming what is wrong.
mutate() {  # name, python expression on m, expected text
  python3 - "$out/run/metrics.json" "$out/$1.json" "$2" <<'PY'
import json, sys
m = json.load(open(sys.argv[1]))
exec(sys.argv[3])
json.dump(m, open(sys.argv[2], "w"))
PY
  if python3 "$check" "$schema" "$out/$1.json" > "$out/$1.txt"; then
    echo "FAILED: the checker accepted $1"; exit 1
  fi
  grep -q -- "$3" "$out/$1.txt" || { cat "$out/$1.txt"; echo "FAILED: $1 not named"; exit 1; }
}
mutate missing_key 'del m["graph_reach"]' "required key 'graph_reach'"
mutate extra_key 'm["final_gain"] = 1' "key 'final_gain' is not in the schema"
mutate wrong_type 'm["collisions"] = "none"' "collisions"
mutate coverage_range 'm["observed_coverage"] = 1.5' "maximum"
mutate bad_reason 'm["termination_reason"] = "coverage_reached"' "is not one of"
mutate phase_key 'm["wall"]["gain_ms"]["p99"] = 1.0' "key 'p99'"
# A script reading a key the schema does not define.
printf 'm = read_json(os.path.join(d, "metrics.json"), ["method"])\nx = m["final_gain"]\n' \
  > "$out/reader.py"
if python3 "$check" "$schema" --script "$out/reader.py" > "$out/reader.txt"; then
  echo "FAILED: the checker accepted a script reading an undefined key"; exit 1
fi
grep -q "final_gain" "$out/reader.txt" || { cat "$out/reader.txt"; exit 1; }
echo "metrics schema: run, fixture and plot_exploration follow docs/metrics.schema.json"
