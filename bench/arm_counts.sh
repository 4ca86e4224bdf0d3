#!/usr/bin/env bash
# The bench's first figure: exact instructions per frame of render() on Arm Cortex-M, under qemu,
# for the bench scene at 240x240 (`fxr render --preset bench`), beside the bench's float twin
# (bench/float_renderer.hpp) on the same CPU; the calls of libgcc's 64-bit helpers by call site; and,
# on request, the instructions of each function.
#
#   bench/arm_counts.sh --all --jobs 2   docs/performance.md's tables: M0+, M3 and M4, kocka teddy bunny cow
#                                   frog, wire flat Gouraud Phong, fxr and the twin (long: about an
#                                   hour of one core)
#   bench/arm_counts.sh             the M3, bunny, every mode (about half a minute once built)
#   bench/arm_counts.sh --cpu m0plus,m4 --body teddy,cow --mode flat --twin --profile
#   bench/arm_counts.sh --check --elf ELF --body bunny --mode gouraud   (the CTest form: below)
#
# Options (lists are comma-separated):
#   --cpu m0plus,m3,m4       CPUs (default m3). The M0+ (ARMv6-M: no hardware divide, no 32x32->64
#                            multiply) and the M3 run on qemu's mps2-an385 (the M3 runs ARMv6-M code
#                            unchanged), the M4 on mps2-an386. The core is built with the soft-float
#                            ABI for all three: it has no float.
#   --body kocka,teddy,bunny,cow,frog,spot,spot_plain   bodies (default bunny; spot: textured, a
#                            256x256 UV grid on Keenan Crane's cow; spot_plain: its faces untextured)
#   --mode wire,flat,gouraud,phong,unlit,bilinear   modes (default the first four; for textured
#                            bodies only, unlit: Gouraud with --textures unlit, bilinear: Gouraud with
#                            --sampling bilinear, where the others sample nearest; the twin has no Phong)
#   --twin                   the float twin too, built for the same CPU: with the Cortex-M4F's FPU on
#                            the M4 (-mfloat-abi=hard -mfpu=fpv4-sp-d16, that program only), soft float
#                            (libgcc's helpers) on the M0+ and the M3; and how close its frames are to
#                            the core's (pixels of the same colour, of those either covers)
#   --profile                instructions per function of each frame (out-of-line functions, from the
#                            symbol of each instruction's address in qemu's log: inlined code counts
#                            to the function it is inlined into)
#   --check                  fail (exit 1) on any call of a 64-bit division helper during render()
#                            and on a frame whose hash or drawn faces differ from the host's
#   --elf FXR_M3_ELF         count this fxr-m3.elf (of the one --cpu) instead of building one
#   --fxr PATH               the host's fxr (default build/release/fxr; it bakes the bodies and
#                            renders the host's frames), with fxr_ppm_hash and bench/fxr_bake_twin
#                            in the same build (--ppm-hash, --twin-baker to name others)
#   --jobs N                 count up to N programs at once (default 1; each takes about one core)
#   --build-root DIR         where the Arm programs are built (default build/arm: CPU/, and the twin's
#                            CPU-twin-BODIES/ and m4-fpu-twin-BODIES/), each built once and reused
# FXR_COUNTS_OUT=FILE keeps the raw records (frame, call and function lines) in FILE.
#
# How it counts: qemu-system-arm runs the program with one guest instruction per translation block
# (-singlestep; -accel tcg,one-insn-per-tb=on from qemu 8.1) and `-d exec,nochain`, which logs every
# block executed, so one log line is one instruction executed, with the symbol its address lies in.
# The log streams through a FIFO into awk (it would be gigabytes on disk). A frame is every line
# from the first instruction of fxr_frame_begin to that of fxr_frame_end (firmware/fxr-m3: they
# bracket render() or render_float() and nothing else), less the lines in main and the markers:
# what the render call and everything it calls execute; clearing and hashing the frame are not
# counted. A helper call (firmware/boards/cortex-m/wide_helpers.txt) is a line at the first instruction of
# one of the helpers (its symbol's address) reached from outside them; the line before it is the
# `bl`, whose address addr2line turns into its chain of source lines (inlined functions included).
# Each frame's hash is checked against the host's. The start-up and the hashing after each frame
# are kept out of the log (-dfilter): a quarter fewer lines.
# qemu counts instructions, not cycles: docs/performance.md turns them into time.
set -euo pipefail
here=$(dirname "$0")
root=$(realpath "$here/..")
fxr_m3=$root/firmware/fxr-m3
cortex_m=$root/firmware/boards/cortex-m
usage() { sed -n '/^#   bench\/arm_counts.sh --all/,/^# FXR_COUNTS_OUT/p' "$0" | sed 's/^# \{0,1\}//' >&2; exit 2; }
die() { echo "arm_counts.sh: $*" >&2; exit 1; }

cpus=m3 bodies=bunny modes=wire,flat,gouraud,phong twin=false profile=false check=false elf="" jobs=1
fxr=$root/build/release/fxr ppm_hash="" twin_baker="" build_root=$root/build/arm
while [ $# -gt 0 ]; do
    case $1 in
        --all) cpus=m0plus,m3,m4 bodies=kocka,teddy,bunny,cow,frog,spot,spot_plain modes=wire,flat,gouraud,phong,unlit,bilinear twin=true ;;
        --cpu | --body | --mode | --elf | --fxr | --ppm-hash | --twin-baker | --build-root | --jobs)
            [ $# -ge 2 ] || usage
            case $1 in
                --cpu) cpus=$2 ;; --body) bodies=$2 ;; --mode) modes=$2 ;; --elf) elf=$(realpath "$2") ;;
                --fxr) fxr=$(realpath "$2") ;; --ppm-hash) ppm_hash=$(realpath "$2") ;;
                --twin-baker) twin_baker=$(realpath "$2") ;; --build-root) build_root=$(realpath -m "$2") ;;
                --jobs) jobs=$2 ;;
            esac
            shift ;;
        --twin) twin=true ;;
        --profile) profile=true ;;
        --check) check=true ;;
        -h | --help) usage ;;
        *) echo "arm_counts.sh: unknown argument '$1'" >&2; usage ;;
    esac
    shift
done
IFS=, read -r -a cpu_list <<<"$cpus"
IFS=, read -r -a body_list <<<"$bodies"
IFS=, read -r -a mode_list <<<"$modes"
for cpu in "${cpu_list[@]}"; do case $cpu in m0plus | m3 | m4) ;; *) die "--cpu: unknown CPU '$cpu' (m0plus, m3, m4)" ;; esac; done
for body in "${body_list[@]}"; do case $body in kocka | teddy | bunny | cow | frog | spot | spot_plain) ;; *) die "--body: unknown body '$body'" ;; esac; done
for mode in "${mode_list[@]}"; do case $mode in wire | flat | gouraud | phong | unlit | bilinear) ;; *) die "--mode: unknown mode '$mode'" ;; esac; done
[[ $jobs =~ ^[1-9][0-9]*$ ]] || die "--jobs: '$jobs' is not a positive number"
if [ -n "$elf" ]; then
    [ "${#cpu_list[@]}" -eq 1 ] || die "--elf counts one program: name its one --cpu"
    ! $twin || die "--elf counts the core's program alone: no --twin"
    [ -f "$elf" ] || die "--elf: $elf is not a file"
fi
ppm_hash=${ppm_hash:-$(dirname "$fxr")/tests/cross/fxr_ppm_hash}
twin_baker=${twin_baker:-$(dirname "$fxr")/bench/fxr_bake_twin}
[ -x "$fxr" ] || die "$fxr is not an executable fxr (cmake --build build/release --target fxr fxr_ppm_hash)"
[ -x "$ppm_hash" ] || die "$ppm_hash is not fxr_ppm_hash (cmake --build build/release --target fxr_ppm_hash)"
command -v qemu-system-arm >/dev/null || die "qemu-system-arm not found: as root, bash $root/scripts/install-deps.sh"

# shellcheck source=firmware/boards/cortex-m/qemu_one_insn.sh
source "$cortex_m"/qemu_one_insn.sh

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
helpers=$(awk '!/^#/ && NF == 2 { printf "%s%s", (n++ ? " " : ""), $1 }' "$cortex_m/wide_helpers.txt")
division_helpers=$(awk '$2 == "division" { printf "%s%s", (n++ ? " " : ""), $1 }' "$cortex_m/wide_helpers.txt")
selection="${body_list[*]} ${mode_list[*]}"

# Builds (or reuses) the program PROGRAM (fxr-m3 or fxr-twin) for CPU with BODIES; prints the ELF's
# path. The twin is built twice, the plain bodies and the textured one apart: with all six its
# program (3.7 MB: the twin, the whole core for its comparison and both bodies of each) hangs before
# its first frame on qemu's AN385 with soft float, where 2.1 MB runs.
build_program() {
    local cpu=$1 program=$2 bodies=$3 dir=$build_root/$1 abi=soft
    if [ "$program" = fxr-twin ]; then dir=$build_root/$1-twin-${bodies// /-}; fi
    if [ "$program" = fxr-twin ] && [ "$cpu" = m4 ]; then dir=$build_root/m4-fpu-twin-${bodies// /-} abi=hard; fi
    FXR_ARM_CPU=cortex-$cpu FXR_ARM_FLOAT_ABI=$abi FXR_PROGRAMS=$program FXR_TWIN_BAKER=$twin_baker \
        FXR_BODIES="$bodies" nice -n 10 bash "$fxr_m3/build_m3.sh" "$fxr" "$dir" >&2 ||
        die "building $program for the $cpu failed (logs in $dir)"
    echo "$dir/$program.elf"
}

# Runs ELF on CPU's board, tracing, with the selection on its command line; writes WORK/TAG.frames
# (the program's lines) and WORK/TAG.counts (frame N COUNT, call N HELPER PC CALLS, fn N NAME COUNT).
count_program() {
    local cpu=$1 elf=$2 tag=$3 selection=$4 board=mps2-an385
    [ "$cpu" = m4 ] && board=mps2-an386
    local log=$work/$tag.exec.log entries="" address
    mkfifo "$log"
    # Each helper's first instruction (the symbol's value less the Thumb bit), as qemu prints a pc:
    # a call enters there, while a return from a function it called lands inside.
    while read -r address _; do
        entries+="$(printf '%08x' $((0x$address & ~1))) "
    done < <(arm-none-eabi-nm "$elf" | awk -v helpers=" $helpers " '$2 ~ /^[Tt]$/ && index(helpers, " " $3 " ") { print $1, $3 }')
    # Outside every frame and not logged, to spare qemu and awk a quarter of the lines: the start-up
    # (copying and zeroing RAM) and each frame's hash. -dfilter keeps the addresses around them.
    local skipped keep="" from=0 start size
    skipped=$(arm-none-eabi-nm -S "$elf" | awk '$3 ~ /^[Tt]$/ && ($4 == "reset_handler" || $4 ~ /write_hash_and_drawn/) { print $1, $2 }' | sort)
    while read -r start size; do
        keep+="0x$(printf '%x' "$from")..0x$(printf '%x' $((0x$start - 1))),"
        from=$((0x$start + 0x$size))
    done <<<"$skipped"
    keep+="0x$(printf '%x' "$from")..0xffffffff"
    nice -n 10 awk -v helpers="$helpers" -v entries="$entries" -v profile="$profile" '
        BEGIN {
            n = split(helpers, h, " "); for (i = 1; i <= n; ++i) helper[h[i]] = 1
            n = split(entries, e, " "); for (i = 1; i <= n; ++i) entry[e[i]] = 1
            frame = 0
        }
        $1 == "Trace" {
            split($4, tb, "/"); pc = tb[2]; fn = $5
            if (fn == "fxr_frame_begin") { if (!inside) { inside = 1; ++frame } }
            else if (fn == "fxr_frame_end") inside = 0
            else if (inside && fn != "main") {
                ++count[frame]
                if (profile == "true") ++in_function[frame " " fn]
                if ((pc in entry) && !(prev_fn in helper)) ++calls[frame " " fn " " prev_pc]
            }
            prev_fn = fn; prev_pc = pc
        }
        END {
            for (f = 1; f <= frame; ++f) print "frame", f, count[f] + 0
            for (key in calls) print "call", key, calls[key]
            for (key in in_function) print "fn", key, in_function[key]
        }' <"$log" >"$work/$tag.counts" &
    local counter=$! status=0
    FXR_QEMU_BOARD=$board TIMEOUT=3600 nice -n 10 bash "$fxr_m3/run_m3.sh" "$elf" "${one_insn[@]}" -d exec,nochain \
        -dfilter "$keep" -D "$log" -append "$selection" >"$work/$tag.frames" || status=$?
    wait "$counter"
    [ "$status" -eq 0 ] || { cat "$work/$tag.frames" >&2; die "$elf failed under qemu (status $status; 124: timeout)"; }
    [ "$(grep -c '^frame' "$work/$tag.counts")" -eq "$(wc -l <"$work/$tag.frames")" ] ||
        die "$tag: the log holds another number of frames than the program printed"
}

# Counts one program (TAG = CPU.PROGRAM) into WORK/TAG.records (one line a frame: CPU PROGRAM BODY
# MODE INSTRUCTIONS HASH DRAWN [SAME COVERED]), WORK/TAG.calls (TAG ELF FRAME HELPER PC CALLS) and
# WORK/TAG.functions (TAG FRAME FUNCTION INSTRUCTIONS).
measure() {
    local cpu=$1 program=$2 program_elf=$3 tag=$4 selection=$5 board=mps2-an385
    echo "counting $program on the $cpu ($selection) ..." >&2
    count_program "$cpu" "$program_elf" "$tag" "$selection"
    # Frame k of the log is line k of the program's output: BODY MODE fnv1a64 HASH drawn N.
    awk -v cpu="$cpu" -v program="$program" 'FILENAME == ARGV[1] { if ($1 == "frame") n[$2] = $3; next }
        { print cpu, program, $1, $2, n[FNR], $4, $6 }' "$work/$tag.counts" "$work/$tag.frames" >"$work/$tag.records"
    if [ "$program" = fxr-twin ]; then
        # Untraced: each twin frame beside the core's (twin_main.cpp's `compare`).
        [ "$cpu" = m4 ] && board=mps2-an386
        FXR_QEMU_BOARD=$board nice -n 10 bash "$fxr_m3/run_m3.sh" "$program_elf" -append "$selection compare" \
            >"$work/$tag.compare" || die "the twin's comparison run failed: $(cat "$work/$tag.compare")"
        awk 'FILENAME == ARGV[1] { same[FNR] = $8 " " $10; next } { print $0, same[FNR] }' \
            "$work/$tag.compare" "$work/$tag.records" >"$work/$tag.joined"
        mv "$work/$tag.joined" "$work/$tag.records"
    fi
    awk -v tag="$tag" -v elf="$program_elf" '$1 == "call" { print tag, elf, $2, $3, $4, $5 }' "$work/$tag.counts" >"$work/$tag.calls"
    awk -v tag="$tag" '$1 == "fn" { print tag, $2, $3, $4 }' "$work/$tag.counts" >"$work/$tag.functions"
}

# Every program is built first (one at a time: the M3's two share a build directory), then counted,
# up to --jobs at once.
# Each job: CPU, program, ELF, tag and the selection on its command line.
plain_bodies=() textured_bodies=()
for body in "${body_list[@]}"; do
    case $body in
        spot) textured_bodies+=("$body") ;;
        spot_plain) ;;  # the core's alone: the twin draws spot's faces textured or not at all
        *) plain_bodies+=("$body") ;;
    esac
done
job_cpu=() job_program=() job_elf=() job_tag=() job_selection=()
add_job() {  # CPU PROGRAM TAG BODIES
    job_cpu+=("$1") job_program+=("$2") job_tag+=("$3") job_selection+=("$4 ${mode_list[*]}")
    if [ -n "$elf" ]; then job_elf+=("$elf"); else job_elf+=("$(build_program "$1" "$2" "$4")"); fi
}
for cpu in "${cpu_list[@]}"; do
    add_job "$cpu" fxr-m3 "$cpu.fxr-m3" "kocka teddy bunny cow frog spot spot_plain"
    if $twin; then
        [ "${#plain_bodies[@]}" -eq 0 ] || add_job "$cpu" fxr-twin "$cpu.fxr-twin" "${plain_bodies[*]}"
        [ "${#textured_bodies[@]}" -eq 0 ] || add_job "$cpu" fxr-twin "$cpu.fxr-twin-textured" "${textured_bodies[*]}"
    fi
done
# The core's program renders the selection alone.
for i in "${!job_tag[@]}"; do [ "${job_program[$i]}" = fxr-m3 ] && job_selection[$i]=$selection; done
tags=("${job_tag[@]}")
pids=()
for i in "${!tags[@]}"; do
    while [ "$(jobs -rp | wc -l)" -ge "$jobs" ]; do wait -n || true; done
    measure "${job_cpu[$i]}" "${job_program[$i]}" "${job_elf[$i]}" "${job_tag[$i]}" "${job_selection[$i]}" &
    pids+=($!)
done
for pid in "${pids[@]}"; do wait "$pid" || die "counting failed (above)"; done
records=$work/records
for tag in "${tags[@]}"; do
    cat "$work/$tag.records" >>"$records"
    cat "$work/$tag.calls" >>"$work/calls"
    cat "$work/$tag.functions" >>"$work/functions"
done

# The host's frames: hash and drawn faces of `fxr render --preset bench` of each body and mode (the
# bodies as build_m3.sh bakes them; unlit: Gouraud with --textures unlit; bilinear: Gouraud with
# --sampling bilinear).
model_args() {
    local textured=$root/tests/data/models/textured
    case $1 in
        kocka | teddy | frog) echo "$root/tests/data/models/fer/$1.obj" ;;
        spot) echo "$textured/spot.obj --texture $textured/spot_grid.png" ;;
        spot_plain) echo "$textured/spot.obj --textures off" ;;
        *) echo "$root/tests/data/models/real/$1.obj" ;;
    esac
}
mode_args() {
    case $1 in
        unlit) echo "--mode gouraud --textures unlit" ;;
        bilinear) echo "--mode gouraud --sampling bilinear" ;;
        *) echo "--mode $1" ;;
    esac
}
for body in "${body_list[@]}"; do
    for mode in "${mode_list[@]}"; do
        # shellcheck disable=SC2046 # the model's path and options, one word each
        "$fxr" render $(model_args "$body") --preset bench $(mode_args "$mode") -o "$work/host.ppm" >"$work/host.out" 2>/dev/null ||
            die "the host's fxr render of $body $mode failed"
        echo "$body $mode $("$ppm_hash" "$work/host.ppm" | awk '{ print $NF }') $(sed -nE 's/.* ([0-9]+) drawn$/\1/p' "$work/host.out")"
    done
done >"$work/host"
failures=$work/failures
: >"$failures"
awk 'FILENAME == ARGV[1] { host[$1 " " $2] = $3 " " $4; next }
     $2 == "fxr-m3" && host[$3 " " $4] != $6 " " $7 {
         print "the " $1 "'"'"'s " $3 " " $4 " frame (fnv1a64 " $6 ", drawn " $7 ") is not the host'"'"'s (" host[$3 " " $4] ")" }' \
    "$work/host" "$records" >>"$failures"

# Call sites, each once per ELF: its chain of source lines, innermost first ("fixed.hpp:69 <
# camera.cpp:96"), and the function it is in.
awk '{ print $2, $5 }' "$work/calls" | sort -u | while read -r site_elf pc; do
    arm-none-eabi-addr2line -e "$site_elf" -f -i -C -p "0x$pc" | sed -E 's/ \(discriminator [0-9]+\)//' |
        awk -v pc="$pc" -v elf="$site_elf" -v root="$root/" '{
            sub(/^ *\(inlined by\) /, ""); at = index($0, " at "); location = substr($0, at + 4)
            function_name = substr($0, 1, at - 1); sub(/\(.*/, "", function_name); sub(/^[^ ]* /, "", function_name)
            gsub(root, "", location); sub(/^.*\/src\//, "src/", location)
            chain = chain (NR > 1 ? " < " : "") location; outer = function_name
        } END { print elf "\t" pc "\t" chain "\t" outer }'
done >"$work/sites"

[ -z "${FXR_COUNTS_OUT:-}" ] || cat "$records" "$work/calls" "$work/functions" >"$FXR_COUNTS_OUT"

name_of() { case $1 in m0plus) echo "Cortex-M0+" ;; m3) echo "Cortex-M3" ;; m4) echo "Cortex-M4" ;; esac; }
echo "## Instructions per frame of render() (millions), bench scene, 240x240"
echo
echo "fxr: the core (soft-float ABI: it has no float). twin: the bench's float twin on the same CPU$(
    $twin && echo " (M4: with its FPU; M0+, M3: soft float)"). fxr / twin below 1: fxr executes fewer."
echo
awk -v cpus="${cpu_list[*]}" -v twin="$twin" -v names="$(for c in "${cpu_list[@]}"; do name_of "$c"; done | paste -sd,)" '
    { key = $1 " " $3 " " $4; n[$2 " " key] = $5; if (!(($3 " " $4) in seen)) { seen[$3 " " $4] = 1; order[++rows] = $3 " " $4 } }
    END {
        c = split(cpus, cpu, " "); split(names, name, ",")
        header = "| body | mode |"; rule = "|---|---|"
        for (i = 1; i <= c; ++i) {
            header = header " " name[i] " fxr |"; rule = rule "---|"
            if (twin == "true") { header = header " " name[i] " twin | fxr / twin |"; rule = rule "---|---|" }
        }
        print header; print rule
        for (r = 1; r <= rows; ++r) {
            split(order[r], bm, " "); line = "| " bm[1] " | " bm[2] " |"
            for (i = 1; i <= c; ++i) {
                core = n["fxr-m3 " cpu[i] " " order[r]]; other = n["fxr-twin " cpu[i] " " order[r]]
                line = line " " sprintf("%.2f", core / 1e6) " |"
                if (twin == "true") line = line " " (other == "" ? "- | - |" : sprintf("%.2f | %.2f |", other / 1e6, core / other))
            }
            print line
        }
    }' "$records"

if $twin; then
    echo
    echo "## The twin's frames beside fxr's: pixels of the same colour, of those either frame covers"
    echo
    awk '$2 == "fxr-twin" { printf "| %s | %s %s | %d of %d | %.2f %% |\n", $1, $3, $4, $8, $9, 100 * $8 / $9 }' "$records" |
        { echo "| CPU | frame | same | share |"; echo "|---|---|---|---|"; cat; }
fi

echo
echo "## Calls of libgcc's 64-bit helpers during render(), per frame"
echo
# calls: TAG ELF FRAME HELPER PC CALLS; the frame's name is line FRAME of TAG.frames.
frame_names() { for f in "$work"/*.frames; do awk -v tag="$(basename "$f" .frames)" '{ print tag, FNR, $1, $2 }' "$f"; done; }
frame_names >"$work/frame_names"
if [ -s "$work/calls" ]; then
    echo "| CPU | frame | helper | calls | call sites |"
    echo "|---|---|---|---|---|"
    awk 'FILENAME == ARGV[1] { name[$1 " " $2] = $3 " " $4; next }
        $1 ~ /fxr-m3$/ { split($1, t, "."); key = t[1] "|" name[$1 " " $3] "|" $4; n[key] += $6; ++sites[key] }
        END { for (key in n) { split(key, k, "|"); printf "| %s | %s | %s | %d | %d |\n", k[1], k[2], k[3], n[key], sites[key] } }' \
        "$work/frame_names" "$work/calls" | sort -t'|' -k2,2 -k3,3 -k4,4
    echo
    echo "By call site: the divisions$($profile && echo " and the multiplications" || echo " (with --profile the multiplications too)"):"
    echo
    echo "| CPU | frame | helper | call site (innermost first) | in | calls |"
    echo "|---|---|---|---|---|---|"
    awk -F'\t' -v divisions=" $division_helpers " -v profile="$profile" '
        FILENAME == ARGV[1] { site[$1 " " $2] = $3; where[$1 " " $2] = $4; next }
        FILENAME == ARGV[2] { split($0, w, " "); name[w[1] " " w[2]] = w[3] " " w[4]; next }
        { split($0, f, " "); split(f[1], t, "."); if (f[1] !~ /fxr-m3$/) next
          if (profile != "true" && !index(divisions, " " f[4] " ")) next
          printf "| %s | %s | %s | %s | %s | %d |\n", t[1], name[f[1] " " f[3]], f[4], site[f[2] " " f[5]], where[f[2] " " f[5]], f[6] }' \
        "$work/sites" "$work/frame_names" "$work/calls" | sort -t'|' -k2,2 -k3,3 -k7,7nr
else
    echo "None."
fi
awk -v divisions="$division_helpers" 'BEGIN { n = split(divisions, d, " "); for (i = 1; i <= n; ++i) division[d[i]] = 1 }
    $1 ~ /fxr-m3$/ && ($4 in division) { total += $6 } END { if (total) print "64-bit division helper calls during render(): " total " (table above; the target: none)" }' \
    "$work/calls" >>"$failures"

if $profile; then
    echo
    echo "## Instructions per function (out-of-line functions; inlined code counts to its caller)"
    for tag_frames in "$work"/*.frames; do
        tag=$(basename "$tag_frames" .frames)
        frame=0
        while read -r body mode _; do
            frame=$((frame + 1))
            echo
            echo "### $(name_of "${tag%%.*}") ${tag#*.} $body $mode"
            echo
            echo "| function | instructions | share |"
            echo "|---|---|---|"
            awk -v tag="$tag" -v frame="$frame" '$1 == tag && $2 == frame { total += $4; print $4, $3 } END { print total, "TOTAL" }' \
                "$work/functions" | sort -k1,1nr | arm-none-eabi-c++filt |
                sed -E 's/fxr::cfg_[0-9_]+::/fxr::/g; s/\(anonymous namespace\)/{anonymous}/g; s/\(.*$//' |
                awk 'NR == 1 { total = $1; next } { n = $1; $1 = ""; sub(/^ /, "")
                    if (NR <= 16) printf "| `%s` | %d | %.1f %% |\n", $0, n, 100 * n / total; else rest += n }
                    END { if (rest) printf "| (the rest) | %d | %.1f %% |\n", rest, 100 * rest / total }'
        done <"$tag_frames"
    done
fi

if [ -s "$failures" ]; then
    if $check; then
        echo
        sed 's/^/FAIL: /' "$failures"
        exit 1
    fi
    echo
    sed 's/^/note: /' "$failures"
elif $check; then
    echo
    echo "check: every frame equals the host's, and no 64-bit division helper ran during render()"
fi
