#!/usr/bin/env bash
# Builds the libFuzzer targets with clang (ASan + UBSan) and runs each for a bounded time on a copy
# of its seed corpus; any crash, leak or sanitizer report fails. Usage: run.sh SOURCE_DIR WORK_DIR SECONDS
set -euo pipefail
source_dir=$1
work=$2
seconds=$3
clang=$(command -v clang++-14 || command -v clang++ || true)
if [ -z "$clang" ]; then
    echo "FAIL: clang++ not found: install clang-14 libclang-rt-14-dev" >&2
    exit 1
fi
CC=${clang/clang++/clang} CXX=$clang cmake -S "$source_dir" -B "$work/build" -G Ninja -DFXR_FUZZ=ON -DFXR_SANITIZE=ON \
    -DFXR_WERROR=ON -DFXR_RECORD_LINK_INPUTS=ON -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
cmake --build "$work/build" >/dev/null
for target in obj_parse pipeline; do
    corpus_name=${target%_parse}
    rm -rf "$work/corpus-$target"
    cp -r "$source_dir/tests/fuzz/corpus/$corpus_name" "$work/corpus-$target"
    echo "== fuzz_$target for $seconds s"
    # A finding (crash-*, leak-*, timeout-*, oom-*) lands in the work dir and makes libFuzzer exit
    # non-zero; its report is printed.
    status=0
    (cd "$work" && "$work/build/tests/fuzz/fuzz_$target" -max_total_time="$seconds" -print_final_stats=1 \
        "$work/corpus-$target" >"$work/fuzz_$target.log" 2>&1) || status=$?
    grep -E "^stat::number_of_executed_units|^Done" "$work/fuzz_$target.log" || true
    if [ "$status" -ne 0 ]; then
        tail -n 40 "$work/fuzz_$target.log" >&2
        echo "FAIL: fuzz_$target exited $status; the input is in $work" >&2
        exit 1
    fi
done
echo "fuzzing OK"
