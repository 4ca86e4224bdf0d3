#!/usr/bin/env bash
# Bad inputs and what fxr does with each: every row of docs/errors.md, run through the real CLI.
# Each check looks at the exit status (2 usage, 1 failure, 0 renders), a distinctive part of the
# message on stderr (with file:line where one applies), that nothing is printed on stdout on
# failure, and that no file is left behind (neither the output nor a temporary .fxr-XXXXXX).
# Usage: errors_test.sh PATH/TO/fxr TEST_DATA_DIR
set -u
# shellcheck source=support/cli_checks.sh
source "$(dirname "$0")/support/cli_checks.sh"
start "$1" "$2"
in=$work/in    # the inputs; the commands run in $work/run, which must hold nothing but out and err
mkdir "$in" "$work/run"
cd "$work/run" || exit 1

clean() {  # removes whatever a run left, so that the next check starts from an empty directory
    local names name left=()
    entries_here names
    for name in "${names[@]}"; do
        [ "$name" = out ] || [ "$name" = err ] || left+=("$name")
    done
    [ "${#left[@]}" -eq 0 ] || rm -rf -- "${left[@]}"
}

# fails STATUS MESSAGE ARGS...: fxr ARGS exits STATUS, stderr holds MESSAGE (a fixed string),
# stdout is empty and the directory is left as it was (besides out/err).
fails() {
    local status=$1 message=$2
    shift 2
    local args found
    run "$status" "$@"
    printf -v args '%.200s' "$*"
    names_here found
    check "fxr $args: says '$message' (got: ${err_text:0:300})" contains "$message" "$err_text"
    check "fxr $args: nothing on stdout" test ! -s out
    check "fxr $args: leaves no file (found: $found)" no_files_but
    clean
}

usage() {  # usage MESSAGE ARGS...: a usage error of `fxr ARGS`, exit 2
    local message=$1
    shift
    fails 2 "fxr $1: $message" "$@"
}

ppm_ok() {  # ppm_ok FILE W H: a whole binary PPM of W x H pixels
    local header="P6 $2 $3 255 " start
    IFS= read -r -N ${#header} start <"$1" || return 1
    [ "${start//$'\n'/ }" = "$header" ] &&
        [ "$(stat -c %s "$1")" -eq $((${#header} + $2 * $3 * 3)) ]
}

png_ok() {  # png_ok FILE W H: a PNG whose header says W x H
    [ "$(head -c 8 "$1" | od -An -tx1 | tr -d ' \n')" = 89504e470d0a1a0a ] &&
        [ "$(od -An -tu1 -j16 -N8 "$1" | awk '{print ($1 * 16777216 + $2 * 65536 + $3 * 256 + $4) "x" ($5 * 16777216 + $6 * 65536 + $7 * 256 + $8)}')" = "$2x$3" ]
}

# renders ARGS...: `fxr render ARGS -o img.ppm` exits 0 and writes a whole 240x240 PPM, nothing else.
renders() {
    local args found
    run 0 render "$@" -o img.ppm
    printf -v args '%.200s' "$*"
    names_here found
    check "fxr render $args: writes img.ppm only (found: $found)" no_files_but img.ppm
    check "fxr render $args: img.ppm is a whole 240x240 PPM" ppm_ok img.ppm 240 240
    check "fxr render $args: reports the frame" grep -q '^wrote img.ppm: ' out
    clean
}

body() {  # body NAME TEXT: writes $in/NAME with printf's interpretation of TEXT
    # shellcheck disable=SC2059
    printf "$2" >"$in/$1"
}

junk() {  # junk N: N bytes of a fixed pseudo-random pattern (LCG, seed 12345), the same on every run
    local n=$1 x=12345 i h fmt=''
    for ((i = 0; i < n; i++)); do
        x=$(((x * 1103515245 + 12345) & 0x7fffffff))
        printf -v h '\\x%02x' $(((x >> 16) & 255))
        fmt+=$h
    done
    # shellcheck disable=SC2059
    printf "$fmt"
}

repeat() {  # repeat N CHAR: CHAR N times
    head -c "$1" /dev/zero | tr '\0' "$2"
}

tri='v 0 0 0\nv 1 0 0\nv 0 1 0\n'  # placed at (-1,-1,0), (1,-1,0), (-1,1,0)
kocka=$data/models/fer/kocka.obj   # the unit cube, placed as [-1,1]^3

# ---- the OBJ text ----

body empty.obj ''
fails 1 "empty.obj: no vertices" render "$in/empty.obj"
body comments.obj '# only\n\n   # comments\n\t\n'
fails 1 "comments.obj: no vertices" render "$in/comments.obj"
junk 4096 >"$in/junk.obj"
check "junk.obj is 4096 bytes" test "$(stat -c %s "$in/junk.obj")" -eq 4096
fails 1 "junk.obj: no vertices" render "$in/junk.obj"
{ printf 'v '; junk 4096; } >"$in/junk-v.obj"
fails 1 "junk-v.obj:1: malformed number" render "$in/junk-v.obj"
{ printf '%b' "$tri"; printf 'f 1 2 3\n'; junk 4096; } >"$in/tri-junk.obj"
renders "$in/tri-junk.obj"
body nofaces.obj "$tri"
fails 1 "nofaces.obj: no faces" render "$in/nofaces.obj"

body index0.obj "${tri}f 0 1 2\n"
fails 1 "index0.obj:4: face index out of range" render "$in/index0.obj"
body index-past.obj "${tri}f 1 2 3\nf 1 2 4\n"
fails 1 "index-past.obj:5: face index out of range" render "$in/index-past.obj"
body index-ahead.obj "f 1 2 3\n${tri}"
fails 1 "index-ahead.obj:1: face index out of range" render "$in/index-ahead.obj"
body index-negative.obj "${tri}f -1 -2 -4\n"
fails 1 "index-negative.obj:4: face index out of range" render "$in/index-negative.obj"
body index-huge.obj "${tri}f 1 2 99999999999999999999999\n"
fails 1 "index-huge.obj:4: face index out of range" render "$in/index-huge.obj"
body index-back.obj "${tri}f -3 -2 -1\n"
renders "$in/index-back.obj"
body corners.obj "${tri}vt 0 0\nvt 1 0\nf 1/1 2/2/2 3//3\n"
renders "$in/corners.obj"
body corners-vt.obj "${tri}f 1/1 2/2/2 3//3\n"
fails 1 "corners-vt.obj:4: texture coordinate index (vt) out of range" render "$in/corners-vt.obj"
body corner-slash.obj "${tri}f 1/ 2 3\n"
fails 1 "corner-slash.obj:4: face corner is not an index" render "$in/corner-slash.obj"
body corner-word.obj "${tri}f 1 2 x\n"
run 1 render "$in/corner-word.obj"
check "a corner that is no number reported with file:line" grep -qF "corner-word.obj:4: " err
check "a corner that is no number is not called out of range" not grep -q "out of range" err
check "corner-word: leaves no file" no_files_but
clean
body corners2.obj "${tri}f 1 2\n"
fails 1 "corners2.obj:4: face with fewer than 3 corners" render "$in/corners2.obj"
body corners0.obj "${tri}f\n"
fails 1 "corners0.obj:4: face with fewer than 3 corners" render "$in/corners0.obj"
body corners-comment.obj "${tri}f 1 2 # 3\n"
fails 1 "corners-comment.obj:4: face with fewer than 3 corners" render "$in/corners-comment.obj"

for number in 1.2.3 --1 1e nan inf 1,5 0x10 . - +; do
    body number.obj "${tri}v $number 0 0\nf 1 2 3\n"
    fails 1 "number.obj:4: malformed number" render "$in/number.obj"
done
body two.obj "${tri}v 1 2\nf 1 2 3\n"
run 1 render "$in/two.obj"
check "v with two numbers reported with file:line" grep -qF "two.obj:4: " err
check "v with two numbers is not called a malformed number" not grep -q "malformed number" err
check "two.obj: leaves no file" no_files_but
clean
body digits400.obj "${tri}v $(repeat 400 9) 0 0\nf 1 2 3\n"
renders "$in/digits400.obj"  # read with its decimals moved 399 places (below)
body fraction400.obj "v 0.$(repeat 400 3) 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"
renders "$in/fraction400.obj"
# Beyond Q32.32's 2^30 and below 10^-4: read again from the exact decimals, moved so that the
# largest coordinate lies in [1, 10) (BodyReport::decimal_shift): the same frame as the body at 1.
tetra() { printf 'v 0 0 0\nv %s 0 0\nv 0 %s 0\nv 0 0 %s\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n' "$1" "$1" "$1"; }
tetra 1 >"$in/unit.obj"
run 0 render "$in/unit.obj" -o unit.ppm
mv unit.ppm "$in/unit.ppm"
clean
for scale in 2e9 -1073741824 1e400 1e-9 1e-10 0.000000000001 1e-300; do
    tetra "$scale" >"$in/scaled.obj"
    renders "$in/scaled.obj"
    run 0 render "$in/scaled.obj" -o img.ppm
    if [ "${scale#-}" = "$scale" ]; then
        check "tetrahedron at $scale: the frame of the one at 1" cmp -s img.ppm "$in/unit.ppm"
    fi
    check "tetrahedron at $scale: no quantisation said" test -z "$(grep 'steps of Q32.32' err)"
    clean
done
tetra 1e-12 >"$in/scaled.obj"
run 0 info "$in/scaled.obj"
check "info at 1e-12: bounds in the file's unit" grep -qF "bounds: x 0 .. 1e-12, y 0 .. 1e-12, z 0 .. 1e-12" out
clean
# A vt out of range stays an error of its line.
{ tetra 5e12; printf 'vt 1e12 0\n'; } >"$in/vt_range.obj"
fails 1 "vt_range.obj:9: texture coordinate out of range" render "$in/vt_range.obj"
# Just inside the range, opposite corners of the widest box the raw format holds.
big=1073741823.99
body widest.obj "v -$big -$big -$big\nv $big $big $big\nv $big -$big $big\nf 1 2 3\nf 1 3 2\n"
renders "$in/widest.obj"
check "widest: one face drawn" grep -q ' 1 drawn' out
# A tetrahedron 1e-9 across, 5e8 from the origin: 4 steps of Q32.32 beside its distance (no shift
# helps: its largest coordinate is 5e8), rendered and said.
body far.obj "v 500000000 0 0\nv 500000000.000000001 0 0\nv 500000000 1e-9 0\nv 500000000 0 1e-9\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n"
renders "$in/far.obj"
run 0 render "$in/far.obj" -o img.ppm
check "far: its quantised shape said" grep -qF "read and not used: the body's exact coordinates: it spans only 4 steps of Q32.32 beside its distance from the origin, so its shape is quantised to 1/4 of its size (move it near the origin: subtract its centre)" err
clean
body faraway.obj "v 500000000 0 0\nv 500000000.0000000001 0 0\nv 500000000 1e-10 0\nv 500000000 0 1e-10\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n"
fails 1 "faraway.obj: all vertices are at one point (zero extent): equal, or closer together than 2^-32 of the largest coordinate, the step of Q32.32 to which the file's exact decimals are rounded" render "$in/faraway.obj"
body point.obj "v 1 1 1\nv 1 1 1\nv 1 1 1\nf 1 2 3\n"
fails 1 "point.obj: all vertices are at one point (zero extent)" render "$in/point.obj"
body degenerate.obj "v 0 0 0\nv 1 0 0\nv 2 0 0\nv 0 1 0\nf 1 2 3\nf 1 1 1\nf 2 2 4\nf 1 2 4\nf 1 2 4\nf 4 2 1\n"
for mode in wire flat gouraud; do renders "$in/degenerate.obj" --mode "$mode" --cull none; done
body segment.obj "v 0 0 0\nv 1 0 0\nv 2 0 0\nf 1 2 3\nf 3 2 1\n"
renders "$in/segment.obj"
check "segment: both faces zero-area, culled" grep -q ' 2 faces: 2 culled' out
{ printf '%b' "$tri"; printf 'f'; for ((i = 0; i < 20000; i++)); do printf ' 1 2 3 3 2 1'; done; printf '\n'; } >"$in/fan.obj"
run 0 render "$in/fan.obj" -o img.ppm
check "a face of 120000 corners: storage sized from the file" grep -qE ' 119998 faces( \([0-9]+ two-sided[^)]*\))?: ' out
clean

{ printf '%b' "$tri"; printf '# '; repeat 1048576 x; printf '\nf 1 2 3\n'; } >"$in/long-comment.obj"
renders "$in/long-comment.obj"
{ printf '%b' "$tri"; printf 'v 1'; repeat 1048576 ' '; printf '0 0\nf 1 2 4\n'; } >"$in/long-blanks.obj"
renders "$in/long-blanks.obj"
{ printf '%b' "$tri"; printf 'v 0.'; repeat 1048576 5; printf ' 0 0\nf 1 2 3\n'; } >"$in/long-fraction.obj"
renders "$in/long-fraction.obj"
{ printf '%b' "$tri"; printf 'v 1e-'; repeat 1048576 9; printf ' 0 0\nf 1 2 3\n'; } >"$in/long-exponent.obj"
renders "$in/long-exponent.obj"
{ printf '%b' "$tri"; printf 'v '; repeat 1048576 5; printf ' 0 0\nf 1 2 3\n'; } >"$in/long-integer.obj"
renders "$in/long-integer.obj"  # read with its decimals moved a million places
{ printf '%b' "$tri"; printf 'f 1 2 3'; repeat 1048576 ' '; printf '\n'; } >"$in/long-face.obj"
renders "$in/long-face.obj"

body nul-v.obj 'v 0 0 0\nv 1\0 0 0\nv 0 1 0\nf 1 2 3\n'
fails 1 "nul-v.obj:2: malformed number" render "$in/nul-v.obj"
body nul-v-end.obj 'v 0 0 0\nv 1 0 0 \0\nv 0 1 0\nf 1 2 3\n'
fails 1 "nul-v-end.obj:2: malformed number" render "$in/nul-v-end.obj"
body nul-comment.obj 'v 0 0 0\nv 1 0 0\n# a\0b\nv 0 1 0\nf 1 2 3\n'
renders "$in/nul-comment.obj"
body crlf.obj 'v 0 0 0\r\nv 1 0 0\r\nv 0 1 0\r\nf 1 2 3\r\n'
renders "$in/crlf.obj"
body crlf-bad.obj 'v 0 0 0\r\nv 1 0 0\r\nv 0 1 0\r\nf 1 2 5\r\n'
fails 1 "crlf-bad.obj:4: face index out of range" render "$in/crlf-bad.obj"
body cr.obj 'v 0 0 0\rv 1 0 0\rv 0 1 0\rf 1 2 3\r'
renders "$in/cr.obj"
body cr-bad.obj 'v 0 0 0\rv 1 0 0\rv 0 1 0\rf 1 2 5\r'
fails 1 "cr-bad.obj:4: face index out of range" render "$in/cr-bad.obj"
body bom.obj '\357\273\277v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n'
renders "$in/bom.obj"
body bom-bad.obj '\357\273\277v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 5\n'
fails 1 "bom-bad.obj:4: face index out of range" render "$in/bom-bad.obj"
body continued.obj 'v 0 0 0\nv 1 \\\n 0 0\nv 0 1 0\nf 1 \\\n2 3\n'
renders "$in/continued.obj"
body continued-bad.obj 'v 0 0 0\nv 1 \\\n 0 0\nv 0 1 0\nf 1 2 9\n'
fails 1 "continued-bad.obj:5: face index out of range" render "$in/continued-bad.obj"
# Polygons: concave (a C-shaped 8-gon) ear-clipped, self-crossing (a bowtie quad) fan-split and
# counted, more than 64 corners fan-split unchecked; fxr info says which.
body c-shape.obj 'v 0 0 0\nv 6 0 0\nv 6 2 0\nv 2 2 0\nv 2 4 0\nv 6 4 0\nv 6 6 0\nv 0 6 0\nf 1 2 3 4 5 6 7 8\n'
renders "$in/c-shape.obj" --cull none
run 0 info "$in/c-shape.obj"
check "info: a C-shaped polygon is concave" grep -qF "polygons: 1 of four or more corners: 1 concave (ear-clipped), 0 non-simple" out
clean
body bowtie.obj 'v 0 0 0\nv 4 4 0\nv 4 0 0\nv 0 4 0\nf 1 2 3 4\n'
renders "$in/bowtie.obj" --cull none
run 0 info "$in/bowtie.obj"
check "info: a bowtie is non-simple" grep -qF "0 concave (ear-clipped), 1 non-simple" out
clean
{ for k in $(seq 0 69); do echo "v $((k % 2)) $k 0"; done; printf 'f'; for k in $(seq 1 70); do printf ' %d' "$k"; done; echo; } >"$in/corners70.obj"
renders "$in/corners70.obj" --cull none
run 0 info "$in/corners70.obj"
check "info: a polygon of 70 corners is unchecked" grep -qF "1 of over 64 corners (fan-split)" out
clean
# A mesh converted from STL (each triangle its own vertices) is welded; --no-weld keeps it apart.
awk '$1 == "v" { v[++n] = $0; next } $1 == "f" { print v[$2]; print v[$3]; print v[$4]; print "f -3 -2 -1" }' "$kocka" >"$in/stl.obj"
renders "$in/stl.obj"
renders "$in/stl.obj" --no-weld
run 0 info "$in/stl.obj"
check "info: an unshared mesh is welded" grep -qF "vertices: 8 (welded from 36: no face shared a vertex" out
clean
body no-newline.obj "${tri}f 1 2 3"
renders "$in/no-newline.obj"

# ---- materials and textures ----

textured=$data/models/textured
# The error files of tests/data/models/textured (its README), each a triangle with one fault.
fails 1 "$textured/bad_mtl.mtl:3: malformed number" render "$textured/bad_mtl.obj"
fails 1 "$textured/unknown_material.obj:9: usemtl 'no_such_material': no material library defines it ('numbered_cube.mtl' defines 'numbers')" \
    render "$textured/unknown_material.obj"
fails 1 "$textured/bad_vt_index.obj:8: texture coordinate index (vt) out of range" render "$textured/bad_vt_index.obj"
fails 1 "$textured/missing_mtl.obj:2: cannot read material library $textured/nowhere.mtl: No such file or directory (--textures off renders without it)" \
    render "$textured/missing_mtl.obj"
fails 1 "$textured/missing_texture.mtl:6: cannot read texture $textured/absent.png: No such file or directory (--textures off renders without textures)" \
    render "$textured/missing_texture.obj"
fails 1 "$textured/not_png_texture.mtl:6: cannot read texture $textured/not_a_png.png: not a PNG or binary PPM (P6) image" \
    render "$textured/not_png_texture.obj"
fails 1 "$textured/truncated_texture.mtl:6: cannot read texture $textured/truncated.png: damaged or truncated PNG" \
    render "$textured/truncated_texture.obj"
for command in compare info bake; do  # the same loader: compare and bake stop, info lists what it cannot read
    case $command in
        compare) fails 1 "fxr compare: $textured/missing_texture.mtl:6: cannot read texture" compare "$textured/missing_texture.obj" --size 8x8 ;;
        bake) fails 1 "fxr bake: $textured/missing_texture.mtl:6: cannot read texture" bake "$textured/missing_texture.obj" -o x.hpp ;;
        info)
            run 0 info "$textured/missing_texture.obj"
            check "info: a missing texture listed" grep -qF "  0 $textured/absent.png ($textured/missing_texture.mtl:6): missing" out
            run 0 info "$textured/missing_mtl.obj"
            check "info: a missing library listed" grep -qF "  $textured/nowhere.mtl: missing" out
            clean ;;
    esac
done
# --textures off: no texture file read, the materials' colours; a missing library a note.
renders "$textured/missing_texture.obj" --textures off
renders "$textured/missing_mtl.obj" --textures off
run 0 render "$textured/missing_mtl.obj" --textures off -o img.ppm
check "a missing library with --textures off: a note" grep -qF "read and not used: material library $textured/nowhere.mtl (named on line 2) not found" err
check "its usemtl: a note" grep -qF "1 usemtl lines (a library not found)" err
clean

# MTL statements: each fault named, with its file:line (and the statement, where that says which).
tri_vt='v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\n'
body lib.obj "mtllib lib.mtl\n${tri_vt}usemtl a\nf 1/1 2/2 3/3\n"
mtl_fails() {  # mtl_fails MESSAGE MTL-TEXT: lib.obj with lib.mtl of MTL-TEXT fails with MESSAGE
    body lib.mtl "$2"
    fails 1 "$1" render "$in/lib.obj"
}
mtl_fails "lib.mtl:1: newmtl without a material name" 'newmtl\nKd 1 1 1\n'
mtl_fails "lib.mtl:2: Kd takes one number (grey) or three (r g b): 'Kd 1 1'" 'newmtl a\nKd 1 1\n'
mtl_fails "lib.mtl:2: Ka takes one number (grey) or three (r g b): 'Ka 1 1 1 1'" 'newmtl a\nKa 1 1 1 1\n'
mtl_fails "lib.mtl:3: Ns takes one number: 'Ns'" 'newmtl a\nKd 1\nNs\n'
mtl_fails "lib.mtl:2: Ns takes one number: 'Ns 1 2'" 'newmtl a\nNs 1 2\n'
mtl_fails "lib.mtl:2: map_Kd without a file: 'map_Kd -clamp on'" 'newmtl a\nmap_Kd -clamp on\n'
mtl_fails "lib.mtl:1: Kd before any newmtl (a statement belongs to the material it follows)" 'Kd 1 1 1\nnewmtl a\n'
mtl_fails "lib.mtl:1: illum before any newmtl" 'illum 2\nnewmtl a\n'
mtl_fails "lib.mtl:2: malformed number" 'newmtl a\nKs 0.5 x 0.5\n'
mtl_fails "lib.mtl:4: number out of range" 'newmtl a\nKd 1\n\nKa 1e400\n'
mtl_fails "lib.mtl:3: Kd takes one number (grey) or three (r g b)" 'newmtl a\r\nKd 1\r\nKd 1 1\r\n'  # CRLF counts lines
# Values beyond their range are clamped, said once; the statements read and not used, named.
body lib.mtl 'newmtl a\nKd 2 0.5 -1\nNs 5000\nd 0.5\nillum 2\nfrobnicate 1\nmap_Ks s.png\nPr 0.5\nmap_Kd -bm 2 -s 1 1 alpha.png\n'
base64 -d >"$in/alpha.png" <<<'iVBORw0KGgoAAAANSUhEUgAAAAIAAAACCAYAAABytg0kAAAAFElEQVR42mPkEpFrYGBgYGBigAIACuIAwBxgjiMAAAAASUVORK5CYII='
run 0 render "$in/lib.obj" -o img.ppm
check "clamped material values: a note with file:line" grep -qF "material a's 3 values beyond their range ($in/lib.mtl:1: clamped)" err
check "d, illum, map_Ks, PBR and map options: named" grep -qF "material statements d, illum, map_Ks, Pr/Pm/Ps/Pc (PBR), texture option" err
check "an unknown MTL keyword: counted with its line" grep -qF "1 material lines of unknown keywords (the first $in/lib.mtl:6)" err
clean
# usemtl: without a name, without any library (counted), naming nothing where every library was found.
body lib.mtl 'newmtl a\nnewmtl b c\n'
body usemtl-empty.obj "mtllib lib.mtl\n${tri_vt}usemtl\nf 1 2 3\n"
fails 1 "usemtl-empty.obj:8: usemtl without a material name" render "$in/usemtl-empty.obj"
body usemtl-other.obj "mtllib lib.mtl\n${tri_vt}usemtl d\nf 1 2 3\n"
fails 1 "usemtl-other.obj:8: usemtl 'd': no material library defines it ('lib.mtl' defines 'a', 'b c')" render "$in/usemtl-other.obj"
body usemtl-nolib.obj "${tri_vt}usemtl red\nf 1 2 3\n"
renders "$in/usemtl-nolib.obj"
run 0 render "$in/usemtl-nolib.obj" -o img.ppm
check "usemtl without a library: a note" grep -qF "1 usemtl lines (the file names no material library)" err
# A library and no usemtl: its materials name no face, said (the library is not read).
body nousemtl.obj "mtllib lib.mtl\n${tri}f 1 2 3\n"
run 0 render "$in/nousemtl.obj" -o img.ppm
check "mtllib without usemtl: a note" grep -qF "material library $in/lib.mtl (no usemtl line names its materials)" err
clean

# Texture coordinates, normals and smoothing groups in the OBJ text.
body vt-big.obj "${tri}vt 40000 0\nvt 0 0\nvt 0 1\nf 1/1 2/2 3/3\n"
fails 1 "vt-big.obj:4: texture coordinate out of range (u and v within +-32767): 'vt 40000 0'" render "$in/vt-big.obj"
body vt-none.obj "${tri}vt\nf 1 2 3\n"
fails 1 "vt-none.obj:4: texture coordinate (vt) without one to three numbers (u [v [w]]): 'vt'" render "$in/vt-none.obj"
body vt-four.obj "${tri}vt 1 2 3 4\nf 1 2 3\n"
fails 1 "vt-four.obj:4: texture coordinate (vt) without one to three numbers" render "$in/vt-four.obj"
body vt-edge.obj "${tri}vt 32767 -32767\nvt 0 0\nvt 0 1\nf 1/1 2/2 3/3\n"
renders "$in/vt-edge.obj"
body vn-two.obj "${tri}vn 0 0\nf 1//1 2//1 3//1\n"
fails 1 "vn-two.obj:4: normal (vn) without three numbers (x y z): 'vn 0 0'" render "$in/vn-two.obj" --normals file
renders "$in/vn-two.obj"  # computed normals: the vn lines are not read
fails 1 "smoothing-group-two-squares.obj:21: normal index (vn) out of range" render "$textured/smoothing-group-two-squares.obj" --normals file
renders "$textured/smoothing-group-two-squares.obj"
body s-word.obj "${tri}s x\nf 1 2 3\n"
fails 1 "s-word.obj:4: smoothing group (s) neither a number nor off: 's x'" render "$in/s-word.obj"

# Texture files: beyond 4096 texels a side (PNG and PPM), truncated or damaged PPM, transparency.
texture_fails() {  # texture_fails MESSAGE FILE: a material whose map_Kd is FILE fails with MESSAGE
    body lib.mtl "newmtl a\nmap_Kd $2\n"
    fails 1 "lib.mtl:2: cannot read texture $in/$2: $1" render "$in/lib.obj"
}
base64 -d >"$in/wide.png" <<<'iVBORw0KGgoAAAANSUhEUgAAEAEAAAABCAIAAAA+gZcVAAAAKElEQVR42u3BoQEAAAgDIK3mZf8/0zcMQE+2AAAAAAAAAAAAAACA9w6hEQA+n3tv6QAAAABJRU5ErkJggg=='
texture_fails "4097x1 texels: a texture has 1 to 4096 a side" wide.png
{ printf 'P6\n1 4097\n255\n'; head -c 12291 /dev/zero; } >"$in/tall.ppm"
texture_fails "1x4097 texels: a texture has 1 to 4096 a side" tall.ppm
{ printf 'P6\n4 4\n255\n'; head -c 20 /dev/zero; } >"$in/short.ppm"
texture_fails "truncated PPM (20 of 48 bytes of texels)" short.ppm
printf 'P6\n4 x\n255\n' >"$in/header.ppm"
texture_fails "damaged PPM header" header.ppm
printf 'P6\n4 4\n0\n' >"$in/maxval.ppm"
texture_fails "damaged PPM header (maxval 0)" maxval.ppm
printf 'P3\n1 1\n255\n1 2 3\n' >"$in/ascii.ppm"
texture_fails "not a PNG or binary PPM (P6) image" ascii.ppm
: >"$in/empty.png"
texture_fails "not a PNG or binary PPM (P6) image" empty.png
base64 -d >"$in/alpha.png" <<<'iVBORw0KGgoAAAANSUhEUgAAAAIAAAACCAYAAABytg0kAAAAFElEQVR42mPkEpFrYGBgYGBigAIACuIAwBxgjiMAAAAASUVORK5CYII='
body lib.mtl 'newmtl a\nmap_Kd alpha.png\n'
renders "$in/lib.obj"
run 0 render "$in/lib.obj" -o img.ppm
check "a transparent texture: drawn opaque, said so" grep -qF "the transparency of texture $in/alpha.png (drawn opaque)" err
clean
fails 1 "fxr render: --texture: cannot read texture $in/absent.png: No such file or directory" render "$textured/tiny_texture.obj" --texture "$in/absent.png"
run 0 render "$textured/three_materials.obj" --texture "$in/alpha.png" -o img.ppm
check "--texture on a body without vt: a note" grep -qF "three_materials.obj has no texture coordinates, vt)" err
clean

# ---- the model's path ----

body tri.obj "${tri}f 1 2 3\n"
fails 1 "missing.obj: No such file or directory" render "$in/missing.obj"
body locked.obj "${tri}f 1 2 3\n"
chmod 000 "$in/locked.obj"
if [ "$(id -u)" -eq 0 ]; then
    echo "NOTE: running as root, where chmod 000 does not stop reading: the chmod 000 model renders"
    renders "$in/locked.obj"
else
    fails 1 "locked.obj: Permission denied" render "$in/locked.obj"
fi
chmod 644 "$in/locked.obj"
touch "$in/afile"
fails 1 "afile/x.obj: Not a directory" render "$in/afile/x.obj"
if [ -r /proc/self/mem ]; then  # Linux: open and fstat succeed, read fails with EIO
    fails 1 "/proc/self/mem: Input/output error" render /proc/self/mem
fi
mkdir "$in/adir.obj"
fails 1 "adir.obj: not a regular file" render "$in/adir.obj"
fails 1 "/dev/null: not a regular file" render /dev/null
mkfifo "$in/fifo.obj"
run_timeout=10 fails 1 "fifo.obj: not a regular file" render "$in/fifo.obj"
fails 1 "$(repeat 300 n).obj: File name too long" render "$in/$(repeat 300 n).obj"
usage "more than one model given: $in/tri.obj" render "$in/tri.obj" "$in/tri.obj"
usage "more than one model given: $in/b.obj" render "$in/tri.obj" "$in/b.obj"

# ---- the output's path ----

fails 1 "cannot write nodir/x.ppm: cannot create a file in nodir: No such file or directory" render "$in/tri.obj" -o nodir/x.ppm
# Said before the work: a turntable of minutes into a missing directory stops at once.
run_timeout=10 fails 1 "cannot write nodir/t.gif: cannot create a file in nodir: No such file or directory" render --turntable 3600 --size 4096x4096 -o nodir/t.gif
mkdir outdir.ppm
run 1 render "$in/tri.obj" -o outdir.ppm
check "a directory as output reported" grep -qF "cannot write outdir.ppm: not a regular file" err
check "a directory as output: no file beside it" no_files_but outdir.ppm
check "a directory as output: nothing inside it" test -z "$(ls -A outdir.ppm)"
clean
# The format by the name, in any case; any other name is refused before anything is read.
usage "bad value for -o: 'x.jpg' (an image name ending in .ppm, .png or .gif)" render "$in/tri.obj" -o x.jpg
usage "bad value for -o: 'noext' (an image name ending in .ppm, .png or .gif)" render "$in/tri.obj" -o noext
for frames in 1 3601 x ''; do
    usage "bad value for --turntable: '$frames' (2..3600 frames)" render "$in/tri.obj" --turntable "$frames" -o x.gif
done
usage "a .gif output is an animation: it needs --turntable N" render "$in/tri.obj" -o x.gif
usage "--turntable writes an animated GIF: the output must end in .gif" render "$in/tri.obj" --turntable 3 -o x.png
usage "--png is for a still image, not --turntable" render "$in/tri.obj" --turntable 3 -o x.gif --png
usage "--stats is for a still image, not --turntable" render --scene "$in/any.scene" --stats --turntable 3 -o x.gif
usage "--turntable writes colour frames, not --pixels gray4" render "$in/tri.obj" --turntable 3 -o x.gif --pixels gray4
usage "bad value for --diff: 'h.bmp' (an image name ending in .ppm or .png)" compare --size 16x16 --diff h.bmp
run 0 render "$in/tri.obj" -o UP.PNG
check "-o UP.PNG writes PNG" png_ok UP.PNG 240 240
clean
run 0 render "$in/tri.obj" -o UP.PPM --png
check "-o UP.PPM writes PPM" ppm_ok UP.PPM 240 240
check "-o UP.PPM --png writes UP.png beside it" png_ok UP.png 240 240
clean
# Never over an input, whatever the name (a hard link, ./): the input is left as it was.
cp "$in/tri.obj" model.png
cp model.png kept.obj
ln model.png linked.ppm
run 2 render model.png -o ./model.png
check "-o the model refused" grep -qF "fxr render: refusing to write ./model.png: it is the model model.png" err
run 2 render model.png -o linked.ppm
check "-o a hard link of the model refused" grep -qF "refusing to write linked.ppm: it is the model model.png" err
run 2 render model.png -o model.ppm --png
check "--png beside over the model refused" grep -qF "refusing to write model.png: it is the model model.png" err
run 2 compare model.png --size 16x16 --diff model.png
check "compare --diff over the model refused" grep -qF "fxr compare: refusing to write model.png: it is the model model.png" err
run 2 bake model.png -o model.png
check "bake -o over the model refused" grep -qF "fxr bake: refusing to write model.png: it is the model model.png" err
printf 'body model.png\n' >scene.ppm
run 2 render --scene scene.ppm -o scene.ppm
check "-o over the scene file refused" grep -qF "refusing to write scene.ppm: it is the scene file scene.ppm" err
run 2 render --scene scene.ppm -o model.png
check "-o over a body of the scene refused" grep -qF "refusing to write model.png: it is the model model.png" err
check "the inputs are left as they were" cmp -s model.png kept.obj
check "nothing written over the inputs" no_files_but model.png kept.obj linked.ppm scene.ppm
clean
# A directory that takes no new file (/proc): said so, not "No such file".
if [ -f /proc/version ]; then
    run 1 render "$in/tri.obj" -o /proc/version.ppm
    check "-o in /proc: the directory named" grep -qF "cannot write /proc/version.ppm: cannot create a file in /proc: " err
    clean
fi
touch afile
run 1 render "$in/tri.obj" -o afile/x.ppm
check "output under a file reported" grep -qF "cannot write afile/x.ppm: cannot create a file in afile: Not a directory" err
check "output under a file: nothing left" no_files_but afile
clean
run 1 compare --size 16x16 --diff nodir/h.ppm
check "compare: a map in a missing directory reported" grep -qF "cannot write nodir/h.ppm: cannot create a file in nodir: No such file or directory" err
check "compare: nothing on stdout" test ! -s out
check "compare: nothing left" no_files_but
mkdir h.png
run 1 compare --size 16x16 --diff h.png
check "compare: a directory as the map reported" grep -qF "cannot write h.png: not a regular file" err
check "compare: a directory as the map: nothing left" no_files_but h.png
check "compare: a directory as the map: nothing inside it" test -z "$(ls -A h.png)"
clean
# A file size limit (SIGXFSZ ignored, so write() fails with EFBIG): the temporary file is removed.
(trap '' XFSZ && ulimit -f 16 && exec "$fxr" render --size 240x240 -o big.ppm) >out 2>err
check "a write that fails midway exits 1" test $? -eq 1
check "a write that fails midway reported" grep -qF "cannot write big.ppm: File too large" err
check "a write that fails midway leaves no file (found: $(ls -A | tr '\n' ' '))" no_files_but
clean
echo keep >kept.ppm
ln -s kept.ppm link.ppm
run 0 render "$in/tri.obj" -o link.ppm
check "-o SYMLINK replaces the link by the image" test ! -L link.ppm
check "-o SYMLINK writes a whole image" ppm_ok link.ppm 240 240
check "-o SYMLINK leaves the file it pointed to" test "$(cat kept.ppm)" = keep
clean
# Permissions: a new file as open(..., 0666) under the umask; a replaced file keeps its own.
for mask in 077 022 002; do
    (umask "$mask" && exec "$fxr" render "$in/tri.obj" -o "u$mask.ppm" --png) >out 2>err
    expected=$(printf '%o' $((0666 & ~8#$mask)))
    check "umask $mask: the image is $expected (got $(stat -c %a "u$mask.ppm"))" test "$(stat -c %a "u$mask.ppm")" = "$expected"
    check "umask $mask: the PNG beside it is $expected" test "$(stat -c %a "u$mask.png")" = "$expected"
done
echo old >private.ppm
chmod 600 private.ppm
(umask 022 && exec "$fxr" render "$in/tri.obj" -o private.ppm) >out 2>err
check "a replaced 0600 image stays 0600 (got $(stat -c %a private.ppm))" test "$(stat -c %a private.ppm)" = 600
check "and is the new image" ppm_ok private.ppm 240 240
(umask 077 && exec "$fxr" bake "$in/tri.obj" -o private.h) >out 2>err
check "bake under umask 077: the header is 600" test "$(stat -c %a private.h)" = 600
clean
mkfifo fifo.ppm
run 1 render "$in/tri.obj" -o fifo.ppm
check "-o FIFO refused" grep -qF "fifo.ppm: not a regular file" err
check "-o FIFO is still a FIFO" test -p fifo.ppm
check "-o FIFO: nothing else left" no_files_but fifo.ppm
clean
mkdir x.png
run 1 render "$in/tri.obj" -o x.ppm --png
check "--png beside, unwritable: reported" grep -qF "cannot write x.png: not a regular file" err
check "--png beside, unwritable: the PPM is not left either" no_files_but x.png
clean
name=$(repeat 251 l).ppm  # 255 bytes, the longest name the file system takes
run 0 render "$in/tri.obj" -o "$name"
check "a 255-byte output name is written" ppm_ok "$name" 240 240
check "a 255-byte output name: nothing else" no_files_but "$name"
clean
usage "bad value for -o: ''" render "$in/tri.obj" -o ''
if [ -c /dev/full ]; then
    timeout 60 "$fxr" compare --size 16x16 >/dev/full 2>err
    check "compare >/dev/full exits 1" test $? -eq 1
    check "compare >/dev/full says so" grep -q "fxr compare: " err
    # A report that cannot be written fails the run, and its files are not left behind.
    clean
    timeout 60 "$fxr" render "$in/tri.obj" -o o.ppm --png >/dev/full 2>err
    check "render >/dev/full exits 1 (got $?)" grep -qF "fxr render: cannot write to standard output (no image written)" err
    check "render >/dev/full leaves no image nor temporary" no_files_but
    timeout 60 "$fxr" bake "$in/tri.obj" -o tri.hpp >/dev/full 2>err
    check "bake >/dev/full leaves no header" grep -qF "fxr bake: cannot write to standard output (no header written)" err
    check "bake >/dev/full: nothing left" no_files_but
    timeout 60 "$fxr" compare --size 16x16 --diff d.ppm >/dev/full 2>err
    check "compare --diff >/dev/full leaves no picture" grep -qF "fxr compare: cannot write to standard output (no picture written)" err
    check "compare --diff >/dev/full: nothing left" no_files_but
    clean
fi
# A closed pipe (SIGPIPE ignored): the report (2,000 lines, more than a pipe holds) fails and no
# file is left, where the signal used to end the run with the image (or a temporary) left behind.
timeout 60 "$fxr" render "$in/tri.obj" --turntable 2000 --size 8x8 -o t.gif 2>err | head -c1 >/dev/null
status=${PIPESTATUS[0]}
check "turntable into a closed pipe exits 1 (got $status)" test "$status" -eq 1
check "turntable into a closed pipe: said" grep -qF "fxr render: cannot write to standard output (no image written)" err
check "turntable into a closed pipe: no GIF, no temporary" no_files_but
clean
# Long work: progress on a terminal's stderr (script(1) gives the run a terminal), none into a file;
# Ctrl-C (SIGINT) or SIGTERM stops it at the next step, exit 130, nothing written.
script -qec "$fxr render $in/tri.obj --turntable 20 --size 32x32 -o t.gif" /dev/null >tty.out 2>&1
check "turntable on a terminal: its progress (got: $(tr '\r' '\n' <tty.out | tail -n 3 | head -c 300))" grep -qF "fxr render: frame 20 of 20, " tty.out
rm -f tty.out t.gif
run 0 render "$in/tri.obj" --turntable 20 --size 32x32 -o t.gif
check "turntable into a file: no progress" not grep -q " of 20" err
clean
for signal in INT TERM; do
    "$fxr" render "$in/tri.obj" --turntable 3600 --size 256x256 -o t.gif >out 2>err &
    pid=$!
    sleep 1
    kill -"$signal" "$pid"
    wait "$pid"
    status=$?
    check "turntable stopped by SIG$signal: exit 130 (got $status)" test "$status" -eq 130
    check "turntable stopped by SIG$signal: said" grep -qE "^fxr render: stopped by signal after [0-9]+ of 3600 frames; nothing written$" err
    check "turntable stopped by SIG$signal: no GIF, no temporary" no_files_but
    clean
done
# fxr compare on a terminal: the JSON indented and a word on max_abs_err; into a pipe one line.
script -qec "$fxr compare $in/tri.obj --size 16x16" /dev/null >tty.out 2>&1
check "compare on a terminal: the JSON indented" grep -q '^  "model": ' tty.out
check "compare on a terminal: max_abs_err explained" grep -qF "max_abs_err counts every pixel both cover, edges included" tty.out
run 0 compare "$in/tri.obj" --size 16x16
check "compare into a file: one line" test "$(wc -l <out)" -eq 1
check "compare into a file: no note" not grep -q "max_abs_err counts" err
clean
"$fxr" compare "$in/tri.obj" --grid 1024 --size 256x256 >out 2>err &
pid=$!
sleep 1
kill -INT "$pid"
wait "$pid"
status=$?
check "compare --grid stopped by SIGINT: exit 130 (got $status)" test "$status" -eq 130
check "compare --grid stopped: said, no JSON" grep -qE "^fxr compare: stopped by signal after [0-9]+ of [0-9]+ eyes; nothing written$" err
check "compare --grid stopped: no JSON" test ! -s out
clean

# ---- the scene ----

# A camera the core refuses (bad_camera): the one of its two causes this camera has, and an --up
# that serves where the eye looks straight down or up.
at="cannot render: the eye equals the view point (--eye, --target)"
fails 1 "fxr render: <built-in cow>: $at" render --eye 0,0,0
fails 1 "tri.obj: $at" render "$in/tri.obj" --eye 1,2,3 --target 1,2,3
fails 1 "cannot render: the view-up 0,1,0 is parallel to the view direction (a view from above: --up 0,0,-1)" render --eye 0,5,0
fails 1 "cannot render: the view-up 0,-3,0 is parallel to the view direction (a view from above: --up 0,0,-1)" render --eye 0,5,0 --up 0,-3,0
fails 1 "cannot render: the view-up 0,1,0 is parallel to the view direction (a view from below: --up 0,0,1)" render --eye 0,-5,0
fails 1 "cannot render: the view-up 2,1.5,3 is parallel to the view direction (another --up, not along the line from the eye to the view point)" render --up 2,1.5,3
fails 1 "cannot render: the view-up is zero (--up)" render --up 0,0,0
fails 1 "fxr compare: <built-in cow>: $at" compare --size 16x16 --eye 0,0,0 --diff h.ppm
renders --eye 0,5,0 --up 0,0,-1
renders --eye 0,-5,0 --up 0,0,1
renders --eye 0,5,0 --up 0.02,1,0
for cull in scene screen none; do
    renders "$kocka" --eye 0,0,0.5 --cull "$cull"
done
renders "$kocka" --eye 0,0,0 --target 0,0,1 --cull none --mode flat
for mode in wire flat gouraud; do
    renders "$in/tri.obj" --light -1,-1,0 --mode "$mode"    # the light at a vertex
    renders "$in/tri.obj" --light 1,1,3 --eye 1,1,3 --mode "$mode"  # the light at the eye
done
renders --light 0,0,0
renders --light 2,1.5,3  # the light at the default eye
renders --eye 1024,1024,1024 --target -1024,-1024,-1024
renders --eye 200,150,300
renders "$kocka" --eye 1,1,3
renders "$kocka" --eye 1,1,3 --window 1.5
for half in 0 -1 2000; do
    usage "bad value for --window: '$half' (HALF: a size above 0, up to 1024)" render --window "$half"
done
renders --eye 0,0,0.00002
renders --ambient 255,1 --diffuse 255,1
renders --ambient 0,0 --diffuse 0,0
renders --fov 179.99
# raw Q16.16 fov 1: half of it is 0, sin 0. Either refused or rendered, but not a crash.
timeout 60 "$fxr" render --fov 0.00002 -o img.ppm >out 2>err
status=$?
check "--fov 0.00002: exit 0, 1 or 2 (got $status)" test "$status" -le 2
check "--fov 0.00002: no sanitizer report ($(head -c 200 err))" not grep -qE 'runtime error|AddressSanitizer' err
check "--fov 0.00002: a message when it fails" test "$status" -eq 0 -o -n "$(grep 'fxr render: ' err)"
clean
for args in "--fov 0.001 --eye -1024,0,0 --target -1024,0,1" \
            "--fov 0.1 --size 4096x4096 --eye -1024,-1024,0 --target -1024,-1024,-1024"; do
    # shellcheck disable=SC2086
    timeout 60 "$fxr" render $args -o img.ppm >out 2>err
    status=$?
    check "render $args: exit 0, 1 or 2 (got $status)" test "$status" -le 2
    check "render $args: no sanitizer report ($(head -c 200 err))" not grep -qE 'runtime error|AddressSanitizer' err
    clean
done

# ---- the frame size ----

for size in 0x0 0x240 240x0 4097x10 10x4097 99999999999x1 -1x10; do
    usage "bad value for --size: '$size' (WxH, each 1..4096)" render --size "$size"
done
for size in 240 10x x10 1x1x1 +5x5 " 5x5" ""; do
    usage "bad value for --size: '$size'" render --size "$size"
done
run 0 render --size 1x1 -o one.ppm
check "1x1 renders" ppm_ok one.ppm 1 1
clean
run 0 render --size 4096x4096 -o big.png
check "4096x4096 renders" png_ok big.png 4096 4096
check "4096x4096 writes only big.png" no_files_but big.png
clean
run 0 render --size 4096x1 -o wide.ppm
check "4096x1 renders" ppm_ok wide.ppm 4096 1
clean

# ---- the options of fxr render ----

for mode in shiny FLAT ''; do usage "bad value for --mode: '$mode' (wire, flat, gouraud or phong)" render --mode "$mode"; done
for cull in sometimes Scene ''; do usage "bad value for --cull: '$cull' (scene, screen or none)" render --cull "$cull"; done
for option in --eye --target --up --light --sun; do
    case $option in
        --light) expected="X,Y,Z within +-1024, optionally :RRGGBB" ;;
        --sun) expected="X,Y,Z within +-1024, optionally :RRGGBB; not 0,0,0" ;;
        *) expected="X,Y,Z within +-1024" ;;
    esac
    for value in 1,2 1,2,3,4 1,2,x 1,,2 "1, 2, 3" 1025,0,0 -1024.00001,0,0 1e4,0,0 nan,0,0 ''; do
        usage "bad value for $option: '$value' ($expected)" render "$option" "$value"
    done
    renders "$option" 1024,-1024,0.5
done
# Light colours, the number of lights, the model's coefficients and policies.
for value in 1,2,3: 1,2,3:12345 1,2,3:gggggg 1,2,3:ff0000:1 :ff0000; do
    usage "bad value for --light: '$value' (X,Y,Z within +-1024, optionally :RRGGBB)" render --light "$value"
done
usage "bad value for --sun: '0,0,0' (X,Y,Z within +-1024, optionally :RRGGBB; not 0,0,0)" render --sun 0,0,0
renders --light 1,2,3:ff8040 --sun 0,1,0:4080ff --mode phong
eight=(); for k in 1 2 3 4 5 6 7 8; do eight+=(--light "$k,1,1"); done
renders "${eight[@]}"
usage "at most 8 lights (--light, --sun)" render "${eight[@]}" --sun 0,1,0
for value in -0.1,8 1.00001,8 0.5,-1 0.5,1025 0.5,8.5 0.5 ''; do
    usage "bad value for --specular: '$value' (KS,N: a coefficient 0-1 and an integer 0-1024)" render --specular "$value"
done
renders --specular 1,1024 --mode phong
for value in -1 1024.00001 x ''; do usage "bad value for --distance: '$value' (K: a distance 0-1024)" render --distance "$value"; done
renders --distance 0
for value in Clamp frame_max ''; do usage "bad value for --range: '$value' (clamp or frame-max)" render --range "$value"; done
renders --range frame-max --rgb
for value in 0 -1 180 1e3 90x nan 1e-400 0.000001 ''; do
    usage "bad value for --fov: '$value' (degrees, 0.0625 up to 180)" render --fov "$value"
done
for option in --ambient --diffuse; do
    for value in 256,0.5 -1,0.5 1.5,0.5 100,-0.1 100,1.00001 100 100,0.5,1 0x10,0.5 ''; do
        usage "bad value for $option: '$value' (LEVEL,K: an integer 0-255 and a coefficient 0-1)" render "$option" "$value"
    done
done
for option in --color --background; do
    for value in 12345 1234567 gggggg -12345 +12345 '##12345' 0x1234 ' 12345' ''; do
        usage "bad value for $option: '$value' (RRGGBB in hexadecimal)" render "$option" "$value"
    done
    renders "$option" '#abcdef'
    renders "$option" FFFFFF
done
for value in gray5 Gray4 ''; do usage "bad value for --pixels: '$value' (rgb565, gray4 or gray4-bayer)" render --pixels "$value"; done
usage "--pixels gray4 needs an even width (two pixels a byte)" render --pixels gray4-bayer --size 33x16
usage "--pixels gray4 renders a model, not a --scene" render --pixels gray4 --scene "$data/scenes/four.scene"
renders --pixels gray4 --orbit -725.5
for value in north 1,2 99999 -32768 32767.99 3600.0001 -3600.0001 ''; do usage "bad value for --orbit: '$value' (degrees, -3600 to 3600)" render --orbit "$value"; done
renders --pixels gray4 --orbit -3600
renders --pixels gray4 --orbit 3600
usage "--orbit turns a model's eye, not a --scene's" render --orbit 5 --scene "$data/scenes/four.scene"
for option in -o --output --size --mode --cull --eye --target --up --fov --light --sun --ambient --diffuse --specular --distance --range --color --background --pixels --orbit; do
    usage "option $option needs a value" render "$option"
done
usage "unknown option --bogus" render --bogus 1
usage "unknown option -x" render -x 1
usage "unknown option --bogus" render --bogus
usage "unknown option --bogus" compare --bogus

# ---- the command line ----

fails 2 "fxr: unknown command 'rendr' (did you mean render?)" rendr
fails 2 "fxr: unknown command 'comapre' (did you mean compare?)" comapre
fails 2 "fxr: unknown command 'frobnicate'" frobnicate
check "nothing near frobnicate: no suggestion" not grep -q "did you mean" err
usage "unknown option --mdoe (did you mean --mode?)" render --mdoe flat
usage "unknown option --sise (did you mean --size?)" render --sise 64x48
usage "unknown option -size (did you mean --size?)" render -size 64x48
usage "bad value for --size: ''" render --size=
usage "option --rgb takes no value" render --rgb=yes
usage "option --help takes no value" render --help=1
usage "unknown option -o=x.ppm" render -o=x.ppm
fails 2 "fxr: unknown command 'rendr' (did you mean render?)" help rendr
usage "one command at most" help render info

# ---- the options of fxr compare ----

for grid in 0 2000 1025 x -1 1.5 ''; do
    usage "bad value for --grid: '$grid' (a count, 1..1024)" compare --grid "$grid"
done
for diff in heat.bmp heat heat.ppm.txt .png/heat ''; do
    usage "bad value for --diff: '$diff' (an image name ending in .ppm or .png)" compare --diff "$diff"
done
usage "option --grid needs a value" compare --grid
usage "option --diff needs a value" compare --diff
usage "option -o is not for fxr compare: it writes no frame (see --diff)" compare -o x.ppm
usage "option --png is not for fxr compare: it writes no frame (see --diff)" compare --png
usage "bad value for --size: '4097x10'" compare --size 4097x10 --diff h.ppm
usage "more than one model given: $in/b.obj" compare "$in/tri.obj" "$in/b.obj"
fails 1 "index-past.obj:5: face index out of range" compare "$in/index-past.obj" --diff h.ppm
fails 1 "missing.obj: No such file or directory" compare "$in/missing.obj" --diff h.ppm
run 0 compare --size 8x8 --grid 1024
check "compare --grid 1024 (the largest) runs" grep -q '"positions":1024' out
clean
usage "bad value for --reference: 'vulkan' (float or opengl)" compare --reference vulkan
if "$fxr" compare --reference opengl --size 1x1 >/dev/null 2>&1; then  # a build with OSMesa and GLU
    fails 2 "fxr compare: --reference opengl compares wire, flat and gouraud: fixed-function OpenGL lights vertices, not each pixel (phong)" \
        compare --reference opengl --mode phong --diff h.ppm
    fails 2 "fxr compare: --reference opengl takes the lab's camera or --fov's, not --ortho" compare --reference opengl --ortho 0.5 --diff h.ppm
    fails 2 "fxr compare: --reference opengl draws no textures" compare "$data/models/textured/checker_plane.obj" --reference opengl --diff h.ppm
    # OSMesa or GLU missing at run time (FXR_LOAD_OSMESA, FXR_LOAD_GLU name a file that is not there).
    missing="cannot load libfxr-missing.so.0 (install %s): cannot open shared object file: No such file or directory"
    printf -v message "fxr compare: --reference opengl: $missing" libosmesa6
    FXR_LOAD_OSMESA=libfxr-missing.so.0 fails 1 "$message" compare --reference opengl --diff h.ppm
    printf -v message "fxr compare: --reference opengl: $missing" libglu1-mesa
    FXR_LOAD_GLU=libfxr-missing.so.0 fails 1 "$message" compare --reference opengl --diff h.ppm
else
    fails 1 "fxr compare: --reference opengl: this build has no OpenGL reference" compare --reference opengl --diff h.ppm
fi

# ---- --winding and fxr info ----

for value in sideways Repair ''; do
    usage "bad value for --winding: '$value' (repair or trust)" render --winding "$value"
    usage "bad value for --winding: '$value' (repair or trust)" compare --winding "$value"
done
usage "option --winding needs a value" render --winding
usage "unknown option --bogus" info --bogus
usage "unknown option --winding" info "$in/tri.obj" --winding trust
usage "more than one model given: $in/b.obj" info "$in/tri.obj" "$in/b.obj"
fails 1 "fxr info: $in/index-past.obj:5: face index out of range" info "$in/index-past.obj"
fails 1 "fxr info: $in/number.obj:4: malformed number" info "$in/number.obj"
fails 1 "missing.obj: No such file or directory" info "$in/missing.obj"
fails 1 "adir.obj: not a regular file" info "$in/adir.obj"
fails 1 "point.obj: all vertices are at one point (zero extent)" info "$in/point.obj"
fails 1 "nofaces.obj: no faces" info "$in/nofaces.obj" --json
run 0 info "$in/degenerate.obj"
check "info: degenerate faces counted" grep -qF "degenerate faces: 2 repeated index, 1 zero area" out
run 0 info "$in/segment.obj" --json
check "info: a closed part of zero volume" grep -qF '"closed":true,"orientable":true,"volume":"zero"' out
clean

finish
