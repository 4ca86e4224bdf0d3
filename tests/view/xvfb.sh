# Sourced by the window tests: a virtual X server of their own for the test's length.
#   start_window_test HAVE_WINDOW WHAT  the test's start: skipped (77, "SKIP: WHAT") unless
#                          HAVE_WINDOW is 1 (the program built with SDL2); else a fresh work
#                          directory $work, the current one, removed at exit, and $images, the
#                          window dumps' checker (images.py)
#   start_xvfb XVFB WORK   starts it on a display it picks free itself (-displayfd), exports
#                          DISPLAY, and stops it (and the programs started with track) at exit
#   track PID              a program to end at exit if the test has not
#   watch_window XDOTOOL REGEX  before a program starts: watch for a window whose title matches
#   window_id              after: wait for it (up to 30 s) and set wid to its id
# Job control (set -m) is on so that the programs started in the background take SIGINT (Ctrl-C)
# as from a terminal; a non-interactive shell would start them with it ignored.
set -m
_fxr_pids=()
_fxr_stop_all() {
    local pid
    for pid in "${_fxr_pids[@]}"; do kill "$pid" 2>/dev/null; done
    rm -rf "$work"
}

start_window_test() {
    if [ "$1" != 1 ]; then
        echo "SKIP: $2"
        exit 77
    fi
    # shellcheck disable=SC2034  # for the test that sources this
    images="$(dirname "$(realpath "${BASH_SOURCE[0]}")")/images.py"
    work=$(mktemp -d)
    trap _fxr_stop_all EXIT
    cd "$work" || exit 1
}

track() { _fxr_pids=("$1" "${_fxr_pids[@]}"); }

start_xvfb() {
    "$1" -displayfd 3 -screen 0 1024x768x24 -nolisten tcp 3>"$2/display" 2>"$2/xvfb.log" &
    track $!
    local end=$((SECONDS + 30))
    while [ "$SECONDS" -lt "$end" ] && [ ! -s "$2/display" ]; do sleep 0.05; done
    [ -s "$2/display" ] || { echo "FAIL: Xvfb did not start:"; cat "$2/xvfb.log"; exit 1; }
    export DISPLAY=":$(head -n 1 "$2/display")"
}

# Xvfb refuses some connections that come at the same moment as another (55 of 600 for two
# xdotool loops side by side here; fxr view then finds no display), so a test never polls with a
# new connection while its program connects: watch_window starts one xdotool, which searches over
# its own connection (--sync), before the program starts; window_id waits for it.
watch_window() {
    _fxr_watch_tool=$1 _fxr_watch_name=$2
    timeout 30 "$1" search --sync --name "$2" >"$work/window_id" 2>/dev/null &
    _fxr_watch=$!
    track $_fxr_watch
    sleep 0.3  # connected before the program is started
}
window_id() {  # sets wid (empty if no such window came within 30 s)
    wait "$_fxr_watch"
    wid=$(head -n 1 "$work/window_id")
    # Xvfb may refuse the watcher's connection (one made at the same moment as another's, on a
    # loaded machine): then ask once more, the program's own connection made by now.
    [ -n "$wid" ] || wid=$(timeout 30 "$_fxr_watch_tool" search --sync --name "$_fxr_watch_name" 2>/dev/null | head -n 1)
}
