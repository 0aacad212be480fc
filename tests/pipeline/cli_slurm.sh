#!/usr/bin/env bash
# `quadwalk slurm` without a Slurm: the two scripts it writes (every #SBATCH option, absolute
# paths), the commands it prints, the scripts run by hand as array tasks and summary job (shard
# files, the trials without result), --submit against a stand-in sbatch that records its
# arguments, and the errors for bad options. tests/cluster/ runs the same against a real Slurm.
set -u
bin=$1; src=$2
out=$(mktemp -d "${TMPDIR:-/tmp}/quadwalk_cli_slurm_XXXXXX") || exit 1
trap '[ "${QUADWALK_KEEP_TEST_DIRS:-}" = 1 ] || rm -rf "$out"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
qbin=$(readlink -f "$bin")
study=$(readlink -f "$src/config/study.yaml")

# Relative paths in, absolute paths out.
(cd "$out" && "$qbin" slurm "$src/config/study.yaml" -o rel --tasks 4 --partition short \
  --time 01:30:00 --mem 4G --cpus-per-task 2 --account lab1 --extra '--qos=low' \
  --extra '#SBATCH --mail-type=END' > printed.txt 2> stderr.txt) ||
  fail "slurm exited $?: $(cat "$out/stderr.txt")"
o=$out/rel
a=$o/slurm/array.sbatch; s=$o/slurm/summarize.sbatch
[ -d "$o/slurm/logs" ] || fail "no logs folder"
[ "$(cat "$out/printed.txt")" = "sbatch --parsable $a
sbatch --dependency=afterany:<array id> $s" ] || fail "printed: $(cat "$out/printed.txt")"
grep -q "wrote $a (4 array tasks for 35 trials) and $s" "$out/stderr.txt" ||
  fail "stderr: $(cat "$out/stderr.txt")"
[ "$(grep '^#SBATCH' "$a")" = "#SBATCH --job-name=quadwalk-dogs-2007
#SBATCH --array=1-4
#SBATCH --cpus-per-task=2
#SBATCH --output=$o/slurm/logs/run_%A_%a.log
#SBATCH --time=01:30:00
#SBATCH --mem=4G
#SBATCH --partition=short
#SBATCH --account=lab1
#SBATCH --qos=low
#SBATCH --mail-type=END" ] || fail "array #SBATCH lines: $(grep '^#SBATCH' "$a")"
grep -qxF "exec $qbin run $study -o $o --shard \"\${SLURM_ARRAY_TASK_ID}/4\" -j \"\${SLURM_CPUS_PER_TASK:-1}\"" "$a" ||
  fail "array command: $(grep exec "$a")"
[ "$(grep '^#SBATCH' "$s")" = "#SBATCH --job-name=quadwalk-dogs-2007-summary
#SBATCH --cpus-per-task=1
#SBATCH --output=$o/slurm/logs/summarize_%j.log
#SBATCH --time=01:30:00
#SBATCH --mem=4G
#SBATCH --partition=short
#SBATCH --account=lab1
#SBATCH --qos=low
#SBATCH --mail-type=END" ] || fail "summary #SBATCH lines: $(grep '^#SBATCH' "$s")"
grep -qxF "$qbin summarize $o --study $study" "$s" || fail "summary command: $(cat "$s")"
bash -n "$a" && bash -n "$s" || fail "a script is not valid bash"

# Run by hand: not an array task -> refused; task 2 of 4 -> exactly shard 2's trial files.
(unset SLURM_ARRAY_TASK_ID; bash "$a") > /dev/null 2>&1 && fail "ran outside an array task"
SLURM_ARRAY_TASK_ID=2 SLURM_CPUS_PER_TASK=1 bash "$a" > /dev/null 2>&1 || fail "task 2 failed"
mapfile -t all < <(cd "$src/sample_trials" && ls -d dog*/trial_* | sort)
shard2=(); rest=()
for i in "${!all[@]}"; do
  if [ $((i % 4)) = 1 ]; then shard2+=("${all[$i]}"); else rest+=("${all[$i]}"); fi
done
[ "$(cd "$o" && ls -d dog*/*.h5 | sort)" = "$(printf '%s.h5\n' "${shard2[@]}")" ] ||
  fail "task 2 wrote: $(cd "$o" && ls -d dog*/*.h5)"
# The summary job now: the other shards' trials listed, exit 1, the resubmission advised.
bash "$s" > "$out/sum1.txt" 2>&1
[ $? = 1 ] || fail "summary with missing trials did not exit 1: $(cat "$out/sum1.txt")"
[ "$(sed -n 's/^quadwalk: no result: //p' "$out/sum1.txt")" = "$(printf '%s\n' "${rest[@]}")" ] ||
  fail "missing list: $(cat "$out/sum1.txt")"
grep -q "quadwalk: ${#rest[@]} of 35 trials of $study have no result in $o" "$out/sum1.txt" ||
  fail "missing count: $(cat "$out/sum1.txt")"
grep -qF "id=\$(sbatch --parsable $a) && sbatch --dependency=afterany:\$id $s" "$out/sum1.txt" ||
  fail "advice: $(cat "$out/sum1.txt")"
for k in 1 3 4; do
  SLURM_ARRAY_TASK_ID=$k bash "$a" > /dev/null 2>&1 || fail "task $k failed"
done
bash "$s" > "$out/sum2.txt" 2>&1 || fail "summary after every task: $(cat "$out/sum2.txt")"
grep -q "no result" "$out/sum2.txt" && fail "trials reported missing: $(cat "$out/sum2.txt")"
"$qbin" run "$study" -o "$out/local" -q --no-figures || fail "local run"
for f in trials.csv table1.csv; do
  cmp -s "$out/local/summary/$f" "$o/summary/$f" || fail "$f differs from the local run's"
done

# --submit with a stand-in sbatch: the argument lists and the ids it prints.
mkdir -p "$out/fakebin"
cat > "$out/fakebin/sbatch" << EOF
#!/bin/bash
echo "\$*" >> "$out/sbatch_calls.txt"
n=\$(wc -l < "$out/sbatch_calls.txt")
[ "\$n" = 1 ] && echo 41 || echo "42;cluster"
EOF
chmod +x "$out/fakebin/sbatch"
PATH="$out/fakebin:$PATH" "$qbin" slurm "$study" -o "$o" --tasks 3 --submit > "$out/ids.txt" \
  2> "$out/submit_err.txt" || fail "submit: $(cat "$out/submit_err.txt")"
[ "$(cat "$out/ids.txt")" = "array job: 41
summary job: 42" ] || fail "ids: $(cat "$out/ids.txt")"
[ "$(cat "$out/sbatch_calls.txt")" = "--parsable $a
--parsable --dependency=afterany:41 $s" ] || fail "sbatch calls: $(cat "$out/sbatch_calls.txt")"
grep -q '^#SBATCH --array=1-3$' "$a" || fail "the resubmitted array has not 3 tasks"
printf '#!/bin/bash\necho "sbatch: error: Batch job submission failed" >&2\nexit 1\n' > "$out/fakebin/sbatch"
PATH="$out/fakebin:$PATH" "$qbin" slurm "$study" -o "$o" --tasks 3 --submit > /dev/null 2> "$out/e.txt"
[ $? = 1 ] || fail "a failing sbatch did not exit 1"
grep -q "sbatch $a failed (exit status 1; its message is above)" "$out/e.txt" ||
  fail "sbatch failure: $(cat "$out/e.txt")"
PATH=/nonexistent "$qbin" slurm "$study" -o "$o" --tasks 3 --submit > /dev/null 2> "$out/e.txt"
[ $? = 1 ] && grep -q "cannot run sbatch for $a: No such file or directory (not on PATH" "$out/e.txt" ||
  fail "no sbatch: $(cat "$out/e.txt")"

# Bad options: exit 2, the option and what was expected named, nothing written.
bad() {  # expected message, then the arguments
  local want=$1; shift
  "$qbin" slurm "$study" -o "$out/bad" "$@" > /dev/null 2> "$out/e.txt"
  [ $? = 2 ] || fail "slurm $* did not exit 2: $(cat "$out/e.txt")"
  grep -qF -- "$want" "$out/e.txt" || fail "slurm $*: $(cat "$out/e.txt")"
  [ ! -e "$out/bad/slurm" ] || fail "slurm $* wrote scripts"
}
bad "key '--tasks': expected at most the study's number of trials (35)" --tasks 36
bad "key '--tasks': expected a whole number of array tasks >= 1, got '0'" --tasks 0
bad "key '--time': expected a Slurm time limit" --tasks 2 --time 1h
bad "key '--mem': expected a memory size" --tasks 2 --mem 4GB
bad "key '--partition': expected a partition name" --tasks 2 --partition 'a b'
bad "key '--extra': expected an option other than --array" --tasks 2 --extra '--array=1-9'
bad "key '--extra': expected an sbatch option such as --qos=short" --tasks 2 --extra 'qos=x'
bad "--tasks is required" --partition p
"$qbin" slurm "$study" -o "$out/with space" --tasks 2 > /dev/null 2> "$out/e.txt"
[ $? = 2 ] && grep -q "key '-o': expected a folder whose absolute path has no white space" "$out/e.txt" ||
  fail "OUT with a space: $(cat "$out/e.txt")"
printf 'study: s\ndogs: [nope.yaml]\n' > "$out/bad_study.yaml"
"$qbin" slurm "$out/bad_study.yaml" -o "$out/bad" --tasks 2 > /dev/null 2> "$out/e.txt"
[ $? = 2 ] && grep -q "nope.yaml" "$out/e.txt" || fail "bad study: $(cat "$out/e.txt")"
echo "cli_slurm: all checks passed"
