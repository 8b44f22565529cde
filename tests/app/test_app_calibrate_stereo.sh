#!/bin/sh
# vgr-operator --calibrate-stereo on the real chessboard pairs of opencv-doc, named
# left-NNNN.jpg / right-NNNN.jpg, plus three pairs that must be named with their reason: one
# without the board in its right image, one of another image size, one left image without its
# right. Checks the table, the rejections, the exit codes and the written file.
# Usage: test_app_calibrate_stereo.sh BUILD_DIR DOC_DATA_DIR
set -eu
app="$1/bin/vgr-operator"
data="$2"
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
for n in 01 02 03 04 05 06 07 08 09 11 12 13 14; do
  ln -s "$data/left$n.jpg" "$dir/left-00$n.jpg"
  ln -s "$data/right$n.jpg" "$dir/right-00$n.jpg"
done
ln -s "$data/left01.jpg" "$dir/left-0020.jpg"
ln -s "$data/stuff.jpg" "$dir/right-0020.jpg"   # no board
ln -s "$data/left.jpg" "$dir/left-0021.jpg"     # 612x459
ln -s "$data/right.jpg" "$dir/right-0021.jpg"
ln -s "$data/left02.jpg" "$dir/left-0022.jpg"   # no partner

out="$dir/out.txt"
"$app" --calibrate-stereo "$dir" --board 9x6 --square 25 --output "$dir/stereo.yaml" >"$out"
cat "$out"
fail() { echo "FAIL: $1"; exit 1; }
[ "$(grep -c '^left-00[0-9][0-9].jpg  *54 ' "$out")" -eq 13 ] || fail "13 views in the table"
grep -q '^Rejected 2 of 15 pairs:' "$out" || fail "2 of 15 pairs rejected"
grep -q 'left-0020.jpg: right: no 9x6 chessboard found' "$out" || fail "pair 20 named: no board"
grep -q 'left-0021.jpg: image size 612x459 / 612x459 differs from the first pair.s 640x480' "$out" \
  || fail "pair 21 named: image size"
grep -q 'Not paired: left-0022.jpg: no right image with number 22' "$out" || fail "left-0022 named"
rms=$(sed -n 's/^Stereo RMS \([0-9.]*\) px.*/\1/p' "$out")
echo "stereo RMS $rms px"
awk -v r="$rms" 'BEGIN { exit !(r > 0 && r < 0.5) }' || fail "RMS $rms px not below 0.5"
for field in K1 D1 K2 D2 R T R1 R2 P1 P2 Q per_view_errors image_width rms; do
  grep -q "^$field:" "$dir/stereo.yaml" || fail "field $field in the YAML"
done

# Bad input: a message naming what is wrong, non-zero exit.
if "$app" --calibrate-stereo "$dir/none" --board 9x6 --square 25 --output "$dir/x.yaml" 2>"$dir/err"; then
  fail "a missing folder is accepted"
fi
grep -q "none: not a folder" "$dir/err" || fail "missing folder message: $(cat "$dir/err")"
if "$app" --calibrate-stereo "$dir" --board 9x6 --output "$dir/x.yaml" 2>"$dir/err"; then
  fail "a missing --square is accepted"
fi
grep -q "needs --board COLSxROWS, --square MM and --output FILE" "$dir/err" || fail "missing --square"
echo "PASS"
