#!/bin/bash
# config_mismatch_test.sh CXX INCLUDE_DIR LIBRARY_CONFIG: a file compiled with other FXR_WITH_* or
# FXR_MAX_LIGHTS values than the library was built with (LIBRARY_CONFIG: the FXR_LIBRARY_CONFIG
# that fxr::core and fxr.pc pass) stops at config.hpp with a message in words, not at the link
# with fxr::cfg_... names; the library's own values compile.
set -uo pipefail
cxx=$1 include=$2 library=${3#FXR_LIBRARY_CONFIG=}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failed=0
echo '#include <fxr/fxr.hpp>' >"$work/use.cpp"
"$cxx" -std=c++20 -fsyntax-only -I"$include" -DFXR_LIBRARY_CONFIG="$library" "$work/use.cpp" >"$work/out" 2>&1 ||
    { echo "FAIL: the library's own configuration does not compile:"; head -n 5 "$work/out"; failed=1; }
for other in -DFXR_WITH_PHONG=0 -DFXR_MAX_LIGHTS=1 -DFXR_WITH_TEXTURES=0 "-DFXR_WITH_WIRE=0 -DFXR_WITH_RGB=0"; do
    # shellcheck disable=SC2086 # each case is one or more words
    if "$cxx" -std=c++20 -fsyntax-only -I"$include" -DFXR_LIBRARY_CONFIG="$library" $other "$work/use.cpp" >"$work/out" 2>&1; then
        echo "FAIL: $other against the library's $library compiles"; failed=1; continue
    fi
    first=$(grep -m1 'error' "$work/out")
    case $first in
        *"compiled with other FXR_WITH_* or FXR_MAX_LIGHTS values than the fxr library"*) echo "ok: $other stops in words" ;;
        *) echo "FAIL: $other: the first error is not config.hpp's: $first"; failed=1 ;;
    esac
done
# Without FXR_LIBRARY_CONFIG (a program built by hand without fxr.pc) nothing is checked.
"$cxx" -std=c++20 -fsyntax-only -I"$include" -DFXR_WITH_PHONG=0 "$work/use.cpp" >"$work/out" 2>&1 ||
    { echo "FAIL: a configuration of one's own without the library's does not compile"; failed=1; }
exit "$failed"
