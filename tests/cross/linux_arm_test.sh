#!/usr/bin/env bash
# The project cross-built for Arm Linux (Raspberry Pi class boards) gives the same bits as x86-64:
# configures and builds everything (Release, FXR_WERROR=ON, no sanitizers) with
# toolchain/TOOLCHAIN.cmake in WORK_DIR, then runs under qemu-user
#   - fxr_tests: the core's unit tests and the golden frames (whose hashes are x86-64's), without the
#     slow accuracy, random-scene and float-reference suites;
#   - fxr render of the built-in body (the default scene, and the bench preset in each mode), whose
#     PPM must equal, byte for byte, the one HOST_FXR writes.
# Usage: linux_arm_test.sh arm64|armhf SOURCE_DIR WORK_DIR HOST_FXR   (CMAKE: the cmake to use)
# A missing cross compiler, qemu or :ARCH library makes the test fail, saying what to install.
set -uo pipefail
arch=$1
source_dir=$(realpath "$2")
work=$3
host_fxr=$(realpath "$4")
cmake=${CMAKE:-cmake}
case $arch in
    arm64) triplet=aarch64-linux-gnu toolchain=aarch64-linux-gnu qemu=qemu-aarch64 ;;
    armhf) triplet=arm-linux-gnueabihf toolchain=arm-linux-gnueabihf qemu=qemu-arm ;;
    *) echo "FAIL: unknown architecture '$arch' (arm64 or armhf)"; exit 1 ;;
esac
fail() { echo "FAIL: $arch: $*"; exit 1; }

install_hint="install them (as root) with: bash $source_dir/scripts/install-deps.sh"
command -v "$triplet-g++" >/dev/null || fail "$triplet-g++ not found (crossbuild-essential-$arch); $install_hint"
command -v "$qemu" >/dev/null || fail "$qemu not found (qemu-user); $install_hint"
for lib in libpng.so libgtest.a libgpiod.so libbenchmark.so; do
    [ -e "/usr/lib/$triplet/$lib" ] || fail "/usr/lib/$triplet/$lib missing (the :$arch -dev packages); $install_hint"
done

build=$work/build
mkdir -p "$work" || fail "cannot create $work"
"$cmake" -S "$source_dir" -B "$build" -G Ninja --toolchain "$source_dir/toolchain/$toolchain.cmake" \
    -DCMAKE_BUILD_TYPE=Release -DFXR_WERROR=ON -DFXR_SANITIZE=OFF -DFXR_RECORD_LINK_INPUTS=ON >"$work/configure.log" 2>&1 ||
    { tail -n 30 "$work/configure.log"; fail "configure failed (log: $work/configure.log)"; }
# Only what the checks run, and the board program (firmware/) where the tree has it: the bench
# would double the build time.
targets=(fxr fxr_tests)
for target in fxr-panel; do
    ninja -C "$build" -t query "$target" >/dev/null 2>&1 && targets+=("$target")
done
"$cmake" --build "$build" -j2 --target "${targets[@]}" >"$work/build.log" 2>&1 ||
    { grep -E 'error|FAILED' -A5 "$work/build.log" | head -n 60; fail "build failed (log: $work/build.log)"; }

run_arm() { timeout 300 "$qemu" -L "/usr/$triplet" "$@"; }

machine=$(readelf -h "$build/fxr" | sed -nE 's/^ *Machine: *//p')
case $machine in AArch64 | ARM) ;; *) fail "$build/fxr is not an Arm executable (machine: $machine)" ;; esac

# Slow suites (seconds on x86-64, minutes under emulation) stay on the host.
slow='*Accuracy*:*RandomScenes*:*Reference*:*Compare*:*EveryModel*'
run_arm "$build/tests/fxr_tests" --gtest_filter="-$slow" >"$work/tests.log" 2>&1 ||
    { grep -E '^\[  FAILED  \]|Failure' -A8 "$work/tests.log" | head -n 60; fail "fxr_tests failed under $qemu (log: $work/tests.log)"; }
golden=$(grep -c '^\[       OK \] .*Golden' "$work/tests.log")
[ "$golden" -ge 18 ] || fail "fxr_tests passed only $golden golden-frame tests, expected 18 (log: $work/tests.log)"
echo "$arch: fxr_tests $(grep -E '^\[  PASSED  \]' "$work/tests.log") ($golden golden-frame tests among them)"

frames=0
compare_render() {  # compare_render NAME ARGS...: the same frame from the Arm fxr and the host's
    local name=$1
    shift
    run_arm "$build/fxr" render "$@" -o "$work/$name.arm.ppm" >/dev/null 2>"$work/err" ||
        fail "Arm fxr render $* failed: $(cat "$work/err")"
    "$host_fxr" render "$@" -o "$work/$name.host.ppm" >/dev/null 2>"$work/err" ||
        fail "host fxr render $* failed: $(cat "$work/err")"
    cmp "$work/$name.arm.ppm" "$work/$name.host.ppm" || fail "fxr render $*: the Arm frame differs from the host's"
    frames=$((frames + 1))
}
compare_render default
for mode in wire flat gouraud; do
    compare_render "bench_$mode" --preset bench --mode "$mode"
done
echo "$arch: $frames frames of fxr render byte-identical to the host's"
echo "$arch: built ${targets[*]}"
