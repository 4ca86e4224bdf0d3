#!/usr/bin/env bash
# Line coverage of the core (src/ and include/fxr/) that each fuzz target's corpus reaches: the
# targets built by clang-14 with source-based coverage (-fprofile-instr-generate -fcoverage-mapping,
# no sanitizers), each corpus replayed (libFuzzer -runs=0), and llvm-cov-14 reporting the core's
# lines over all eight binaries (so every target has the same denominator: the core's code that the
# fuzz targets link, the gray8 target and the measurement targets left out as in the fuzz build),
# and likewise the lines of host/ and firmware/ (the programs' parts the targets link). The README's
# coverage table comes from this script (llvm-14: apt install llvm-14; not needed by
# the suite).
#   coverage.sh SOURCE_DIR WORK_DIR [CORPORA [TARGET...]]
# CORPORA: a directory holding long-corpus-TARGET directories (long_run.sh's); a target without one
# replays its seed corpus. TARGETs: replay only these (the others' profiles from an earlier call
# stay). Prints one line per target replayed and one for all eight together.
set -euo pipefail
source_dir=$(cd "$1" && pwd)
work=$2
corpora=${3:-}
shift $(($# < 3 ? $# : 3))
for tool in clang++-14 llvm-profdata-14 llvm-cov-14; do
    command -v "$tool" >/dev/null || { echo "FAIL: $tool not found (apt install clang-14 llvm-14)" >&2; exit 1; }
done
targets=(obj_parse mtl_parse pipeline scene_file panel_config decimal changed_spans panel_emulator)
build=$work/build-coverage
flags="-fprofile-instr-generate -fcoverage-mapping"
CC=clang-14 CXX=clang++-14 cmake -S "$source_dir" -B "$build" -G Ninja -DFXR_FUZZ=ON -DFXR_SANITIZE=OFF \
    -DFXR_WERROR=ON -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1" \
    -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_EXE_LINKER_FLAGS="$flags" -DFXR_TARGET_GRAY8=OFF \
    -DCMAKE_AR="$(command -v ar)" -DCMAKE_RANLIB="$(command -v ranlib)" >"$work/coverage.configure.log" 2>&1 ||
    { tail -n 30 "$work/coverage.configure.log" >&2; exit 1; }
cmake --build "$build" -j2 --target "${targets[@]/#/fuzz_}" >"$work/coverage.build.log" 2>&1 ||
    { grep -E 'error|FAILED' -A5 "$work/coverage.build.log" | head -n 40 >&2; exit 1; }
objects=("$build/tests/fuzz/fuzz_${targets[0]}")
for t in "${targets[@]:1}"; do objects+=(-object "$build/tests/fuzz/fuzz_$t"); done
core=("$source_dir/src" "$source_dir/include/fxr")
programs=("$source_dir/host" "$source_dir/firmware")  # the parts of fxr and fxr-panel the targets link
# The TOTAL line's lines column for profile $1 over the files under $2...: "covered/total (percent)".
lines_of() {
    local profile=$1
    shift
    llvm-cov-14 report "${objects[@]}" -instr-profile="$profile" "$@" 2>/dev/null | awk '/^TOTAL/ {
        total = $8; missed = $9; printf "%d/%d lines (%.1f %%)", total - missed, total, 100 * (total - missed) / total }'
}
mkdir -p "$work/profiles"
for t in "${@:-${targets[@]}}"; do
    corpus=$source_dir/tests/fuzz/corpus/${t%_parse}
    [ -n "$corpora" ] && [ -d "$corpora/long-corpus-$t" ] && corpus=$corpora/long-corpus-$t
    rm -f "$work/profiles/$t".*.profraw
    (cd "$work" && LLVM_PROFILE_FILE="$work/profiles/$t.%p.profraw" "$build/tests/fuzz/fuzz_$t" -runs=0 "$corpus" \
        >"$work/coverage_$t.log" 2>&1)
    llvm-profdata-14 merge -sparse "$work/profiles/$t".*.profraw -o "$work/profiles/$t.profdata"
    edges=$(grep -oE 'INITED cov: [0-9]+' "$work/coverage_$t.log" | tail -n 1 | grep -oE '[0-9]+$' || echo '?')
    echo "$t: $(ls "$corpus" | wc -l) inputs ($corpus): core $(lines_of "$work/profiles/$t.profdata" "${core[@]}"), programs $(lines_of "$work/profiles/$t.profdata" "${programs[@]}"), replay cov: $edges"
done
profiles=()
for t in "${targets[@]}"; do profiles+=("$work/profiles/$t.profdata"); done
llvm-profdata-14 merge -sparse "${profiles[@]}" -o "$work/profiles/all.profdata"
echo "all targets: core $(lines_of "$work/profiles/all.profdata" "${core[@]}"), programs $(lines_of "$work/profiles/all.profdata" "${programs[@]}")"
