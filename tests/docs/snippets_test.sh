#!/bin/bash
# snippets_test.sh SOURCE_DIR FXR LIBFXR CXX [FLAGS...]: every ```cpp block of the README and docs/
# compiles as it is written (a file of its own, against the headers in SOURCE_DIR/include, warnings
# as errors), and a block with main() links with this build's library (LIBFXR) and runs to exit 0.
# A block including "NAME.hpp" as `fxr bake NAME.obj -o NAME.hpp` writes it gets that header, baked
# by FXR from tests/data/models/fer/NAME.obj. Signatures and other non-C++ text take ```text.
set -uo pipefail
source_dir=$(realpath "$1") fxr=$(realpath "$2") library=$(realpath "$3") cxx=$4
shift 4
flags=("$@")
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failed=0 blocks=0
for doc in "$source_dir"/README.md "$source_dir"/docs/*.md; do
    # One file a block: DOC_LINE.cpp, LINE the line of its opening fence.
    awk -v dir="$work" -v name="$(basename "$doc" .md)" '
        /^```cpp[[:space:]]*$/ { file = dir "/" name "_" NR ".cpp"; next }
        /^```/ { file = ""; next }
        file != "" { print > file }' "$doc"
done
for snippet in "$work"/*.cpp; do
    [ -e "$snippet" ] || continue
    blocks=$((blocks + 1))
    label=$(basename "$snippet" .cpp | sed -E 's/_([0-9]+)$/.md line \1/')
    for header in $(sed -nE 's|^#include "([a-z_0-9]+)\.hpp" *// fxr bake \1\.obj -o \1\.hpp.*|\1|p' "$snippet"); do
        "$fxr" bake "$source_dir/tests/data/models/fer/$header.obj" -o "$work/$header.hpp" --name "$header" >/dev/null ||
            { echo "FAIL: $label: fxr bake $header.obj failed"; failed=1; continue 2; }
    done
    compile=("$cxx" -std=c++20 -Wall -Wextra -Wconversion -Werror "${flags[@]}" -I"$source_dir/include" -I"$work")
    if grep -q '^int main' "$snippet"; then
        if ! "${compile[@]}" "$snippet" "$library" -o "$work/program" 2>"$work/errors"; then
            echo "FAIL: $label does not build:"; head -n 20 "$work/errors"; failed=1; continue
        fi
        "$work/program" || { echo "FAIL: $label runs to exit $? (not 0)"; failed=1; }
    elif ! "${compile[@]}" -c "$snippet" -o "$work/snippet.o" 2>"$work/errors"; then
        echo "FAIL: $label does not compile:"; head -n 20 "$work/errors"; failed=1
    fi
done
[ "$blocks" -gt 0 ] || { echo "FAIL: no \`\`\`cpp block found"; exit 1; }
[ "$failed" -eq 0 ] && echo "$blocks C++ blocks of the README and docs/ compile (and those with main() run)"
exit "$failed"
