#!/usr/bin/env bash
# The LM3S6965 program on qemu-system-arm -M lm3s6965evb against the host, pixel for pixel: for
# each baked body (teddy, kocka, and dice: the numbered cube textured) and for frames 1 and FRAMES, the program renders the frames in
# bands and streams them over SSI0 to qemu's SSD0323 model (frame 1 whole, then only the bytes that
# may change), says "frame K done" over semihosting and idles; QMP's screendump then reads the
# model's display (512x256, each pixel a 4x4 block of grey 17 n), which must equal in every pixel
# `fxr render --pixels gray4` of the same frame. qemu must print no ssd0323 error (an unknown
# command desynchronises the model). Then the link: the stack, .data and .bss within the 64 KB of
# SRAM, the image (code, constants, .data's load copy) within the 256 KB of flash, both printed.
# Usage: oled_test.sh SOURCE_DIR BUILD_DIR HOST_FXR OLED_CHECK WORK_DIR   (BUILD_DIR: build_oled.sh's)
set -uo pipefail
source_dir=$(realpath "$1")
build=$2
host_fxr=$(realpath "$3")
oled_check=$(realpath "$4")
work=$5
frames=${FXR_OLED_FRAMES:-10}
fail() { echo "FAIL: oled: $*"; exit 1; }
command -v qemu-system-arm >/dev/null || fail "qemu-system-arm not found; as root: bash $source_dir/scripts/install-deps.sh"
elf=$build/fxr-oled.elf
[ -f "$elf" ] || fail "$elf missing (the oled_build fixture builds it)"
mkdir -p "$work" || fail "cannot create $work"
qemu_pid=
trap '[ -n "$qemu_pid" ] && kill "$qemu_pid" 2>/dev/null' EXIT

# Runs BODY for N frames and dumps the display after frame N into $work/BODY-N.ppm; the line the
# program printed for frame N into $work/BODY-N.line.
run_and_dump() {
    local body=$1 n=$2 log=$work/$1-$2.log socket=$work/qmp.sock
    rm -f "$log" "$socket" "$work/$body-$n.ppm"
    qemu-system-arm -M lm3s6965evb -display none -monitor none -serial none \
        -qmp "unix:$socket,server=on,wait=off" -chardev "file,id=semihosting,path=$log" \
        -semihosting-config "enable=on,target=native,chardev=semihosting,arg=fxr-oled,arg=$body,arg=$n" \
        -kernel "$elf" 2>"$work/qemu.err" &
    qemu_pid=$!
    for _ in $(seq 600); do
        grep -q "^frame $n done" "$log" 2>/dev/null && break
        kill -0 "$qemu_pid" 2>/dev/null || break
        sleep 0.05
    done
    grep -q "^frame $n done" "$log" 2>/dev/null ||
        { cat "$log" "$work/qemu.err" 2>/dev/null; fail "$body: no 'frame $n done' within 30 s"; }
    "$oled_check" screendump "$socket" "$work/$body-$n.ppm" || fail "$body frame $n: the screendump failed"
    # The screendump's client asked qemu to quit: give it 5 s.
    for _ in $(seq 100); do kill -0 "$qemu_pid" 2>/dev/null || break; sleep 0.05; done
    kill -0 "$qemu_pid" 2>/dev/null && fail "$body: qemu did not quit when asked"
    wait "$qemu_pid"
    qemu_pid=
    ! grep -i "ssd0323" "$work/qemu.err" || fail "$body: qemu's SSD0323 model reported an error"
    grep "^frame $n done" "$log" >"$work/$body-$n.line"
}

for body in teddy kocka dice; do
    model=("$source_dir/tests/data/models/fer/$body.obj")
    # The textured cube as build_oled.sh bakes it: its texture resampled to 48x32.
    [ "$body" = dice ] && model=("$source_dir/tests/data/models/textured/numbered_cube.obj" --texture-size 48)
    for n in 1 "$frames"; do
        run_and_dump "$body" "$n"
        line=$(cat "$work/$body-$n.line")
        view=${line#*; view }
        [ "$view" != "$line" ] || fail "$body frame $n: no view in '$line'"
        # shellcheck disable=SC2086 # the view is options, one word each
        "$host_fxr" render "${model[@]}" --size 128x64 --pixels gray4 \
            --background 000000 $view -o "$work/$body-$n-host.ppm" >/dev/null 2>"$work/err" ||
            fail "host fxr render failed: $(cat "$work/err")"
        result=$("$oled_check" compare "$work/$body-$n.ppm" "$work/$body-$n-host.ppm") || fail "$body frame $n: $result"
        echo "$body frame $n ($view): $result; ${line%%;*}"
    done
done

# The link map's sections (arm-none-eabi-size -A: name, size, address).
command -v arm-none-eabi-size >/dev/null || fail "arm-none-eabi-size not found (binutils-arm-none-eabi)"
arm-none-eabi-size -A "$elf" >"$work/sections" || fail "arm-none-eabi-size $elf failed"
section() { awk -v name="$1" '$1 == name { print $2; found = 1 } END { if (!found) print 0 }' "$work/sections"; }
stack=$(section .stack) data=$(section .data) bss=$(section .bss)
text=$(section .text) exidx=$(section .ARM.exidx) init=$(section .init_array)
[ "$stack" -gt 0 ] && [ "$text" -gt 0 ] || fail "no .stack or .text in $elf"
ram=$((stack + data + bss))
flash=$((text + exidx + init + data))
echo "SRAM: $ram of 65536 bytes (.stack $stack + .data $data + .bss $bss)"
echo "flash: $flash of 262144 bytes (.text $text + .ARM.exidx $exidx + .init_array $init + .data $data)"
[ "$ram" -le 65536 ] || fail "the stack, .data and .bss take $ram bytes: over the 64 KB of SRAM"
[ "$flash" -le 262144 ] || fail "the image takes $flash bytes: over the 256 KB of flash"
