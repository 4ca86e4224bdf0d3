#!/usr/bin/env bash
# fxr-panel --show-glass under a virtual X server: after --frames N the window shows what the
# emulated panel shows (the --emulate image) bit for bit, also on a landscape ILI9341 with a wrong
# colour order; --outline-updates draws the changed-span windows over it and nothing else; without
# SDL2 at run time it fails with a message. Skipped (77) only when fxr-panel was built without SDL2.
# Usage: panel_window_test.sh FXR_PANEL HAVE_WINDOW(0|1) XVFB XDOTOOL XWD PYTHON3
set -u
panel=$(realpath "$1") have_window=$2 xvfb=$3 xdotool=$4 xwd=$5 python=$6
# shellcheck source=xvfb.sh
source "$(dirname "$0")/xvfb.sh"  # start_window_test, start_xvfb, track, watch_window, window_id
# shellcheck source=../support/cli_checks.sh
source "$(dirname "$0")/../support/cli_checks.sh"  # check, not, finish
start_window_test "$have_window" "fxr-panel was configured without SDL2: no --show-glass"  # work, images

# Without SDL2 at run time (FXR_LOAD_SDL2 names a file that is not there): one line naming the
# package, status 1, before any frame.
FXR_LOAD_SDL2=libfxr-missing.so.0 SDL_VIDEODRIVER=x11 "$panel" --show-glass --frames 1 >out 2>err
check "no SDL2: exit 1" test $? -eq 1
missing="cannot load libfxr-missing.so.0 (install libsdl2-2.0-0): cannot open shared object file: No such file"
missing+=" or directory"
check "no SDL2: one line, naming the package ($(cat err))" test "$(cat err)" = "fxr-panel: $missing"
check "no SDL2: no frame sent" test ! -s out
rm -f out err
start_xvfb "$xvfb" "$work"

# glass NAME ZOOM ARGS...: runs fxr-panel --show-glass --frames 4 with ARGS, dumps the window once
# the last frame is held, ends it with q; NAME.xwd, NAME.ppm (--emulate), NAME.status.
glass() {
    local name=$1 zoom=$2
    shift 2
    watch_window "$xdotool" '^fxr-panel: frame 4 of 4, the last'
    "$panel" --show-glass --zoom "$zoom" --frames 4 --emulate "$name.ppm" --mode flat "$@" >"$name.out" 2>"$name.err" &
    local pid=$!
    track $pid
    window_id
    [ -n "$wid" ] && "$xwd" -silent -id "$wid" -out "$name.xwd"
    "$xdotool" mousemove --window "$wid" 5 5 key q
    wait $pid
    echo $? >"$name.status"
}

glass st7789 2 --panel-size 96x96
check "q ends fxr-panel --show-glass with 0" test "$(cat st7789.status)" = 0
check "the window's last frame is the --emulate image x2" "$python" "$images" window-equals st7789.xwd st7789.ppm 2

glass ili9341 2 --panel ili9341 --panel-size 64x96 --rotation 1 --bgr no
check "landscape ILI9341, wrong --bgr: the window is the glass, 96x64" \
    "$python" "$images" window-equals ili9341.xwd ili9341.ppm 2

glass outlined 2 --panel-size 96x96 --outline-updates
check "--outline-updates: the glass but for the outlines of the windows sent" \
    "$python" "$images" window-outlined outlined.xwd outlined.ppm 2

finish || exit 1
echo "all checks passed"
