#!/usr/bin/env bash
# Runs `quadwalk trial` on every bundled sample trial folder, one dog file
# per dog, writing OUT/<dog>/<trial>.h5 and OUT/<dog>/trials.csv.
# (The study batch `quadwalk run config/study.yaml` supersedes this script
# once it exists.)
set -uo pipefail
cd "$(dirname "$0")/.."
bin=${1:-build/quadwalk}
out=${2:-out}
status=0
for dogfile in config/dogs/*.yaml; do
  dog=$(basename "$dogfile" .yaml)
  [ -d "sample_trials/$dog" ] || continue
  mkdir -p "$out/$dog"
  csv="$out/$dog/trials.csv"
  first=1
  for trial in sample_trials/"$dog"/*/; do
    if [ $first = 1 ]; then
      "$bin" trial "$trial" --dog "$dogfile" -o "$out/$dog" > "$csv" || status=1
      first=0
    else
      "$bin" trial "$trial" --dog "$dogfile" -o "$out/$dog" --no-header >> "$csv" || status=1
    fi
  done
  echo "wrote $csv and $(ls "$out/$dog"/*.h5 | wc -l) trial files in $out/$dog/"
  column -s, -t < "$csv" | cut -c1-150
done
exit $status
