#!/usr/bin/env bash
# A model larger than the memory: the loader says what it needed and exits 1, never aborts
# (std::bad_alloc through terminate, exit 134, as it once did for a 2.1 M-triangle scan).
# Builds tests/oom (the loader without sanitizers) and runs its probe on a generated model of
# 100,000 vertices and 300,000 triangles (7 MB of text, 63 MB of arena) under three limits.
# Usage: oom_test.sh SOURCE_DIR WORK_DIR   (CMAKE: the cmake to use)
set -uo pipefail
source_dir=$(realpath "$1")
work=$2
cmake=${CMAKE:-cmake}
fail() { echo "FAIL: $*"; exit 1; }
rm -rf "$work"
mkdir -p "$work"
"$cmake" -S "$source_dir/tests/oom" -B "$work/build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_FLAGS_RELEASE="-Og -DNDEBUG" -DFXR_SOURCE="$source_dir" \
    >"$work/configure.log" 2>&1 || { tail -n 30 "$work/configure.log"; fail "configure failed"; }
"$cmake" --build "$work/build" -j2 >"$work/build.log" 2>&1 ||
    { grep -E 'error|FAILED' -A5 "$work/build.log" | head -n 40; fail "build failed"; }
awk 'BEGIN {
    for (i = 0; i < 100000; ++i) printf "v %d.%03d %d.%03d %d.%03d\n", i % 97, i % 1000, i % 89, (i * 7) % 1000, i % 83, (i * 13) % 1000
    for (i = 0; i < 300000; ++i) printf "f %d %d %d\n", i % 100000 + 1, (i * 7 + 1) % 100000 + 1, (i * 13 + 2) % 100000 + 1
}' >"$work/big.obj"
probe() {  # probe EXTRA_MB EXPECTED_STATUS PATTERN
    "$work/build/oom_probe" "$work/big.obj" "$1" >"$work/out" 2>&1
    local status=$?
    [ "$status" -eq "$2" ] || fail "with $1 MB: exit $status, not $2: $(head -c 300 "$work/out")"
    grep -Eq "$3" "$work/out" || fail "with $1 MB: '$(head -c 300 "$work/out")' does not match '$3'"
    echo "ok: $1 MB: $(cat "$work/out")"
}
probe 2 1 "big.obj: out of memory: reading it needs [0-9.]+ MB$"
probe 30 1 "big.obj: out of memory: preparing 100000 vertices and 300000 triangles needs [0-9.]+ MB$"
probe 1000 0 "^loaded 100000 vertices$"
