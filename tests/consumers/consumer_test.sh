#!/usr/bin/env bash
# fxr as another project takes it: KIND is find_package (against a prefix this build installs: the
# CMake package, and fxr.pc through pkg-config), deb (the same against this build's Debian package,
# cpack -G DEB, unpacked: its files and its Depends checked), add_subdirectory or fetch_content (the
# source tree inside the consumer's build). The consumer builds examples/smallest; its frame must be
# fxr render's (FXR: that build's CLI). add_subdirectory also runs config_check (a Gouraud-only core).
# Usage: consumer_test.sh KIND SOURCE_DIR BUILD_DIR WORK_DIR FXR [CMAKE_ARG...]
#   (CMAKE: the cmake to use; CXX_FLAGS: flags for find_package's consumer, the installed library's)
set -uo pipefail
kind=$1
source_dir=$(realpath "$2")
build_dir=$3
work=$4
fxr=$5
shift 5
cmake=${CMAKE:-cmake}
fail() { echo "FAIL: $kind: $*"; exit 1; }
rm -rf "$work"
mkdir -p "$work"
expected=$work/expected.ppm
"$fxr" render "$source_dir/tests/data/models/real/teapot.obj" -o "$expected" >/dev/null ||
    fail "fxr render failed"
args=(-G Ninja -DFXR_SOURCE="$source_dir" -DFXR_EXAMPLES="$source_dir/examples" "$@")
stage=$work/stage
if [ "$kind" = deb ]; then
    cpack=${CPACK:-cpack}
    (cd "$work" && "$cpack" -G DEB --config "$build_dir/CPackConfig.cmake") >"$work/cpack.log" 2>&1 ||
        { tail -n 30 "$work/cpack.log"; fail "cpack -G DEB failed"; }
    deb=$(find "$work" -maxdepth 1 -name 'fxr_*.deb' | head -n 1)
    [ -n "$deb" ] || fail "no fxr_*.deb written"
    depends=$(dpkg-deb -f "$deb" Depends) || fail "dpkg-deb cannot read $deb"
    for package in libpng16-16 libgif7 libgpiod2; do
        case $depends in *"$package"*) ;; *) fail "the package does not depend on $package (Depends: $depends)" ;; esac
    done
    dpkg-deb -x "$deb" "$work/root" || fail "dpkg-deb -x failed"
    stage=$work/root/usr
    echo "$kind: $(basename "$deb"), Depends: $depends"
fi
if [ "$kind" = find_package ] || [ "$kind" = deb ]; then
    if [ "$kind" = find_package ]; then
        "$cmake" --install "$build_dir" --prefix "$stage" >"$work/install.log" 2>&1 ||
            { cat "$work/install.log"; fail "cmake --install failed"; }
    fi
    [ -d "$stage/include/fxr_panel" ] || fail "the install has no include/fxr_panel (the panel drivers' headers)"
    for f in include/fxr/fxr.hpp include/fxr/detail/frame.hpp lib/libfxr.a lib/cmake/fxr/fxrConfig.cmake \
             lib/cmake/fxr/fxrConfigVersion.cmake lib/pkgconfig/fxr.pc bin/fxr bin/fxr-panel lib/libfxr_panel.a; do
        [ -f "$stage/$f" ] || fail "the install has no $f"
    done
    # The installed programs run: a firmware project bakes its body with the installed fxr.
    "$stage/bin/fxr" bake "$source_dir/tests/data/models/fer/tetrahedron.obj" -o "$work/tet.h" >/dev/null ||
        fail "the installed fxr bake failed"
    "$stage/bin/fxr-panel" --help >/dev/null || fail "the installed fxr-panel does not run"
    # Only the interface is installed: no stage's own header.
    [ ! -e "$stage/include/fxr/mesh" ] && ! find "$stage/include" -name 'obj_parse.hpp' | grep -q . ||
        fail "the install holds the core's internal headers"
    args+=(-DCMAKE_PREFIX_PATH="$stage" -DCMAKE_CXX_FLAGS="${CXX_FLAGS:-}")
fi
consumer=$kind
[ "$kind" = deb ] && consumer=find_package  # the same consumer, against the package's files
"$cmake" -S "$source_dir/tests/consumers/$consumer" -B "$work/build" "${args[@]}" >"$work/configure.log" 2>&1 ||
    { tail -n 30 "$work/configure.log"; fail "configure failed"; }
"$cmake" --build "$work/build" -j2 >"$work/build.log" 2>&1 ||
    { grep -E 'error|FAILED' -A5 "$work/build.log" | head -n 40; fail "build failed"; }
"$work/build/smallest" >"$work/smallest.ppm" || fail "smallest exited $?"
cmp -s "$work/smallest.ppm" "$expected" || fail "smallest's frame is not fxr render's"
echo "$kind: the smallest example's frame is fxr render's"
if [ "$kind" = find_package ] || [ "$kind" = deb ]; then
    # The same program through pkg-config alone.
    command -v pkg-config >/dev/null || fail "pkg-config not found"
    flags=$(PKG_CONFIG_PATH="$stage/lib/pkgconfig" pkg-config --cflags --libs fxr) || fail "pkg-config --cflags --libs fxr failed"
    # shellcheck disable=SC2086
    c++ ${CXX_FLAGS:-} -I"$source_dir/examples/smallest" "$source_dir/examples/smallest/main.cpp" $flags -o "$work/smallest_pc" \
        2>"$work/pc.log" || { cat "$work/pc.log"; fail "compiling with pkg-config's flags failed"; }
    "$work/smallest_pc" >"$work/smallest_pc.ppm" && cmp -s "$work/smallest_pc.ppm" "$expected" ||
        fail "the pkg-config build's frame is not fxr render's"
    echo "$kind: pkg-config's build too"
fi
if [ "$kind" = add_subdirectory ]; then
    "$work/build/config_check" || fail "config_check failed"
fi
