#!/usr/bin/env bash
# cmake/QuadwalkBuildCommit.cmake, which every build runs: the commit in build_commit.cpp is
# the source tree's at build time (not at configure time), "-dirty" with a changed tracked file,
# "unknown" outside a checkout, and the file is left untouched (no recompile) when nothing
# changed. Expected values come from git itself.
set -u
cmake_bin=$1; script=$2
out=$(mktemp -d "${TMPDIR:-/tmp}/quadwalk_build_commit_XXXXXX") || exit 1
trap '[ "${QUADWALK_KEEP_TEST_DIRS:-}" = 1 ] || rm -rf "$out"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
command -v git > /dev/null || fail "git is needed"

repo=$out/repo; gen=$out/build_commit.cpp
mkdir -p "$repo"
git -C "$repo" init -q
git -C "$repo" config user.email t@example.org
git -C "$repo" config user.name t
echo one > "$repo/a.txt"
git -C "$repo" add a.txt && git -C "$repo" commit -q -m one
run() { "$cmake_bin" "-DROOT=$repo" "-DOUT=$gen" -P "$script" || fail "the script failed"; }
committed() { grep -q "kBuildCommit = \"$1\";" "$gen" || fail "expected $1, got: $(grep kBuildCommit "$gen")"; }

run
first=$(git -C "$repo" rev-parse HEAD)
committed "$first"

# Nothing changed: the file keeps its time stamp, so nothing that includes it is rebuilt.
touch -d '2000-01-01' "$gen"
run
[ "$(stat -c %Y "$gen")" = "$(date -d '2000-01-01' +%s)" ] || fail "unchanged tree rewrote the file"

echo two > "$repo/a.txt"
run
committed "$first-dirty"
# -DPRINT=ON (the build backend's sdist): the same commit, printed alone.
printed=$("$cmake_bin" "-DROOT=$repo" -DPRINT=ON -P "$script") || fail "PRINT failed"
[ "$printed" = "$first-dirty" ] || fail "PRINT gave '$printed', expected $first-dirty"

# Untracked files do not make a tree dirty (a build folder inside the checkout is one).
git -C "$repo" checkout -q a.txt
echo x > "$repo/untracked.txt"
run
committed "$first"

echo three > "$repo/a.txt"
git -C "$repo" commit -q -am three
second=$(git -C "$repo" rev-parse HEAD)
[ "$second" != "$first" ] || fail "git made no new commit"
run
committed "$second"

rm -rf "$repo/.git"
run
committed "unknown"

# An unpacked sdist: the commit it recorded (python/build_backend writes BUILD_COMMIT).
echo "$second" > "$repo/BUILD_COMMIT"
run
committed "$second"
echo "not a commit" > "$repo/BUILD_COMMIT"
run
committed "unknown"
echo "ok"
