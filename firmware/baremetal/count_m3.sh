#!/usr/bin/env bash
# Exact figures of the core on the Cortex-M3, per frame of render() (the bench scene, 240x240):
# instructions executed, and calls to libgcc's 64-bit division helpers (and, on the M0+, its
# 64-bit multiplication __aeabi_lmul), by call site.
#
# How: qemu-system-arm -M mps2-an385 runs fxr-m3.elf with one guest instruction per translation
# block (-singlestep; -accel tcg,one-insn-per-tb=on from qemu 8.1) and `-d exec,nochain`, which logs
# every block executed, so one log line is one instruction executed. The log streams through a FIFO
# into awk (it would be ~4 GB on disk). A frame is every line from the first instruction of
# fxr_frame_begin to that of fxr_frame_end (main.cpp), less the lines in main and the markers
# themselves: what render() and everything it calls execute. A division call is a line entering one
# of the helpers from outside them; the line before it is the `bl`, whose address addr2line turns
# into the source line (with the inlined functions around it).
#
# Usage: firmware/baremetal/count_m3.sh [PATH/TO/fxr] [BUILD_DIR]   (defaults build/release/fxr,
# build/CPU); builds the program first with build_m3.sh. Takes about a minute. FXR_ARM_CPU counts
# another Cortex-M: cortex-m0plus (on the M3 board, which runs ARMv6-M code unchanged) or
# cortex-m4 (on mps2-an386); cortex-m3 by default.
set -euo pipefail
here=$(dirname "$0")
root=$(realpath "$here/../..")
cpu=${FXR_ARM_CPU:-cortex-m3}
case $cpu in
    cortex-m0plus | cortex-m3) export FXR_QEMU_BOARD=mps2-an385 ;;
    cortex-m4) export FXR_QEMU_BOARD=mps2-an386 ;;
    *) echo "count_m3.sh: FXR_ARM_CPU must be cortex-m0plus, cortex-m3 or cortex-m4" >&2; exit 2 ;;
esac
export FXR_ARM_CPU=$cpu
build=$(realpath -m "${2:-$root/build/${cpu#cortex-}}")
bash "$here/build_m3.sh" "${1:-$root/build/release/fxr}" "$build"
elf=$build/fxr-m3.elf
command -v qemu-system-arm >/dev/null || { echo "count_m3.sh: qemu-system-arm not found" >&2; exit 1; }

version=$(qemu-system-arm --version | sed -nE '1s/.*version ([0-9]+)\.([0-9]+).*/\1 \2/p')
read -r major minor <<<"$version"
if [ "$major" -gt 8 ] || { [ "$major" -eq 8 ] && [ "$minor" -ge 1 ]; }; then
    one_insn=(-accel tcg,one-insn-per-tb=on)
else
    one_insn=(-singlestep)
fi

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkfifo "$work/exec.log"
helpers="__aeabi_ldivmod __aeabi_uldivmod __gnu_ldivmod_helper __gnu_uldivmod_helper __divdi3 __udivdi3 __moddi3 __umoddi3 __udivmoddi4 __aeabi_lmul __muldi3"
awk -v helpers="$helpers" '
    BEGIN { n = split(helpers, h, " "); for (i = 1; i <= n; ++i) helper[h[i]] = 1; frame = 0 }
    $1 == "Trace" {
        split($4, tb, "/"); pc = tb[2]; fn = $5
        if (fn == "fxr_frame_begin") { if (!inside) { inside = 1; ++frame } }
        else if (fn == "fxr_frame_end") inside = 0
        else if (inside && fn != "main") {
            ++count[frame]
            if ((fn in helper) && !(prev_fn in helper)) ++calls[frame " " fn " " prev_pc]
        }
        prev_fn = fn; prev_pc = pc
    }
    END {
        for (f = 1; f <= frame; ++f) print "frame", f, count[f]
        for (key in calls) print "call", key, calls[key]
    }' <"$work/exec.log" >"$work/counts" &
counter=$!
TIMEOUT=600 bash "$here/run_m3.sh" "$elf" "${one_insn[@]}" -d exec,nochain -D "$work/exec.log" >"$work/frames"
wait "$counter"

# Frame k of the log is line k of the program's output: BODY MODE fnv1a64 HASH drawn N.
mapfile -t frames <"$work/frames"
[ "$(grep -c '^frame' "$work/counts")" -eq "${#frames[@]}" ] ||
    { echo "count_m3.sh: the log holds another number of frames than the program printed" >&2; exit 1; }
label() { cut -d' ' -f1-2 <<<"${frames[$1 - 1]}"; }

echo "Instructions per frame of render() on the $cpu (bench scene, 240x240):"
echo
echo "| body | wire | flat | gouraud |"
echo "|---|---|---|---|"
awk '$1 == "frame" { print $2, $3 }' "$work/counts" | while read -r frame count; do
    read -r body mode <<<"$(label "$frame")"
    echo "$body $mode $count"
done | awk '{ v[$1 " " $2] = $3; if (!($1 in seen)) { seen[$1] = 1; order[++n] = $1 } }
    END { for (i = 1; i <= n; ++i) { b = order[i]
        printf "| %s | %d | %d | %d |\n", b, v[b " wire"], v[b " flat"], v[b " gouraud"] } }'

# Each call site: its chain of source lines, innermost first ("fixed.hpp:69 < camera.cpp:96"), and
# the function it is in.
awk '$1 == "call" { print $4 }' "$work/counts" | sort -u | while read -r pc; do
    arm-none-eabi-addr2line -e "$elf" -f -i -C -p "0x$pc" | sed -E 's/ \(discriminator [0-9]+\)//' |
        awk -v pc="$pc" -v root="$root/" '{
            sub(/^ *\(inlined by\) /, ""); at = index($0, " at "); location = substr($0, at + 4)
            function_name = substr($0, 1, at - 1); sub(/\(.*/, "", function_name); sub(/^[^ ]* /, "", function_name)
            gsub(root, "", location); sub(/^.*\/src\//, "src/", location)
            chain = chain (NR > 1 ? " < " : "") location; outer = function_name
        } END { print pc "\t" chain "\t" outer }'
done >"$work/sites"

echo
echo "Calls to 64-bit division and multiplication helpers (__aeabi_ldivmod, __aeabi_uldivmod, __aeabi_lmul, ...) per frame, by call site:"
echo
awk -F'\t' -v labels="$(printf '%s\n' "${frames[@]}" | cut -d' ' -f1-2 | paste -sd'|')" '
    FILENAME == ARGV[1] { site[$1] = $2; where[$2] = $3; next }
    { split($0, f, " "); key = site[f[4]]; n[key "|" f[2]] += f[5]; total[f[2]] += f[5]; if (!(key in seen)) { seen[key] = 1; keys[++k] = key } }
    END {
        count = split(labels, label, "|")
        header = "| call site | in |"; rule = "|---|---|"
        for (i = 1; i <= count; ++i) { header = header " " label[i] " |"; rule = rule "---|" }
        print header; print rule
        for (j = 1; j <= k; ++j) {
            row = "| " keys[j] " | " where[keys[j]] " |"
            for (i = 1; i <= count; ++i) row = row " " (n[keys[j] "|" i] + 0) " |"
            print row
        }
        row = "| **total** | |"
        for (i = 1; i <= count; ++i) row = row " **" (total[i] + 0) "** |"
        print row
    }' "$work/sites" <(awk '$1 == "call"' "$work/counts" | sort -k2,2n -k5,5nr)
