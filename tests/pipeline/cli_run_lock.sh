#!/usr/bin/env bash
# Two whole runs on one OUT do not interleave: `quadwalk run` (and `summarize`) refuse with exit
# status 3 and a message naming the lock's holder while it lives, wait for it with --wait, take
# over the lock of a dead process, and a run with --shard takes no lock. The holder here is
# this script's own shell (a live process of this host), written in the lock file's format.
set -u
bin=$1; src=$2
out=$(mktemp -d "${TMPDIR:-/tmp}/quadwalk_cli_run_lock_XXXXXX") || exit 1
trap '[ "${QUADWALK_KEEP_TEST_DIRS:-}" = 1 ] || rm -rf "$out"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
dog=$src/config/dogs/dog3.yaml
host=$(hostname)
ticks() { sed 's/.*) //' "/proc/$1/stat" | cut -d' ' -f20; }  # field 22 of /proc/PID/stat
write_lock() {  # pid, start ticks, host
  printf 'quadwalk lock\nhost: %s\npid: %s\nstart_ticks: %s\nstarted_utc: 2026-01-02T03:04:05Z\ncommand: the test holder\n' \
    "$3" "$1" "$2" > "$out/o/quadwalk.lock"
}
mkdir -p "$out/o"
write_lock $$ "$(ticks $$)" "$host"

"$bin" run "$dog" -o "$out/o" -q > /dev/null 2> "$out/e.txt"
[ $? = 3 ] || fail "run on a held OUT did not exit 3: $(cat "$out/e.txt")"
grep -qF "is held by pid $$ on host $host, since 2026-01-02T03:04:05Z: the test holder" "$out/e.txt" ||
  fail "message: $(cat "$out/e.txt")"
[ -z "$(ls "$out/o")" ] || [ "$(ls "$out/o")" = quadwalk.lock ] || fail "a refused run wrote $(ls "$out/o")"
"$bin" summarize "$out/o" > /dev/null 2> "$out/e.txt"
[ $? = 3 ] || fail "summarize on a held OUT did not exit 3: $(cat "$out/e.txt")"

# A shard takes no lock: shards of one study run side by side.
"$bin" run "$dog" -o "$out/o" -q --shard 1/7 || fail "a shard refused"
[ -f "$out/o/dog3/trial_01.h5" ] || fail "the shard wrote no trial file"

# --wait: waits while the holder lives, runs when it is gone.
"$bin" run "$dog" -o "$out/o" --wait -q --no-figures > /dev/null 2> "$out/w.txt" &
waiter=$!
for _ in $(seq 300); do grep -q "waiting for" "$out/w.txt" && break; sleep 0.1; done
grep -qF "quadwalk: waiting for $out/o/quadwalk.lock, held by pid $$ on host $host" "$out/w.txt" ||
  fail "waiter: $(cat "$out/w.txt")"
kill -0 "$waiter" 2> /dev/null || fail "the waiter did not wait"
[ ! -e "$out/o/summary" ] || fail "summaries written while the lock was held"
rm "$out/o/quadwalk.lock"
wait "$waiter" || fail "the waiter exited $?: $(cat "$out/w.txt")"
[ -f "$out/o/summary/trials.csv" ] || fail "no summaries after the wait"
[ ! -e "$out/o/quadwalk.lock" ] || fail "the run left its lock"

# The lock of a dead process of this host is taken over, and said so.
sh -c 'exit 0' & dead=$!; wait $dead
write_lock "$dead" 123 "$host"
# A process killed between writing its lock's temporary and linking it leaves the temporary in
# OUT: the next run on the OUT removes it; a live process's stays.
echo x > "$out/o/quadwalk.lock.tmp-$host-$dead"
echo x > "$out/o/quadwalk.lock.tmp-$host-$$"
# Likewise the study record's temporary in OUT/.quadwalk (a run killed while writing it).
echo x > "$out/o/.quadwalk/study.json.tmp-$host-$dead-0123456789abcdef"
echo x > "$out/o/.quadwalk/study.json.tmp-$host-$$-0123456789abcdef"
"$bin" run "$dog" -o "$out/o" --no-figures > /dev/null 2> "$out/t.txt" || fail "takeover: $(cat "$out/t.txt")"
grep -qF "quadwalk: took over $out/o/quadwalk.lock from pid $dead on host $host" "$out/t.txt" ||
  fail "takeover message: $(cat "$out/t.txt")"
[ ! -e "$out/o/quadwalk.lock" ] || fail "the run left its lock"
[ ! -e "$out/o/quadwalk.lock.tmp-$host-$dead" ] || fail "a dead process's lock temporary was left"
[ -e "$out/o/quadwalk.lock.tmp-$host-$$" ] || fail "a live process's lock temporary was removed"
rm "$out/o/quadwalk.lock.tmp-$host-$$"
[ ! -e "$out/o/.quadwalk/study.json.tmp-$host-$dead-0123456789abcdef" ] ||
  fail "a dead process's study-record temporary was left"
[ -e "$out/o/.quadwalk/study.json.tmp-$host-$$-0123456789abcdef" ] ||
  fail "a live process's study-record temporary was removed"
rm "$out/o/.quadwalk/study.json.tmp-$host-$$-0123456789abcdef"

# Another host's lock is never taken over; the message says what to do.
write_lock 1 5 "elsewhere-$host"
"$bin" run "$dog" -o "$out/o" -q > /dev/null 2> "$out/e.txt"
[ $? = 3 ] && grep -qF "cannot tell whether the process still runs: if it is gone, remove $out/o/quadwalk.lock" "$out/e.txt" ||
  fail "other host: $(cat "$out/e.txt")"
echo "cli_run_lock: all checks passed"
