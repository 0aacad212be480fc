#!/usr/bin/env bash
# `quadwalk inspect` and `quadwalk convert` from the outside, on the c3d.org
# samples bundled in tests/data (facts from the real-data folder's README, when present).
set -u
bin=$1; src=$2
# A fresh folder of this run's own, removed at exit (QUADWALK_KEEP_TEST_DIRS=1 keeps it).
out=$(mktemp -d "${TMPDIR:-/tmp}/quadwalk_cli_formats_XXXXXX") || exit 1
trap '[ "${QUADWALK_KEEP_TEST_DIRS:-}" = 1 ] || rm -rf "$out"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

j=$("$bin" inspect "$src/tests/data/c3d-org/TYPE-3.c3d" --json) || fail "inspect TYPE-3 exit $?"
for key in '"format":"c3d"' '"processor":"dec"' '"storage":"int16"' '"point_rate_hz":60' \
           '"analog_rate_hz":60' '"first_frame":1' '"last_frame":515'; do
  echo "$j" | grep -q "$key" || fail "TYPE-3 inspect lacks $key: $j"
done
# Four plates, types 3, 3, 2, 2, from the padded channel table.
types=$(echo "$j" | grep -o '"type":[0-9]' | tr -d '\n')
[ "$types" = '"type":3"type":3"type":2"type":2' ] || fail "plate types: $types"

j=$("$bin" inspect "$src/tests/data/c3d-org/Eb015sr.c3d" --json) || fail "inspect Eb015sr"
echo "$j" | grep -q '"processor":"mips"' || fail "Eb015sr processor: $j"
echo "$j" | grep -q '"storage":"float"' || fail "Eb015sr storage: $j"

"$bin" convert "$src/tests/data/c3d-org/Eb015pi.c3d" -o "$out/eb" > /dev/null || fail "convert exit"
head -1 "$out/eb/grf.csv" | grep -q '^time,Fx,Fy,Fz,Fx_1,Fy_1,Fz_1,Fx_2,Fy_2,Fz_2$' || fail "grf header: $(head -1 "$out/eb/grf.csv")"
# 450 frames x 4 analog samples per frame.
[ "$(($(wc -l < "$out/eb/grf.csv") - 1))" = 1800 ] || fail "grf rows"
[ "$(($(wc -l < "$out/eb/markers.csv") - 1))" = 450 ] || fail "marker rows"
# Markers in metres: every coordinate within 5 m of the origin.
awk -F, 'NR > 1 { for (i = 2; i <= NF; ++i) if ($i != "" && ($i > 5 || $i < -5)) bad = 1 }
         END { exit bad }' "$out/eb/markers.csv" || fail "markers not in metres"

msg=$("$bin" inspect "$src/README.md" 2>&1)
[ $? = 1 ] || fail "inspect of a non-data file did not exit 1"
echo "$msg" | grep -q 'README.md: not a C3D, QTM TSV, TRC, MOT or CSV file' || fail "message: $msg"
echo "cli_formats: all checks passed"
