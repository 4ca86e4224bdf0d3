#!/bin/bash
# cxx20_guard_test.sh CXX INCLUDE_DIR: every public header, compiled as C++17, stops first with
# config.hpp's "fxr needs C++20" (not an error deep inside a header); as C++20 it compiles.
set -uo pipefail
cxx=$1 include=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failed=0
for header in "$include"/fxr/*.hpp; do
    name=fxr/$(basename "$header")
    echo "#include <$name>" >"$work/use.cpp"
    if "$cxx" -std=c++17 -fsyntax-only -I"$include" "$work/use.cpp" >"$work/out" 2>&1; then
        echo "FAIL: $name compiles as C++17"; failed=1; continue
    fi
    first=$(grep -m1 'error' "$work/out")
    case $first in
        *"fxr needs C++20"*) ;;
        *) echo "FAIL: $name as C++17: the first error is not the guard's: $first"; failed=1 ;;
    esac
    "$cxx" -std=c++20 -fsyntax-only -I"$include" "$work/use.cpp" >"$work/out" 2>&1 ||
        { echo "FAIL: $name does not compile alone as C++20:"; head -n 5 "$work/out"; failed=1; }
done
[ "$failed" -eq 0 ] && echo "every public header: C++17 stops at the guard, C++20 compiles"
exit "$failed"
