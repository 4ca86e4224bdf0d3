#!/usr/bin/env bash
# The documented cross build for a board (docs/boards.md), as written there: its configure line (the
# first command of the fenced block under "## Cross builds") run from the source directory with its build directory
# moved into WORK_DIR. It must configure, with giflib and libpng for the board found (the programs'
# optional parts: tests/cross/CMakeLists.txt's other tests build the board's programs themselves).
# Usage: readme_cross_test.sh SOURCE_DIR WORK_DIR   (CMAKE: the cmake to use)
set -uo pipefail
source_dir=$(realpath "$1")
work=$2
cmake=${CMAKE:-cmake}
fail() { echo "FAIL: $*"; exit 1; }
line=$(awk '/^## Cross builds/ {section = 1; next} /^## / {section = 0}
            section && /^```/ {fence = !fence; next} section && fence && /^cmake -S/ {print; exit}' "$source_dir/docs/boards.md")
[ -n "$line" ] || fail "no 'cmake -S' line in docs/boards.md's Cross builds block"
case $line in *"-B build/arm64 "*) ;; *) fail "docs/boards.md's line names no build/arm64: $line" ;; esac
rm -rf "$work" && mkdir -p "$work"
command=${line/-B build\/arm64 /-B $work/build }
command=${command/#cmake /$cmake }
echo "running: $command"
(cd "$source_dir" && eval "$command") >"$work/configure.log" 2>&1 || { tail -n 30 "$work/configure.log"; fail "docs/boards.md's configure line failed"; }
grep -q "^GIF_LIBRARY:FILEPATH=/usr/lib/aarch64-linux-gnu/libgif" "$work/build/CMakeCache.txt" ||
    fail "giflib for arm64 not found (libgif-dev:arm64; scripts/install-deps.sh)"
grep -q "^PNG_LIBRARY_RELEASE:FILEPATH=/usr/lib/aarch64-linux-gnu/libpng" "$work/build/CMakeCache.txt" ||
    fail "libpng for arm64 not found (libpng-dev:arm64)"
echo "ok: docs/boards.md's cross configure line works, giflib and libpng for arm64 found"
