#!/usr/bin/env bash
# The examples as a user runs them: each writes the frame the CLI writes for the same scene (the
# smallest and the banded one the default scene of the teapot, white on black; obj_text its own
# scene, which it names as an fxr render command line), the custom target a 128x64 4-bit PGM, and
# a bad file gets file:line and exit 1. examples/smallest/teapot.hpp is what `fxr bake` writes now.
# Usage: examples_test.sh FXR EXAMPLES_BIN_DIR SOURCE_DIR
set -u
fxr=$1
bin=$2
source_dir=$3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# shellcheck source=../support/cli_checks.sh
source "$(dirname "$0")/../support/cli_checks.sh"  # check, not, finish
teapot=$source_dir/tests/data/models/real/teapot.obj

# The same defaults everywhere: a Scene{} and a target of defaults give fxr render's frame of no options.
"$fxr" render "$teapot" -o "$work/teapot.ppm" >/dev/null
"$bin/example_smallest" >"$work/smallest.ppm"
check "smallest exits 0" test $? -eq 0
check "smallest is fxr render's frame" cmp -s "$work/smallest.ppm" "$work/teapot.ppm"
"$bin/example_bands" >"$work/bands.ppm" 2>"$work/bands.err"
check "bands exits 0" test $? -eq 0
check "bands is the whole frame" cmp -s "$work/bands.ppm" "$work/teapot.ppm"
check "bands reports its buffers" grep -q "15360 bytes of band buffers" "$work/bands.err"

"$bin/example_obj_text" "$teapot" "$work/obj_text.ppm"
check "obj_text exits 0" test $? -eq 0
"$fxr" render "$teapot" --size 320x240 --eye 0.9,1.2,2.6 --fov 40 --mode phong --light -2,3,4:ffdcb4 \
    --sun 1,0.2,-0.5:3c5aff --ambient 255,0.1 --specular 0.5,32 --color ffffff --background 181c18 \
    -o "$work/obj_text_cli.ppm" >/dev/null
check "obj_text is the frame of its fxr render command line" cmp -s "$work/obj_text.ppm" "$work/obj_text_cli.ppm"
printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf 1 2 x\n' >"$work/bad.obj"
"$bin/example_obj_text" "$work/bad.obj" "$work/none.ppm" 2>"$work/bad.err"
check "obj_text refuses a bad file with exit 1" test $? -eq 1
check "obj_text names file:line" grep -q "bad.obj:5: " "$work/bad.err"
check "obj_text writes nothing for a bad file" test ! -e "$work/none.ppm"
"$bin/example_obj_text" "$work/no-such.obj" "$work/none.ppm" 2>"$work/missing.err"
check "obj_text refuses a missing file" grep -q "cannot read" "$work/missing.err"

"$bin/example_custom_target" "$work/mono.pgm"
check "custom_target exits 0" test $? -eq 0
check "custom_target writes a 128x64 PGM" test "$(head -c 14 "$work/mono.pgm" | tr '\n' ' ')" = "P5 128 64 255 "
check "custom_target's PGM holds every pixel" test "$(stat -c %s "$work/mono.pgm")" -eq $((14 + 128 * 64))
check "custom_target draws the teapot" test "$(tail -c 8192 "$work/mono.pgm" | tr -d '\0' | wc -c)" -gt 300

(cd "$source_dir" && "$fxr" bake tests/data/models/real/teapot.obj -o "$work/teapot.hpp" --name teapot >/dev/null)
check "examples/smallest/teapot.hpp is fxr bake's" cmp -s "$work/teapot.hpp" "$source_dir/examples/smallest/teapot.hpp"

finish || exit 1
echo "examples OK"
