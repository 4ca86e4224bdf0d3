#!/usr/bin/env bash
# Exact figures of the LM3S6965 program per frame: instructions executed (all of them, and those of
# the sending: the SSD0323 driver, the band sender and the SSI0 transport), and the bytes sent over
# SSI0 (commands and pixels), for frames 1 to FRAMES of each body, with changed spans and whole.
#
# How, as bench/arm_counts.sh: qemu-system-arm -M lm3s6965evb runs fxr-oled.elf with one
# guest instruction per translation block (-singlestep; -accel tcg,one-insn-per-tb=on from qemu 8.1)
# and `-d exec,nochain`, so one log line is one instruction executed; the log streams through a FIFO
# into awk. A frame is every line from fxr_frame_begin to fxr_frame_end (main.cpp) outside main and
# the markers; a line is the sending's when its function's name holds send_band, Ssd0323 or
# Ssi0Transport.
#
# Usage: firmware/fxr-oled/count_oled.sh [PATH/TO/fxr] [BUILD_DIR] [FRAMES]   (defaults
# build/release/fxr, build/oled, 3; FXR_OLED_BAND_ROWS as build_oled.sh; FXR_OLED_BODIES: the
# bodies, default "teddy kocka"; FXR_OLED_SPANS_ONLY=1: not the whole-frame runs); builds the
# program first with build_oled.sh. About two minutes on an idle machine.
set -euo pipefail
here=$(dirname "$0")
root=$(realpath "$here/../..")
build=$(realpath -m "${2:-$root/build/oled}")
frames=${3:-3}
bash "$here/build_oled.sh" "${1:-$root/build/release/fxr}" "$build"
elf=$build/fxr-oled.elf
command -v qemu-system-arm >/dev/null || { echo "count_oled.sh: qemu-system-arm not found" >&2; exit 1; }
# shellcheck source=firmware/boards/cortex-m/qemu_one_insn.sh
source "$here/../boards/cortex-m"/qemu_one_insn.sh

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# count BODY MODE: prints "frame K INSTRUCTIONS SENDING" lines, then the program's frame lines.
count() {
    local body=$1 mode=$2 args="arg=fxr-oled,arg=$1,arg=$frames"
    [ "$mode" = whole ] && args="$args,arg=whole"
    rm -f "$work/exec.log" "$work/semihosting.log"
    mkfifo "$work/exec.log"
    awk '
        $1 == "Trace" {
            fn = $5
            if (fn == "fxr_frame_begin") { if (!inside) { inside = 1; ++frame } }
            else if (fn == "fxr_frame_end") inside = 0
            else if (inside && fn != "main") {
                ++count[frame]
                if (fn ~ /send_band|Ssd0323|Ssi0Transport/) ++sending[frame]
            }
        }
        END { for (f = 1; f <= frame; ++f) print "frame", f, count[f], sending[f] + 0 }' <"$work/exec.log" >"$work/counts" &
    local counter=$!
    timeout 900 qemu-system-arm -M lm3s6965evb -display none -monitor none -serial none \
        -chardev "file,id=semihosting,path=$work/semihosting.log" \
        -semihosting-config "enable=on,target=native,chardev=semihosting,$args,arg=exit" \
        "${one_insn[@]}" -d exec,nochain -D "$work/exec.log" -kernel "$elf" 2>"$work/qemu.err"
    wait "$counter"
    [ "$(wc -l <"$work/counts")" -eq "$frames" ] ||
        { cat "$work/semihosting.log" "$work/qemu.err" >&2; echo "count_oled.sh: $body: frames missing" >&2; exit 1; }
    paste -d' ' "$work/counts" <(grep '^frame' "$work/semihosting.log") |
        awk -v body="$body" -v mode="$mode" '{
            # frame K INSTR SEND frame K done: ssi C command bytes, D data bytes; view ...
            printf "| %s | %s | %d | %d | %d | %d | %d |\n", body, mode, $2, $3, $4, $9, $12 }'
}

echo "Per frame of the LM3S6965 program (128x64, 4-bit grey, bands of ${FXR_OLED_BAND_ROWS:-32} rows, $frames frames, 6 degrees apart):"
echo
echo "| body | sending | frame | instructions | of them sending | SSI command bytes | SSI data bytes |"
echo "|---|---|---|---|---|---|---|"
for body in ${FXR_OLED_BODIES:-teddy kocka}; do
    count "$body" "changed spans"
    [ -n "${FXR_OLED_SPANS_ONLY:-}" ] || count "$body" whole
done
