#!/usr/bin/env bash
# fxr render --scene as a user runs it: scene files, their errors with file:line, exit codes, and no
# file half-written. Usage: scene_cli_test.sh PATH/TO/fxr TEST_DATA_DIR
set -u
# shellcheck source=support/cli_checks.sh
source "$(dirname "$0")/support/cli_checks.sh"
start "$1" "$2"
cd "$work" || exit 1
scenes=$data/scenes

run 0 render --help
check "render --help shows --scene" grep -q -- "--scene FILE" out

# A scene, its counts, and the same frame in bands (and from another directory: paths are the file's).
run 0 render --scene "$scenes/four.scene" -o four.ppm
check "scene: the PPM only" no_files_but four.ppm
check "scene: PPM header 240x240" test "$(head -c 15 four.ppm | tr '\n' ' ')" = "P6 240 240 255 "
check "scene: bodies and faces reported" grep -q "four.scene (4 bodies), 240x240, 6898 faces: 0 skipped" out
run 0 render --scene "$scenes/four.scene" -o bands.ppm --band-rows 16
check "scene in 16-row bands: the same image" cmp -s four.ppm bands.ppm
check "scene in bands: passes reported" grep -qE "^bands: [0-9]+ body-band passes drawn, [1-9][0-9]* skipped" out
(cd "$scenes" && "$fxr" render --scene four.scene -o "$work/here.ppm" >/dev/null 2>&1)
check "scene from its own directory: the same image" cmp -s four.ppm here.ppm
rm -f four.ppm bands.ppm here.ppm

# The ring from inside: bodies behind the eye and beside the view are skipped; --stats counts writes.
run 0 render --scene "$scenes/ring.scene" --eye 0,0.25,0 --target 1.2,0,0 --fov 70 --mode flat -o ring.png --stats
check "ring: PNG by extension" test "$(head -c 8 ring.png | od -An -tx1 | tr -d ' \n')" = 89504e470d0a1a0a
check "ring: bodies skipped" grep -qE "8196 skipped \(5 bodies outside the view, [0-9]+ vertices not projected\)" out
check "ring: --stats prints the pixel writes" grep -qE "^pixel writes: [0-9]+ nearest first" out
run 0 render --scene "$scenes/four.scene" -o four.png --stats
check "four: nearest first overwrites nothing" grep -qE "^pixel writes: [0-9]+ nearest first, 0 of them overwritten" out
rm -f ring.png four.png

# Bad usage: exit 2, a message, no file.
for args in "--scene" "--stats" "--scene a.scene --scene b.scene" "--scene $scenes/four.scene $data/models/fer/kocka.obj" \
            "--scene $scenes/four.scene --range frame-max" "--scene $scenes/four.scene --mode shiny"; do
    # shellcheck disable=SC2086
    run 2 render $args
    check "usage error for '$args' leaves no file" no_files_but
    check "usage error for '$args' says why" grep -q "fxr render:" err
    check "usage error for '$args' prints nothing on stdout" test ! -s out
done
# RGB lighting: each body's colour tints its own coefficients (a material of its own).
run 0 render --scene "$scenes/four.scene" --light -2,4,5:ffd0a0 -o rgb.ppm
check "a scene under coloured lights renders" test -s rgb.ppm
rm -f rgb.ppm
run 2 render --scene "$scenes/four.scene" "$data/models/fer/kocka.obj"
check "a model beside --scene named" grep -q "a model and --scene given" err

# Scene files with errors: exit 1, FILE:LINE: message, no file.
kocka=$data/models/fer/kocka.obj
scene_error() {  # scene_error TEXT EXPECTED_MESSAGE [OTHER FILES IN THE DIRECTORY]
    printf '%b' "$1" >bad.scene
    run 1 render --scene bad.scene -o out.ppm
    check "scene '$1' reported as '$2'" grep -qF "fxr render: $2" err
    check "scene '$1' leaves no image" no_files_but bad.scene "${@:3}"
    check "scene '$1' prints nothing on stdout" test ! -s out
}
scene_error "body $kocka\nsphere x.obj\n" "bad.scene:2: unknown statement 'sphere'"
scene_error "# only a comment\n" "bad.scene: no body in the scene"
scene_error "body $kocka scale 0\n" "bad.scene:1: bad value for scale: '0'"
scene_error "body $kocka at 1,2\n" "bad.scene:1: bad value for at: '1,2'"
scene_error "body $kocka color blue\n" "bad.scene:1: bad value for color: 'blue'"
scene_error "body $kocka scale 1 scale 2\n" "bad.scene:1: scale given twice"
scene_error "body $kocka tilt 2\n" "bad.scene:1: unknown setting 'tilt'"
scene_error "\n\nbody missing.obj\n" "bad.scene:3: missing.obj"
printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n' >broken.obj
scene_error "body $kocka\nbody broken.obj\n" "bad.scene:2: broken.obj:4: face index out of range" broken.obj
rm -f broken.obj
scene_error "body $kocka scale 1024 at 1024,0,0\n" "bad.scene:1: the body reaches beyond +-1024 units"
scene_error "body $kocka at -1000,0,0\nbody $kocka at 1000,1000,0\n" "bad.scene: the bodies lie too far apart or are too large: the sphere about them (which sets the depth range) has a radius of 1119.4 units, at most 1024 (smaller scales, or the bodies nearer each other)"
scene_error "body $kocka scale 1024\n" "bad.scene: the body is too large: the sphere about it (which sets the depth range) has a radius of 1773.7 units, at most 1024 (a smaller scale)"

# turn DEG: a body turned about its own vertical under the lights; a whole turn changes nothing.
printf 'body %s at -0.5,0,0\nbody %s at 0.5,0,0 scale 0.5\n' "$data/models/fer/teddy.obj" "$kocka" >plain.scene
printf 'body %s at -0.5,0,0 turn 90\nbody %s at 0.5,0,0 scale 0.5\n' "$data/models/fer/teddy.obj" "$kocka" >turned.scene
printf 'body %s at -0.5,0,0 turn -720\nbody %s at 0.5,0,0 scale 0.5 turn 360\n' "$data/models/fer/teddy.obj" "$kocka" >whole.scene
run 0 render --scene plain.scene -o plain.ppm
run 0 render --scene turned.scene -o turned.ppm
run 0 render --scene whole.scene -o whole.ppm
check "turn 90: another frame" not cmp -s plain.ppm turned.ppm
check "whole turns: the frame of none" cmp -s plain.ppm whole.ppm
rm -f plain.scene turned.scene whole.scene plain.ppm turned.ppm whole.ppm
scene_error "body $kocka turn east\n" "bad.scene:1: bad value for turn: 'east' (degrees, -3600 to 3600)"
scene_error "body $kocka turn 3601\n" "bad.scene:1: bad value for turn: '3601' (degrees, -3600 to 3600)"

# The line rules of OBJ files: byte-order marks, CR-only and CRLF line ends, each the same frame.
printf 'body %s at -1,0,0\nbody %s at 1,0,0 color ff0000\n' "$kocka" "$kocka" >lf.scene
run 0 render --scene lf.scene -o lf.ppm
for form in bom:'\xef\xbb\xbf%s' two_boms:'\xef\xbb\xbf\xef\xbb\xbf%s' cr:'%s' crlf:'%s'; do
    name=${form%%:*}
    # shellcheck disable=SC2059
    case $name in
        cr) tr '\n' '\r' <lf.scene >"$name.scene" ;;
        crlf) sed 's/$/\r/' lf.scene >"$name.scene" ;;
        *) printf "${form#*:}" "$(cat lf.scene)" >"$name.scene" ;;
    esac
    run 0 render --scene "$name.scene" -o "$name.ppm"
    check "scene with $name: the frame of the plain file" cmp -s lf.ppm "$name.ppm"
    rm -f "$name.scene" "$name.ppm"
done
rm -f lf.ppm

# A file several lines name is prepared once: its notes once, and the memory of one body beside
# the lines' positions.
cp "$data/models/textured/spot.obj" spot.obj
printf 'body spot.obj at -1,0,0\nbody ./spot.obj at 1,0,0\n' >twice.scene
run 0 render --scene twice.scene -o twice.ppm
check "one file named twice: its notes once" test "$(grep -c 'read and not used' err)" -eq 1
check "the notes name the file" grep -qF "fxr render: spot.obj: read and not used" err
rm -f spot.obj twice.scene twice.ppm lf.scene
run 1 render --scene no-such.scene -o out.ppm
check "missing scene file named" grep -q "no-such.scene" err
check "missing scene file leaves nothing" no_files_but bad.scene
run 1 render --scene "$scenes/four.scene" --eye 0,0,0 --target 0,0,0 -o out.ppm
check "scene: eye at the view point refused" grep -q "view point" err
run 1 render --scene "$scenes/four.scene" -o no-such-dir/out.ppm
check "scene: unwritable output reported" grep -q "no-such-dir/out.ppm" err
check "scene failures leave nothing" no_files_but bad.scene

finish
