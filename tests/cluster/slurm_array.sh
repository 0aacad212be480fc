#!/usr/bin/env bash
# `quadwalk slurm --submit` against a real single-node Slurm (Debian's slurm-wlm and munge),
# started here in a temporary folder and stopped by pid at the end, also when a check fails:
#
#  1. the bundled study as 4 array tasks and the summary job: trials.csv and table1.csv
#     byte-identical to a local `quadwalk run`;
#  2. again in a fresh OUT, with array task 2 held in the middle of its shard (hold_rename.so:
#     two of its trial files renamed into place, the third written and not renamed) and then
#     cancelled with scancel: the summary job runs after it (afterany), lists exactly the trials
#     without result and exits 1; a resubmission computes only those (the other trial files keep
#     their inode and modification time), and the summaries are then byte-identical too.
#
# Not run (exit 77, ctest's SKIP_RETURN_CODE) when not root, when the packages are absent, or
# without sysfs (a chroot with no /sys: slurmd's hardware discovery, hwloc, needs it).
# Usage: slurm_array.sh QUADWALK_BINARY SOURCE_DIR HOLD_RENAME_SO
set -u
bin=$1; src=$2; hold=$3
export PATH="$PATH:/usr/sbin:/sbin"

not_run() { echo "NOT RUN: $*"; exit 77; }
[ "$(id -u)" = 0 ] || not_run "needs root (the test's slurmd runs as root, SlurmUser=root)"
for c in munged mungekey slurmctld slurmd sbatch squeue scontrol scancel sinfo; do
  command -v "$c" > /dev/null ||
    not_run "$c not found: install Debian's slurm-wlm and munge (scripts/setup.sh --deps-only)"
done
[ -d /sys/devices/system/cpu ] ||
  not_run "no /sys/devices/system/cpu (sysfs not mounted): slurmd cannot discover this host's CPUs"

# Everything of this run in one fresh folder (QUADWALK_KEEP_TEST_DIRS=1 keeps it).
work=$(mktemp -d "${TMPDIR:-/tmp}/quadwalk_cluster_XXXXXX") || exit 1
chmod 755 "$work"  # munged wants its socket reachable by all (execute on every folder)
run=$work/slurm
mkdir -p "$run/state" "$run/spool" "$run/log" "$run/pid"

stop_pid() {  # the daemon whose pid file is $1: TERM, then KILL after 10 s
  local f=$1 pid
  [ -s "$f" ] || return 0
  pid=$(cat "$f")
  kill "$pid" 2> /dev/null || return 0
  for _ in $(seq 100); do kill -0 "$pid" 2> /dev/null || return 0; sleep 0.1; done
  kill -9 "$pid" 2> /dev/null
}
cleanup() {
  if [ -s "$run/pid/slurmctld.pid" ]; then
    scancel --quiet --full --user=root 2> /dev/null  # jobs of this cluster only (SLURM_CONF)
    for _ in $(seq 50); do [ -z "$(squeue -h 2> /dev/null)" ] && break; sleep 0.2; done
  fi
  stop_pid "$run/pid/slurmd.pid"
  stop_pid "$run/pid/slurmctld.pid"
  stop_pid "$run/pid/munged.pid"
  [ "${QUADWALK_KEEP_TEST_DIRS:-}" = 1 ] || rm -rf "$work"
}
trap cleanup EXIT
fail() {
  echo "FAIL: $*"
  for f in "$run"/log/*.log; do echo "--- $f"; tail -20 "$f"; done
  exit 1
}

# Two free ports on the loopback address (a connection refused means free).
port_free() { ! (exec 3<> "/dev/tcp/127.0.0.1/$1") 2> /dev/null; }
ports=()
for _ in $(seq 200); do
  p=$((20000 + RANDOM % 40000))
  [ "${ports[0]:-}" != "$p" ] && port_free "$p" && ports+=("$p")
  [ ${#ports[@]} = 2 ] && break
done
[ ${#ports[@]} = 2 ] || fail "no two free ports on 127.0.0.1"

# munge: a key made for this test, its own socket, pid, log and seed files.
mungekey --create --keyfile="$run/munge.key" > /dev/null 2>&1 || fail "mungekey"
chmod 600 "$run/munge.key"
munged --key-file="$run/munge.key" --socket="$run/munge.socket" \
  --pid-file="$run/pid/munged.pid" --log-file="$run/log/munged.log" \
  --seed-file="$run/munge.seed" || fail "munged did not start"

host=$(hostname -s)
cat > "$run/slurm.conf" << EOF
ClusterName=quadwalktest
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=${ports[0]}
SlurmdPort=${ports[1]}
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$run/munge.socket
CredType=cred/munge
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerType=sched/builtin
StateSaveLocation=$run/state
SlurmdSpoolDir=$run/spool
SlurmctldPidFile=$run/pid/slurmctld.pid
SlurmdPidFile=$run/pid/slurmd.pid
SlurmctldLogFile=$run/log/slurmctld.log
SlurmdLogFile=$run/log/slurmd.log
AccountingStorageType=accounting_storage/none
JobAcctGatherType=jobacct_gather/none
JobCompType=jobcomp/none
MpiDefault=none
ReturnToService=2
KillWait=2
MinJobAge=600
NodeName=$host NodeAddr=127.0.0.1 CPUs=$(nproc) State=UNKNOWN
PartitionName=test Nodes=$host Default=YES MaxTime=INFINITE State=UP
EOF
export SLURM_CONF=$run/slurm.conf
slurmctld -i || fail "slurmctld did not start"
slurmd || fail "slurmd did not start"
for _ in $(seq 150); do
  [ "$(sinfo -h -o %T 2> /dev/null)" = idle ] && break
  sleep 0.2
done
[ "$(sinfo -h -o %T)" = idle ] || fail "the node did not become idle: $(sinfo 2>&1)"

# Job state fields from scontrol (no accounting database here).
job_field() { scontrol show job "$1" 2> /dev/null | tr ' ' '\n' | sed -n "s/^$2=//p" | head -1; }
wait_drained() {  # until none of the given jobs is queued or running (at most 150 s)
  for _ in $(seq 750); do
    [ -z "$(squeue -h -j "$1" 2> /dev/null)" ] && return 0
    sleep 0.2
  done
  fail "jobs $1 still queued after 150 s: $(squeue 2>&1)"
}
submit() {  # quadwalk slurm ... --submit; sets aid and sid
  "$@" > "$work/submit.out" 2> "$work/submit.err" || fail "submit: $(cat "$work/submit.err")"
  aid=$(sed -n 's/^array job: //p' "$work/submit.out")
  sid=$(sed -n 's/^summary job: //p' "$work/submit.out")
  [ -n "$aid" ] && [ -n "$sid" ] || fail "no job ids: $(cat "$work/submit.out")"
}

# The reference: the same study run locally.
"$bin" run "$src/config/study.yaml" -o "$work/local" -q --no-figures ||
  fail "local run failed"

# 1. The whole study as 4 array tasks.
submit "$bin" slurm "$src/config/study.yaml" -o "$work/out" --tasks 4 --submit
wait_drained "$aid,$sid"
[ "$(job_field "$sid" JobState)" = COMPLETED ] ||
  fail "summary job $(job_field "$sid" JobState): $(cat "$work"/out/slurm/logs/summarize_*.log)"
for k in 1 2 3 4; do
  [ "$(job_field "${aid}_$k" JobState)" = COMPLETED ] || fail "array task $k not COMPLETED"
done
[ "$(ls "$work"/out/slurm/logs/run_"${aid}"_*.log | wc -l)" = 4 ] || fail "not 4 task logs"
grep -q "quadwalk: 35 trials (0 failed) summarised" "$work"/out/slurm/logs/summarize_"$sid".log ||
  fail "summary log: $(cat "$work"/out/slurm/logs/summarize_"$sid".log)"
for f in trials.csv table1.csv; do
  cmp "$work/local/summary/$f" "$work/out/summary/$f" || fail "$f differs from the local run's"
done
[ ! -e "$work/out/quadwalk.lock" ] || fail "the summary job left its lock"
echo "part 1: 4 array tasks and the summary job match the local run"

# 2. Task 2 held mid-shard, then cancelled. Trial i (study order: dogs as the study lists them,
# each dog's trial folders sorted) belongs to shard (i mod 4) + 1; the study lists dog1..dog5.
grep -q '^dogs: \[dogs/dog1.yaml, dogs/dog2.yaml, dogs/dog3.yaml, dogs/dog4.yaml, dogs/dog5.yaml\]' \
  "$src/config/study.yaml" || fail "the bundled study no longer lists dog1..dog5 in order"
mapfile -t all < <(cd "$src/sample_trials" && ls -d dog*/trial_* | sort)
[ ${#all[@]} = 35 ] || fail "expected the bundled study's 35 trials, found ${#all[@]}"
shard2=()
for i in "${!all[@]}"; do [ $((i % 4)) = 1 ] && shard2+=("${all[$i]}"); done
expected_missing=("${shard2[@]:2}")  # the first two are renamed before the hold

out2=$work/out2
submit env LD_PRELOAD="$hold" QUADWALK_HOLD_TASK=2 QUADWALK_HOLD_AFTER=2 \
  QUADWALK_HOLD_MARK="$work/held" "$bin" slurm "$src/config/study.yaml" -o "$out2" --tasks 4 \
  --submit
for _ in $(seq 750); do
  [ -e "$work/held" ] && break
  sleep 0.2
done
[ -e "$work/held" ] || fail "array task 2 never reached its hold"
[ "$(job_field "${aid}_2" JobState)" = RUNNING ] || fail "task 2 not RUNNING at its hold"
for t in "${shard2[@]:0:2}"; do
  [ -f "$out2/$t.h5" ] || fail "task 2 held without its first trial files ($t.h5)"
done
ls "$out2/${shard2[2]%/*}/" | grep -q "^${shard2[2]#*/}\.h5\.tmp-" ||
  fail "no temporary of ${shard2[2]} at the hold: $(cat "$work/held")"
scancel "${aid}_2" || fail "scancel"
wait_drained "$aid,$sid"
[ "$(job_field "${aid}_2" JobState)" = CANCELLED ] ||
  fail "task 2 is $(job_field "${aid}_2" JobState), not CANCELLED"
log2=$out2/slurm/logs/summarize_$sid.log
[ "$(job_field "$sid" JobState)" = FAILED ] && [ "$(job_field "$sid" ExitCode)" = 1:0 ] ||
  fail "summary job $(job_field "$sid" JobState) $(job_field "$sid" ExitCode): $(cat "$log2")"
reported=$(sed -n 's/^quadwalk: no result: //p' "$log2")
[ "$reported" = "$(printf '%s\n' "${expected_missing[@]}")" ] ||
  fail "trials reported without result: [$reported], expected [${expected_missing[*]}]"
grep -q "quadwalk: ${#expected_missing[@]} of 35 trials of .* have no result" "$log2" ||
  fail "summary count: $(cat "$log2")"
grep -q "sbatch --dependency=afterany:" "$log2" || fail "no resubmission advice: $(cat "$log2")"
echo "part 2: task 2 cancelled mid-shard; the summary job listed its ${#expected_missing[@]} trials"

# The files that exist now must not be rewritten by the resubmission.
(cd "$out2" && find . -name '*.h5' -path './dog*' -printf '%p %i %T@\n' | sort) > "$work/before"
submit "$bin" slurm "$src/config/study.yaml" -o "$out2" --tasks 4 --submit
wait_drained "$aid,$sid"
[ "$(job_field "$sid" JobState)" = COMPLETED ] ||
  fail "resubmitted summary job $(job_field "$sid" JobState): $(cat "$out2"/slurm/logs/summarize_"$sid".log)"
(cd "$out2" && find . -name '*.h5' -path './dog*' -printf '%p %i %T@\n' | sort) > "$work/after"
[ -z "$(comm -23 "$work/before" "$work/after")" ] ||
  fail "trial files rewritten by the resubmission: $(comm -23 "$work/before" "$work/after")"
[ "$(wc -l < "$work/after")" = 35 ] || fail "not 35 trial files after the resubmission"
computed=$(cat "$out2"/slurm/logs/run_"${aid}"_*.log | grep -c ' ok$')
uptodate=$(cat "$out2"/slurm/logs/run_"${aid}"_*.log | grep -c ' ok (up to date)$')
[ "$computed" = ${#expected_missing[@]} ] && [ "$uptodate" = $((35 - ${#expected_missing[@]})) ] ||
  fail "resubmission computed $computed and found $uptodate up to date"
[ -z "$(find "$out2" -name '*.h5.tmp-*')" ] || fail "temporaries left: $(find "$out2" -name '*.h5.tmp-*')"
for f in trials.csv table1.csv; do
  cmp "$work/local/summary/$f" "$out2/summary/$f" || fail "$f after the resubmission differs"
done
echo "part 2: the resubmission computed only the ${#expected_missing[@]} missing trials"
echo "slurm_array: all checks passed"
