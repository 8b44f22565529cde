#!/bin/sh
# vgr-operator --calibrate-hand-eye on the simulated calibration-board cell: the five-method
# table, the chosen mount against the cell's own (within 1 mm and 0.2 degrees; measured 0.28 mm
# and 0.06 degrees), the written YAML that --camera-mount reads, and the exit codes of bad input
# (2), a board that is not in view (1) and an output that cannot be written (4).
# Usage: test_app_calibrate_hand_eye.sh BUILD_DIR
set -eu
app="$1/bin/vgr-operator"
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
fail() { echo "FAIL: $1"; exit 1; }

out="$dir/out.txt"
"$app" --calibrate-hand-eye --scenario calibration-board --board 9x6 --square 30 \
  --output "$dir/mount.yaml" >"$out"
cat "$out"
for method in Tsai Park Horaud Daniilidis; do
  grep -q "^$method  *[0-9.]*  *[0-9.]*  *[0-9.]*  *[0-9.]*" "$out" || fail "row of $method"
done
grep -q "^Andreff" "$out" || fail "row of Andreff"
grep -q "<- best" "$out" || fail "the best is marked"
grep -q "^Visited 16 poses" "$out" || fail "16 poses visited"
mm=$(sed -n 's/^Against the simulated cell.s mount: \([0-9.]*\) mm, \([0-9.]*\) deg off/\1/p' "$out")
deg=$(sed -n 's/^Against the simulated cell.s mount: \([0-9.]*\) mm, \([0-9.]*\) deg off/\2/p' "$out")
echo "mount off by $mm mm and $deg deg"
awk -v m="$mm" -v d="$deg" 'BEGIN { exit !(m != "" && m < 1.0 && d < 0.2) }' \
  || fail "mount off by $mm mm, $deg deg"
grep -q "^camera_in_flange:" "$dir/mount.yaml" || fail "camera_in_flange in the YAML"
# The file is what --camera-mount reads: a short headless run accepts it.
"$app" --headless --scenario calibration-board --mode watch --duration 1 \
  --camera-mount "$dir/mount.yaml" >"$dir/watch.txt" 2>&1 || fail "--camera-mount refused the file: $(cat "$dir/watch.txt")"

code() { set +e; "$@" >"$dir/o" 2>"$dir/err"; c=$?; set -e; echo $c; }
[ "$(code "$app" --calibrate-hand-eye --board 9x6 --square 30 --output "$dir/x.yaml")" -eq 2 ] \
  || fail "no --scenario: exit 2"
grep -q "needs --scenario SCENE" "$dir/err" || fail "no --scenario message: $(cat "$dir/err")"
[ "$(code "$app" --calibrate-hand-eye --scenario calibration-board --board 9 --square 30 --output "$dir/x.yaml")" -eq 2 ] \
  || fail "bad --board: exit 2"
grep -q "expected COLSxROWS" "$dir/err" || fail "bad --board message: $(cat "$dir/err")"
[ "$(code "$app" --calibrate-hand-eye --scenario no-such-scene --board 9x6 --square 30 --output "$dir/x.yaml")" -eq 2 ] \
  || fail "unknown scene: exit 2"
grep -q "no-such-scene" "$dir/err" || fail "unknown scene message: $(cat "$dir/err")"
[ "$(code "$app" --calibrate-hand-eye --scenario calibration-board --board 9x6 --square 30 --poses 40 --output "$dir/x.yaml")" -eq 2 ] \
  || fail "--poses 40: exit 2"
[ "$(code "$app" --calibrate-hand-eye --scenario calibration-board --board 9x6 --square 30 --stereo "$dir/none.yaml" --output "$dir/x.yaml")" -eq 2 ] \
  || fail "missing --stereo file: exit 2"
grep -q "none.yaml" "$dir/err" || fail "missing --stereo message: $(cat "$dir/err")"
[ "$(code "$app" --calibrate-hand-eye --scenario calibration-board --board 7x5 --square 30 --output "$dir/x.yaml")" -eq 1 ] \
  || fail "a board not in view: exit 1"
grep -q "not in view" "$dir/err" || fail "board not in view message: $(cat "$dir/err")"
[ "$(code "$app" --calibrate-hand-eye --scenario calibration-board --board 9x6 --square 30 --output "$dir/no/such/dir/x.yaml")" -eq 4 ] \
  || fail "an output that cannot be written: exit 4"
echo "PASS"
