# Sourced by the window tests: a virtual X server of their own for the test's length.
#   start_xvfb XVFB WORK   starts it on a display it picks free itself (-displayfd), exports
#                          DISPLAY, and stops it (and the programs started with track) at exit
#   track PID              a program to end at exit if the test has not
#   wait_window XDOTOOL REGEX   the id of the window whose title matches, waiting up to 30 s
# Job control (set -m) is on so that the programs started in the background take SIGINT (Ctrl-C)
# as from a terminal; a non-interactive shell would start them with it ignored.
set -m
_fxr_pids=()
_fxr_stop_all() {
    local pid
    for pid in "${_fxr_pids[@]}"; do kill "$pid" 2>/dev/null; done
    rm -rf "$work"
}
trap _fxr_stop_all EXIT

track() { _fxr_pids=("$1" "${_fxr_pids[@]}"); }

start_xvfb() {
    "$1" -displayfd 3 -screen 0 1024x768x24 -nolisten tcp 3>"$2/display" 2>"$2/xvfb.log" &
    track $!
    local end=$((SECONDS + 30))
    while [ "$SECONDS" -lt "$end" ] && [ ! -s "$2/display" ]; do sleep 0.05; done
    [ -s "$2/display" ] || { echo "FAIL: Xvfb did not start:"; cat "$2/xvfb.log"; exit 1; }
    export DISPLAY=":$(head -n 1 "$2/display")"
}

wait_window() {  # (xdotool's own --sync looks twice a second: too slow for a test)
    local wid end=$((SECONDS + 30))
    while [ "$SECONDS" -lt "$end" ]; do
        wid=$("$1" search --name "$2" 2>/dev/null | head -n 1)
        [ -n "$wid" ] && { echo "$wid"; return; }
        sleep 0.05
    done
}
