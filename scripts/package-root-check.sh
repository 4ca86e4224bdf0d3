#!/usr/bin/env bash
# fxr's Debian package as a user installs it: `apt-get install ./fxr_*.deb` in a fresh Debian 12
# root (mmdebstrap, the minbase variant, with the compiler and CMake a firmware project has), so
# that apt resolves the package's Depends from the archive and nothing of this machine is there.
# In the root: the installed `fxr` renders the built-in body (the same bytes as the build's own
# fxr), and the consumer project tests/consumers/find_package builds examples/smallest against
# /usr through find_package(fxr), and again through pkg-config; each frame must equal the build's
# `fxr render` of the same body. Needs root and network (deb.debian.org); takes a few minutes.
#
#   scripts/package-root-check.sh BUILD_DIR [WORK_DIR]   (BUILD_DIR: a release build, e.g. build/release;
#                                                         WORK_DIR default /var/tmp/fxr-package-root)
set -euo pipefail
repo=$(cd "$(dirname "$0")/.." && pwd)
build=$(realpath "${1:?usage: $0 BUILD_DIR [WORK_DIR]}")
work=${2:-/var/tmp/fxr-package-root}
root=$work/root
fail() { echo "package-root-check: $*" >&2; exit 1; }
[ "$(id -u)" -eq 0 ] || fail "run as root (chroot, mounts)"
command -v mmdebstrap >/dev/null || fail "mmdebstrap not found: bash scripts/install-deps.sh"
[ -x "$build/fxr" ] || fail "no $build/fxr: build it first (cmake --build --preset release)"

mounts=()
cleanup() {
    local i
    for ((i = ${#mounts[@]} - 1; i >= 0; --i)); do umount -l "${mounts[i]}" 2>/dev/null || true; done
}
trap cleanup EXIT

rm -rf "$work"
mkdir -p "$work"
echo "== the package (cpack -G DEB, $build)"
(cd "$work" && cpack -G DEB --config "$build/CPackConfig.cmake") >"$work/cpack.log" 2>&1 ||
    { tail -n 20 "$work/cpack.log" >&2; fail "cpack failed"; }
deb=$(find "$work" -maxdepth 1 -name 'fxr_*.deb' | head -n 1)
[ -n "$deb" ] || fail "cpack wrote no fxr_*.deb"
echo "   $(basename "$deb"): Depends: $(dpkg-deb -f "$deb" Depends)"

echo "== a fresh Debian 12 root (minbase, g++, cmake, ninja, pkg-config) in $root"
mmdebstrap --variant=minbase --include=g++,cmake,ninja-build,pkg-config bookworm "$root" \
    http://deb.debian.org/debian >"$work/mmdebstrap.log" 2>&1 ||
    { tail -n 20 "$work/mmdebstrap.log" >&2; fail "mmdebstrap failed"; }
cp /etc/resolv.conf "$root/etc/resolv.conf"
for m in proc sys dev dev/pts; do
    mount --bind "/$m" "$root/$m"
    mounts+=("$root/$m")
done
mkdir -p "$root/root/check"
cp "$deb" "$root/root/check/"
git -C "$repo" archive HEAD tests/consumers examples/smallest tests/data/models/real/teapot.obj | tar -x -C "$root/root/check"
"$build/fxr" render -o "$root/root/check/default.ppm" >/dev/null
"$build/fxr" render "$repo/tests/data/models/real/teapot.obj" -o "$root/root/check/teapot.ppm" >/dev/null

echo "== apt-get install ./$(basename "$deb") in the root, then the installed fxr and a consumer project"
in_root() {
    chroot "$root" /usr/bin/env -i HOME=/root PATH=/usr/sbin:/usr/bin:/sbin:/bin LANG=C.UTF-8 \
        DEBIAN_FRONTEND=noninteractive bash -euo pipefail -c "cd /root/check && $1"
}
in_root "apt-get update -q && apt-get install -y -q ./$(basename "$deb")" >"$work/install.log" 2>&1 ||
    { tail -n 20 "$work/install.log" >&2; fail "apt-get install ./$(basename "$deb") failed"; }
in_root "fxr render -o installed.ppm >/dev/null && cmp installed.ppm default.ppm" ||
    fail "the installed fxr does not render the built-in body as the build's fxr does"
in_root "fxr-panel --help >/dev/null" || fail "the installed fxr-panel does not run"
in_root "cmake -S tests/consumers/find_package -B build -G Ninja -DFXR_EXAMPLES=/root/check/examples >configure.log &&
         cmake --build build >build.log && build/smallest >smallest.ppm && cmp smallest.ppm teapot.ppm" ||
    { tail -n 20 "$root/root/check/"{configure,build}.log 2>/dev/null >&2; fail "find_package(fxr) against /usr: no build, or another frame"; }
in_root "c++ -std=c++20 -Iexamples/smallest examples/smallest/main.cpp \$(pkg-config --cflags --libs fxr) -o smallest_pc &&
         ./smallest_pc >smallest_pc.ppm && cmp smallest_pc.ppm teapot.ppm" ||
    fail "pkg-config --cflags --libs fxr against /usr: no build, or another frame"
echo "package-root-check: installed by apt in a fresh root; fxr renders, and find_package and pkg-config consumers build and draw fxr render's frame"
