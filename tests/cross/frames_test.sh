#!/usr/bin/env bash
# fxr_frames on the host: every golden case's hash is the reviewed one in tests/golden/NAME.txt, and
# every frame's bands are the whole frame's. (tests/cross compares the Arm builds' lines with these.)
# Usage: frames_test.sh FXR_FRAMES SOURCE_DIR
set -uo pipefail
frames=$1
source_dir=$2
out=$(mktemp)
trap 'rm -f "$out"' EXIT
"$frames" "$source_dir/tests/data/models" "$source_dir/tests/golden/cases.txt" 200 >"$out" ||
    { grep -v fnv1a64 "$out"; echo "FAIL: fxr_frames exited $?"; exit 1; }
failures=0
while read -r name hash_kind hash _; do
    [ "$name" = random ] && continue
    expected=$(cat "$source_dir/tests/golden/$name.txt")
    [ "$hash_kind $hash" = "$expected" ] || { echo "FAIL: $name: $hash_kind $hash, the golden is $expected"; failures=$((failures + 1)); }
done <"$out"
cases=$(grep -vc '^random ' "$out")
randoms=$(grep -c '^random ' "$out")
[ "$failures" -eq 0 ] || exit 1
[ "$cases" -ge 30 ] && [ "$randoms" -eq 200 ] || { echo "FAIL: $cases cases and $randoms random frames"; exit 1; }
echo "frames OK: $cases golden cases as reviewed, $randoms random scenes, every one also in bands"
