#!/usr/bin/env bash
# fxr render --turntable N: a GIF that Pillow (not the project's code) decodes to N frames, frame k
# equal to the still render with the --turn (the body turning under the lights, the default) or the
# --eye (--turntable-turns eye) printed for it (its usage errors: tests/errors_test.sh).
# Usage: turntable_test.sh FXR PYTHON3 TEST_DATA_DIR
set -u
fxr=$(realpath "$1") python=$2 data=$3
images="$(dirname "$(realpath "$0")")/images.py"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# shellcheck source=../support/cli_checks.sh
source "$(dirname "$0")/../support/cli_checks.sh"  # check, not, finish
cd "$work" || exit 1

# turntable NAME N ARGS...: the animation and the stills of its frames 0, 1 and N-1, each from the
# option printed for it (--turn DEG, or --eye X,Y,Z where ARGS say --turntable-turns eye).
turntable() {
    local name=$1 n=$2
    shift 2
    "$fxr" render "$@" --turntable "$n" -o "$name.gif" >"$name.out"
    check "$name: --turntable $n exits 0" test $? -eq 0
    check "$name: every frame exact" grep -q "every frame's colours exact" "$name.out"
    local stills=() k option value
    for k in 0 1 $((n - 1)); do
        option=$(sed -n "s/^frame $k: \(--[a-z]*\) .*/\1/p" "$name.out")
        value=$(sed -n "s/^frame $k: --[a-z]* //p" "$name.out")
        "$fxr" render "$@" "$option" "$value" -o "$name-$k.png" >/dev/null
        stills+=("$k=$name-$k.png")
    done
    check "$name: $n frames, frames 0, 1, $((n - 1)) equal to the stills of their options" \
        "$python" "$images" gif-frames "$name.gif" "$n" "${stills[@]}"
}

turntable cow 6 --size 48x40 --mode gouraud
turntable teddy 5 "$data/models/fer/teddy.obj" --size 40x40 --mode wire --band-rows 7
turntable cow_eye 6 --size 48x40 --mode gouraud --turntable-turns eye
check "the frames of a turn differ" bash -c '! cmp -s cow-0.png cow-1.png'
check "turning the body is not turning the eye: the light stays" bash -c '! cmp -s cow-1.png cow_eye-1.png'
check "frame 0 is the same either way" cmp -s cow-0.png cow_eye-0.png
check "the body's frames say --turn" grep -q "^frame 1: --turn 60$" cow.out
check "the eye's frames say --eye" grep -q "^frame 1: --eye " cow_eye.out

# Coloured lights: a frame of more than 256 colours is reduced to 256 (median cut), and says so.
lights=("$data/models/real/bunny.obj" --size 64x64 --mode phong --light -2,4,5:ff8040 --light 3,1,2:4080ff --specular 0.6,32)
"$fxr" render "${lights[@]}" --turntable 3 -o rgb.gif >rgb.out
reduced=$(sed -n 's/^frame \([0-9]*\): --turn \(.*\) (reduced to 256 colours)$/\1 \2/p' rgb.out | head -n 1)
check "more than 256 colours: the frame is named as reduced" test -n "$reduced"
"$fxr" render "${lights[@]}" --turn "${reduced#* }" -o rgb-still.png >/dev/null
check "the reduced frame is near its still (2 levels a channel on average)" \
    "$python" "$images" gif-near rgb.gif "${reduced%% *}=rgb-still.png" 2

"$fxr" render --size 16x16 --turntable 2 >default.out && test -s fxr.gif
check "--turntable without -o writes fxr.gif" test $? -eq 0

finish || exit 1
echo "all checks passed"
