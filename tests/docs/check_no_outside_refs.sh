#!/usr/bin/env bash
# Nothing in the repository may point at files outside it: a user's clone has only the
# repository. Fails when a tracked file mentions the shared folder beside the checkout
# ("../" + "shared") or its absolute path ("/work/" + "shared"). The one exception is the line
# of test plumbing that sets the default of QUADWALK_SHARED_DIR (the real-data folder, used
# only when present) in the files listed in `allowed` below.
#
#   check_no_outside_refs.sh SOURCE_DIR
set -u
src=${1:?usage: check_no_outside_refs.sh SOURCE_DIR}
# The patterns are split so that this file does not match itself.
rel="../""shared"
abs="/work/""shared"
allowed=(cmake/QuadwalkTargets.cmake scripts/fuzz.sh)

if git -C "$src" rev-parse --is-inside-work-tree > /dev/null 2>&1; then
  hits=$(git -C "$src" grep -n -I -F -e "$rel" -e "$abs" -- . || true)
else  # not a git checkout (an unpacked archive): every file but build folders
  hits=$(cd "$src" && grep -rn -I -F -e "$rel" -e "$abs" --exclude-dir=.git \
           --exclude-dir='build*' . | sed 's|^\./||' || true)
fi

bad=""
while IFS= read -r line; do
  [ -z "$line" ] && continue
  file=${line%%:*}
  ok=0
  for a in "${allowed[@]}"; do
    if [ "$file" = "$a" ] && [[ "$line" == *QUADWALK_SHARED_DIR* ]]; then ok=1; fi
  done
  [ $ok = 1 ] || bad+="$line"$'\n'
done <<< "$hits"

if [ -n "$bad" ]; then
  echo "FAIL: references to files outside the repository (point them at docs/spec/ or the"
  echo "real-data folder through QUADWALK_SHARED_DIR instead):"
  printf '%s' "$bad"
  exit 1
fi
echo "check_no_outside_refs: no tracked file refers outside the repository"
