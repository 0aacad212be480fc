#!/usr/bin/env bash
# `quadwalk run --uncertainty DRAWS`: the draws are the same for -j 1 and -j 2, trials.csv is
# the one a run without it writes, and OUT/summary/uncertainty.csv has the documented columns.
set -euo pipefail
QW=$1
SRC=$2
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
DOG=$SRC/config/dogs/dog5.yaml  # 10 trials
"$QW" run "$DOG" -o "$T/plain" -j 1 -q --no-figures
"$QW" run "$DOG" -o "$T/j1" -j 1 -q --no-figures --uncertainty 3
"$QW" run "$DOG" -o "$T/j2" -j 2 -q --no-figures --uncertainty 3
cmp "$T/j1/summary/uncertainty.csv" "$T/j2/summary/uncertainty.csv"
cmp "$T/plain/summary/trials.csv" "$T/j1/summary/trials.csv"
[ ! -e "$T/plain/summary/uncertainty.csv" ] || { echo "uncertainty.csv without --uncertainty"; exit 1; }
head -1 "$T/j1/summary/uncertainty.csv" | grep -qx 'dog,trial,quantity,estimate,mean,sd,lo95,hi95,source'
# 10 trials x 9 quantities x (measurement, processing, total)
rows=$(($(wc -l <"$T/j1/summary/uncertainty.csv") - 1))
[ "$rows" -eq 270 ] || { echo "expected 270 rows, got $rows"; exit 1; }
# Table 1's bootstrap intervals of the means belong to the analysis: empty without it, numbers
# with it (the same for -j 1 and -j 2); so do Fig. 4's (the ER fit's c0_lo95, field 11).
cmp "$T/j1/summary/table1.csv" "$T/j2/summary/table1.csv"
[ "$(sed -n 2p "$T/plain/summary/table1.csv" | cut -d, -f13-16)" = ",,," ] ||
  { echo "table1 intervals without --uncertainty"; exit 1; }
sed -n 2p "$T/j1/summary/table1.csv" | cut -d, -f13-16 |
  grep -Eq '^-?[0-9.e+-]+,-?[0-9.e+-]+,-?[0-9.e+-]+,-?[0-9.e+-]+$' ||
  { echo "no table1 intervals with --uncertainty"; exit 1; }
[ -z "$(grep '^dog5,ER,' "$T/plain/summary/fig4_fits.csv" | cut -d, -f11)" ] ||
  { echo "fig4 intervals without --uncertainty"; exit 1; }
grep '^dog5,ER,' "$T/j1/summary/fig4_fits.csv" | cut -d, -f11 | grep -Eq '^-?[0-9]' ||
  { echo "no fig4 intervals with --uncertainty"; exit 1; }
# --uncertainty 0 turns it off again: the file goes.
"$QW" run "$DOG" -o "$T/j1" -j 1 -q --no-figures --uncertainty 0
[ ! -e "$T/j1/summary/uncertainty.csv" ] || { echo "uncertainty.csv left after --uncertainty 0"; exit 1; }
cmp "$T/plain/summary/table1.csv" "$T/j1/summary/table1.csv"
# A negative count is refused by the command line.
if "$QW" run "$DOG" -o "$T/bad" --uncertainty -1 2>"$T/err"; then echo "accepted -1"; exit 1; fi
grep -q -- "--uncertainty" "$T/err"
echo "cli_uncertainty: ok"
