#!/usr/bin/env bash
# fxr view under a virtual X server: the window shows fxr render's frame scaled by --zoom, bit for
# bit; after a drag and keys the window shows the frame of the command line `p` prints; Ctrl-C and
# q end it with 0; without a display, or without SDL2 at run time, it fails with a message.
# Skipped (77) only when fxr was built without SDL2.
# Usage: view_window_test.sh FXR HAVE_WINDOW(0|1) XVFB XDOTOOL XWD PYTHON3
set -u
fxr=$(realpath "$1") have_window=$2 xvfb=$3 xdotool=$4 xwd=$5 python=$6
# shellcheck source=xvfb.sh
source "$(dirname "$0")/xvfb.sh"  # start_window_test, start_xvfb, track, watch_window, window_id
# shellcheck source=../support/cli_checks.sh
source "$(dirname "$0")/../support/cli_checks.sh"  # check, not, finish
start_window_test "$have_window" "fxr was configured without SDL2: no fxr view"  # work, images

# Without a display: a message and status 1, no window in memory.
env -u DISPLAY -u WAYLAND_DISPLAY -u SDL_VIDEODRIVER "$fxr" view >out 2>err
check "no display: exit 1" test $? -eq 1
check "no display: says so" grep -q "fxr view: cannot open a window: no display" err
check "no display: its own message alone, first (not SDL's XDG_RUNTIME_DIR line)" test "$(wc -l <err)" -eq 1
env -u DISPLAY -u WAYLAND_DISPLAY -u SDL_VIDEODRIVER -u XDG_RUNTIME_DIR "$fxr" view >out 2>err
check "no display, no XDG_RUNTIME_DIR: one line, fxr's" test "$(cat err)" = "fxr view: cannot open a window: no display (DISPLAY or WAYLAND_DISPLAY is not set to a running server)"

# Without SDL2 at run time (FXR_LOAD_SDL2 names a file that is not there; a display named, so
# that SDL is loaded): one line naming the package, status 1.
FXR_LOAD_SDL2=libfxr-missing.so.0 SDL_VIDEODRIVER=x11 "$fxr" view >out 2>err
check "no SDL2: exit 1" test $? -eq 1
missing="cannot load libfxr-missing.so.0 (install libsdl2-2.0-0): cannot open shared object file: No such file"
missing+=" or directory"
check "no SDL2: one line, naming the package ($(cat err))" test "$(cat err)" = "fxr view: $missing"

start_xvfb "$xvfb" "$work"
scene=(--size 64x48 --mode flat --light 1,3,4:ffe0c0 --background 203040)

# 1. The window is fxr render's frame, each pixel 3x3.
watch_window "$xdotool" '^fxr view: .* flat'
"$fxr" view "${scene[@]}" --zoom 3 >view.out 2>view.err &
view=$!
track $view
window_id
check "the window opens with its status in the title" test -n "$wid"
"$xwd" -silent -id "$wid" -out first.xwd
"$fxr" render "${scene[@]}" -o first.ppm >/dev/null
check "the window shows fxr render's frame x3" "$python" "$images" window-equals first.xwd first.ppm 3
kill -INT $view
wait $view
check "Ctrl-C ends fxr view with 0" test $? -eq 0

# 2. A drag (the eye), a Shift-drag (the light) and keys (Phong, the next cull mode, bands), then p.
watch_window "$xdotool" '^fxr view: .* flat'
"$fxr" view "${scene[@]}" --zoom 3 >view.out 2>view.err &
view=$!
track $view
window_id
# The title can come before the window takes input: a first p, once printed, shows that it does.
printed() {  # waits until view.out holds $1 command lines
    local end=$((SECONDS + 30))
    while [ "$SECONDS" -lt "$end" ] && [ "$(grep -c '^fxr render' view.out)" -lt "$1" ]; do sleep 0.05; done
}
"$xdotool" mousemove --window "$wid" 10 10 key p
printed 1
"$xdotool" mousemove --window "$wid" 60 60 mousedown 1 mousemove --window "$wid" 80 70 \
    mousemove --window "$wid" 110 90 mouseup 1
"$xdotool" keydown shift mousedown 1 mousemove --window "$wid" 40 40 mouseup 1 keyup shift
"$xdotool" key 4 key c key b key p
printed 2
"$xwd" -silent -id "$wid" -out moved.xwd
"$xdotool" key q
wait $view
check "q ends fxr view with 0" test $? -eq 0
line=$(grep '^fxr render' view.out | tail -n 1)
echo "p printed: $line"
check "p prints the moved eye, the light, the keys' mode, cull and bands" \
    bash -c '[[ $0 == *"--eye "* && $0 != *"--eye 2,1.5,3 "* && $0 == *"--light "* && $0 != *"--light 1,3,4:ffe0c0"* &&
               $0 == *":ffe0c0"* && $0 == *"--mode phong --cull screen --band-rows 16" ]]' "$line"
eval "\"\$fxr\" ${line#fxr } -o moved.ppm" >/dev/null
check "the window after the drags and keys shows the frame of p's command line" \
    "$python" "$images" window-equals moved.xwd moved.ppm 3
check "p's frame is not the first frame" bash -c '! cmp -s moved.ppm first.ppm'

# 3. s saves the frame shown as PNG, equal to fxr render's.
watch_window "$xdotool" '^fxr view: .* flat'
"$fxr" view "${scene[@]}" --zoom 2 >view.out 2>view.err &
view=$!
track $view
window_id
"$xdotool" mousemove --window "$wid" 10 10 key s key q
wait $view
check "s reports the file saved" grep -qx "saved fxr-view-001.png" view.out
"$fxr" render "${scene[@]}" -o first.png >/dev/null
check "the saved PNG is fxr render's" cmp -s fxr-view-001.png first.png

# 4. A window another client destroys (xdotool windowclose) is a closed window: exit 0, no raw
# Xlib error; still (the eye at rest) and turning.
for motion in still turning; do
    watch_window "$xdotool" '^fxr view: .* flat'
    "$fxr" view "${scene[@]}" --zoom 2 >view.out 2>view.err &
    view=$!
    track $view
    window_id
    if [ "$motion" = turning ]; then
        "$xdotool" mousemove --window "$wid" 10 10 key space  # the turn on: frames drawn on a timer
        sleep 0.5
    fi
    "$xdotool" windowclose "$wid"
    wait $view
    status=$?
    check "$motion: a window destroyed by another client ends fxr view with 0 (got $status)" test "$status" -eq 0
    check "$motion: no raw X error" not grep -q "X Error" view.err
done

finish || { cat view.err; exit 1; }
echo "all checks passed"
