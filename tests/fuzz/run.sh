#!/usr/bin/env bash
# The libFuzzer targets, built once with clang (ASan + UBSan, a CTest fixture), then each run for a
# bounded time on a copy of its seed corpus in a test of its own; any crash, leak or sanitizer
# report fails.
#   run.sh build SOURCE_DIR WORK_DIR
#   run.sh run SOURCE_DIR WORK_DIR TARGET SECONDS
# TARGET: obj_parse, mtl_parse, pipeline, scene_file, panel_config, decimal, changed_spans or
# panel_emulator (tests/fuzz/README.md); its corpus is corpus/TARGET (obj for obj_parse, mtl for
# mtl_parse); obj_parse and pipeline use the dictionary obj.dict, mtl_parse mtl.dict, scene_file
# scene.dict.
set -euo pipefail
mode=$1
source_dir=$2
work=$3
cmake=${CMAKE:-cmake}
if [ "$mode" = build ]; then
    command -v clang++-14 >/dev/null || { echo "FAIL: clang++-14 not found: install clang-14 libclang-rt-14-dev" >&2; exit 1; }
    # The preset `fuzz` (CMakePresets.json: clang-14, binutils' ar and ranlib, ASan + UBSan, -O0).
    "$cmake" -S "$source_dir" --preset fuzz -B "$work/build" -DFXR_RECORD_LINK_INPUTS=ON >"$work.configure.log" 2>&1 ||
        { tail -n 30 "$work.configure.log" >&2; exit 1; }
    "$cmake" --build "$work/build" -j2 --target fuzz_obj_parse fuzz_mtl_parse fuzz_pipeline fuzz_scene_file \
        fuzz_panel_config fuzz_decimal fuzz_changed_spans fuzz_panel_emulator >"$work.build.log" 2>&1 || { grep -E 'error|FAILED' -A5 "$work.build.log" | head -n 40 >&2; exit 1; }
    echo "fuzz targets built in $work/build"
    exit 0
fi
target=$4
seconds=$5
# shellcheck source=target_inputs.sh
source "$source_dir/tests/fuzz/target_inputs.sh"
fuzz_inputs "$source_dir" "$target"  # seed_corpus, dictionary
rm -rf "$work/corpus-$target"
cp -r "$seed_corpus" "$work/corpus-$target"
echo "== fuzz_$target for $seconds s"
# A finding (crash-*, leak-*, timeout-*, oom-*) lands in the work dir and makes libFuzzer exit
# non-zero; its report is printed.
status=0
(cd "$work" && "$work/build/tests/fuzz/fuzz_$target" -max_total_time="$seconds" -print_final_stats=1 "${dictionary[@]}" \
    "$work/corpus-$target" >"$work/fuzz_$target.log" 2>&1) || status=$?
grep -E "^stat::number_of_executed_units|^Done" "$work/fuzz_$target.log" || true
if [ "$status" -ne 0 ]; then
    tail -n 40 "$work/fuzz_$target.log" >&2
    echo "FAIL: fuzz_$target exited $status; the input is in $work" >&2
    exit 1
fi
echo "fuzz_$target OK"
