#!/usr/bin/env bash
# `quadwalk trial` from the outside: the printed row, --json, exit statuses
# (0 ok, 1 failed trial, 2 bad configuration or command line).
set -u
bin=$1; src=$2
# A fresh folder of this run's own, removed at exit (QUADWALK_KEEP_TEST_DIRS=1 keeps it).
out=$(mktemp -d "${TMPDIR:-/tmp}/quadwalk_cli_trial_XXXXXX") || exit 1
trap '[ "${QUADWALK_KEEP_TEST_DIRS:-}" = 1 ] || rm -rf "$out"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

row=$("$bin" trial "$src/sample_trials/dog3/trial_01" --dog "$src/config/dogs/dog3.yaml" -o "$out")
[ $? = 0 ] || fail "good trial did not exit 0"
echo "$row" | head -1 | grep -q '^dog,trial,status,direction,V_mps,T_s,phase_pct,theta_hind_deg,froude,ER,CR,Ep_amp_obs_J,Ep_amp_mod_J,dvx_resid_mps,dvz_resid_mps' || fail "header: $row"
echo "$row" | sed -n 2p | grep -q '^dog3,trial_01,ok,+x,' || fail "row: $row"
[ -f "$out/trial_01.h5" ] || fail "no HDF5 file"

json=$("$bin" trial "$src/sample_trials/dog3/trial_01" --dog "$src/config/dogs/dog3.yaml" -o "$out" --json)
echo "$json" | grep -q '"status":"ok"' || fail "json: $json"
echo "$json" | grep -q '"theta_hind_deg":' || fail "json keys: $json"

mkdir -p "$out/broken"; cp "$src/sample_trials/dog3/trial_01/grf.csv" "$out/broken/"
"$bin" trial "$out/broken" --dog "$src/config/dogs/dog3.yaml" -o "$out" > "$out/broken.txt" 2>&1
[ $? = 1 ] || fail "broken trial did not exit 1"
grep -q 'failed: .*markers.csv: file not found' "$out/broken.txt" || fail "reason: $(cat "$out/broken.txt")"

printf 'id: d\nmass_kg: x\n' > "$out/bad_dog.yaml"
"$bin" trial "$src/sample_trials/dog3/trial_01" --dog "$out/bad_dog.yaml" -o "$out" > "$out/bad_dog.txt" 2>&1
[ $? = 2 ] || fail "bad dog file did not exit 2"
grep -q "bad_dog.yaml:2:10: key 'mass_kg': expected a number" "$out/bad_dog.txt" || fail "dog error: $(cat "$out/bad_dog.txt")"

"$bin" trial > /dev/null 2>&1
[ $? = 2 ] || fail "missing arguments did not exit 2"
echo "cli_trial: all checks passed"
