#!/usr/bin/env bash
# Smoke test of scripts/plot_exploration: builds a synthetic exploration directory with
# make_explore_fixture.py, plots it and checks that every expected picture is a non-empty PNG of
# a readable size, that --no-snapshots/--snapshots-only select the right pictures, that a world
# of two storeys gets a trajectory panel per storey and a snapshot per selected storey
# (--storey), and that bad input gives exit code 2 with a one-line message naming the file
# (exit 3 without matplotlib).
# Usage: tests/scripts/test_plot_exploration.sh OUT_DIR   (only OUT_DIR/plot_* is written)
# Exit 0 = passed, 1 = failed, 77 = skipped (python3-matplotlib missing for /usr/bin/python3).
set -uo pipefail
[ $# -eq 1 ] || { echo "usage: $0 OUT_DIR" >&2; exit 2; }
here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/../.." && pwd)"
plot="$root/scripts/plot_exploration"
out="$1"
mkdir -p "$out"
out="$(cd "$out" && pwd)"
passed=0
failed=0
check() {  # check DESCRIPTION COMMAND...: runs COMMAND, counts and reports the result
  local what="$1"
  shift
  if "$@"; then passed=$((passed + 1)); else failed=$((failed + 1)); echo "FAILED: $what" >&2; fi
}
png_width() {  # png_width FILE: the width in pixels from the IHDR chunk
  od -An -tu1 -j16 -N4 "$1" | awk '{print $1*16777216 + $2*65536 + $3*256 + $4}'
}
is_png() {  # is_png FILE: exists, PNG signature, at least 1000 x 600 pixels
  [ -s "$1" ] || { echo "$1: missing or empty" >&2; return 1; }
  [ "$(head -c 8 "$1" | od -An -tx1 | tr -d ' \n')" = "89504e470d0a1a0a" ] ||
    { echo "$1: not a PNG" >&2; return 1; }
  local w h
  read -r w h < <(od -An -tu1 -j16 -N8 "$1" |
    awk '{print $1*16777216 + $2*65536 + $3*256 + $4, $5*16777216 + $6*65536 + $7*256 + $8}')
  [ "$w" -ge 1000 ] && [ "$h" -ge 600 ] || { echo "$1: only ${w}x${h} pixels" >&2; return 1; }
}
fails_with() {  # fails_with CODE WORD DIR [ARGS...]: exit CODE, one stderr line naming WORD
  local code="$1" word="$2" rc err
  shift 2
  err="$("$plot" "$@" 2>&1 >/dev/null)"
  rc=$?
  [ "$rc" -eq "$code" ] || { echo "exit code $rc, expected $code; stderr: $err" >&2; return 1; }
  [ "$(printf '%s\n' "$err" | wc -l)" -eq 1 ] || { echo "not one line: $err" >&2; return 1; }
  case "$err" in *Traceback*) echo "traceback: $err" >&2; return 1 ;; esac
  case "$err" in *"$word"*) ;; *) echo "message does not name $word: $err" >&2; return 1 ;; esac
}
no_leftovers() {  # no_leftovers DIR: no temporary files of the atomic writes remain
  [ -z "$(find "$1" -name '.*.tmp')" ] || { echo "temporary files left in $1" >&2; return 1; }
}

fixture="$out/plot_fixture"
rm -rf "$fixture" "$out/plot_no_snapshots" "$out/plot_snapshots_only" "$out/plot_bad" "$out/plot_storeys"
"$here/make_explore_fixture.py" "$fixture" || { echo "FAILED: make_explore_fixture.py" >&2; exit 1; }
cp -r "$fixture" "$out/plot_no_snapshots"
cp -r "$fixture" "$out/plot_snapshots_only"

no_matplotlib() {  # /usr/bin/python3 -S hides dist-packages: exit 3, one line naming the package
  local err rc
  err="$(/usr/bin/python3 -S "$plot" "$fixture" 2>&1 >/dev/null)"
  rc=$?
  [ "$rc" -eq 3 ] && [ "$(printf '%s\n' "$err" | wc -l)" -eq 1 ] && [[ "$err" == *python3-matplotlib* ]] ||
    { echo "exit code $rc, stderr: $err" >&2; return 1; }
}
check "exit 3 and one line without matplotlib" no_matplotlib

"$plot" "$fixture"
rc=$?
if [ "$rc" -eq 3 ]; then
  echo "SKIPPED: python3-matplotlib is not installed for /usr/bin/python3 (scripts/setup installs it)" >&2
  exit 77
fi
check "plot_exploration exits 0" test "$rc" -eq 0
for name in trajectory coverage phase_times snapshot_00017; do
  check "$name.png" is_png "$fixture/pictures/$name.png"
done
check "no temporary files" no_leftovers "$fixture/pictures"

"$plot" "$out/plot_no_snapshots" --no-snapshots
check "--no-snapshots exits 0" test $? -eq 0
check "--no-snapshots writes trajectory.png" is_png "$out/plot_no_snapshots/pictures/trajectory.png"
check "--no-snapshots writes no snapshot" test ! -e "$out/plot_no_snapshots/pictures/snapshot_00017.png"
"$plot" "$out/plot_snapshots_only" --snapshots-only
check "--snapshots-only exits 0" test $? -eq 0
check "--snapshots-only writes the snapshot" is_png "$out/plot_snapshots_only/pictures/snapshot_00017.png"
check "--snapshots-only writes no trajectory" test ! -e "$out/plot_snapshots_only/pictures/trajectory.png"

# Two storeys: one trajectory panel per storey (a picture half as wide again as the one-panel
# picture), the snapshot at the robot's storey and, with --storey, at another.
storeys="$out/plot_storeys"
"$here/make_explore_fixture.py" "$storeys" --storeys || { echo "FAILED: make_explore_fixture.py --storeys" >&2; exit 1; }
"$plot" "$storeys"
check "two storeys: exits 0" test $? -eq 0
check "two storeys: trajectory.png" is_png "$storeys/pictures/trajectory.png"
wider() {  # the two-panel trajectory picture is at least 1.4 times as wide as the one-panel one
  local one two
  one="$(png_width "$fixture/pictures/trajectory.png")"
  two="$(png_width "$storeys/pictures/trajectory.png")"
  [ $((10 * two)) -ge $((14 * one)) ] || { echo "widths $one (one storey) and $two (two)" >&2; return 1; }
}
check "two storeys: a trajectory panel per storey" wider
check "two storeys: snapshot_00017.png" is_png "$storeys/pictures/snapshot_00017.png"
"$plot" "$storeys" --snapshots-only --storey 1
check "--storey 1 exits 0" test $? -eq 0
check "--storey 1 writes snapshot_00017_storey_1.png" is_png "$storeys/pictures/snapshot_00017_storey_1.png"
check "--storey 2 of two storeys" fails_with 2 snapshot.json "$storeys" --snapshots-only --storey 2
check "--storey 0 of one storey" fails_with 2 snapshot.json "$fixture" --snapshots-only --storey 0
rm "$storeys/top/map_storey_1.png"
check "two storeys: missing map_storey_1.png" fails_with 2 map_storey_1.png "$storeys" --no-snapshots

# Bad input: exit 2 and a one-line message naming the file.
bad="$out/plot_bad"
reset_bad() { rm -rf "$bad" && cp -r "$fixture" "$bad" && rm -rf "$bad/pictures"; }
reset_bad && rm "$bad/metrics.json"
check "missing metrics.json" fails_with 2 metrics.json "$bad"
reset_bad && echo '{"method": "graph",' > "$bad/metrics.json"
check "corrupt metrics.json" fails_with 2 metrics.json "$bad"
reset_bad && sed -i '1s/floor,//' "$bad/coverage.csv"
check "coverage.csv without the floor column" fails_with 2 coverage.csv "$bad"
reset_bad && sed -i '5s/^[^,]*,/oops,/' "$bad/trajectory.csv"
check "trajectory.csv with a bad number" fails_with 2 trajectory.csv "$bad"
reset_bad && head -c 100 "$fixture/top/truth.png" > "$bad/top/truth.png"
check "truncated truth.png" fails_with 2 truth.png "$bad"
reset_bad && rm "$bad/snapshots/iter_00017/hull.csv"
check "missing snapshot hull.csv" fails_with 2 hull.csv "$bad" --snapshots-only
check "missing DIR" fails_with 2 metrics.json "$out/plot_does_not_exist"

echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
