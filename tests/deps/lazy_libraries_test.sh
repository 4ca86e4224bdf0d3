#!/usr/bin/env bash
# The libraries only some commands need are loaded when one does (host/platform/shared_library.hpp):
# fxr and fxr-panel name none of OSMesa, GLU, SDL2, Xlib (nor libGL, libOpenGL) among the libraries
# they need at start (readelf -d), the commands that draw no OpenGL and open no window load none of
# them while they run (the dynamic linker's own trace, LD_DEBUG=files), and fxr compare --reference
# opengl loads OSMesa and GLU where the build has the reference.
# Usage: lazy_libraries_test.sh FXR FXR_PANEL HAVE_OPENGL(0|1) DATA_DIR
set -u
fxr=$(realpath "$1") panel=$(realpath "$2") have_opengl=$3 data=$(realpath "$4")
# shellcheck source=../support/cli_checks.sh
source "$(dirname "$0")/../support/cli_checks.sh"  # check, not, finish
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work" || exit 1
optional='lib(OSMesa|GLU|GL|OpenGL|SDL2[^ ]*|X11)\.so'

for program in "$fxr" "$panel"; do
    name=$(basename "$program")
    readelf -d "$program" >needed 2>&1
    check "$name: readelf -d reads its NEEDED entries" grep -q '(NEEDED).*\[libstdc++\.so\.6\]' needed
    found=$(grep -oE "\[$optional[^]]*\]" needed | tr '\n' ' ')
    check "$name: needs none of OSMesa, GLU, SDL2, Xlib at start ($found)" not grep -qE "\(NEEDED\).*\[$optional" needed
done

# loads_none WHAT ARGS...: `fxr ARGS` (exit 0) opens none of them while it runs.
loads_none() {
    local what=$1
    shift
    LD_DEBUG=files "$fxr" "$@" >out 2>trace
    check "fxr $what: runs" test $? -eq 0
    check "fxr $what: loads none of them ($(grep -oE "file=$optional[^ ]*" trace | sort -u | tr '\n' ' '))" \
        not grep -qE "file=$optional" trace
}
loads_none render render --size 32x32 -o frame.ppm
loads_none info info "$data/models/fer/kocka.obj"
loads_none bake bake "$data/models/fer/tetrahedron.obj" -o tetrahedron.hpp
loads_none "compare (the float reference)" compare --size 32x32
LD_DEBUG=files "$panel" --emulate glass.ppm --frames 1 >out 2>trace
check "fxr-panel --emulate: runs" test $? -eq 0
check "fxr-panel --emulate: loads none of them" not grep -qE "file=$optional" trace

if [ "$have_opengl" = 1 ]; then
    LD_DEBUG=files "$fxr" compare --reference opengl --size 32x32 >out 2>trace
    check "fxr compare --reference opengl: runs" test $? -eq 0
    for library in 'libOSMesa\.so\.8' 'libGLU\.so\.1'; do
        check "fxr compare --reference opengl: loads ${library//\\/} when asked" \
            grep -qE "file=$library .*dynamically loaded by" trace
    done
fi
finish
