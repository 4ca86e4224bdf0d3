# Helpers for the CLI tests (sourced by cli_test.sh, errors_test.sh, tests/cross/bake_cli_test.sh and
# tests/firmware/panel_cli_test.sh): each check counts as a pass or prints FAIL; `finish` prints the
# "N passed, N failed" line and sets the exit status.
# shellcheck shell=bash disable=SC2012  # ls -A: the names in the work directory are plain
failures=0
passes=0

check() {  # check DESCRIPTION CONDITION...
    local what=$1
    shift
    if "$@"; then
        passes=$((passes + 1))
    else
        echo "FAIL: $what" >&2
        failures=$((failures + 1))
    fi
}

not() { ! "$@"; }  # for check: check WHAT not grep ...

# start PROGRAM TEST_DATA_DIR: $fxr (the program run() starts) and $data as absolute paths, and a
# fresh work directory $work, removed on exit (made writable first: tests may lock files in it).
start() {
    fxr=$(realpath "$1")
    data=$(realpath "$2")
    work=$(mktemp -d)
    trap 'chmod -R u+rwx "$work" 2>/dev/null; rm -rf "$work"' EXIT
}

# run EXPECTED_STATUS ARGS...: runs $fxr (60 s at most), keeps stdout/stderr in out/err, checks the
# exit status and that no sanitizer spoke.
run() {
    local expected=$1
    shift
    timeout "${run_timeout:-60}" "$fxr" "$@" >out 2>err
    local status=$?
    check "fxr $(printf '%.200s' "$*") exits $expected (got $status: $(head -c 300 err))" test "$status" -eq "$expected"
    check "fxr $(printf '%.200s' "$*"): no sanitizer report" not grep -qE 'runtime error|AddressSanitizer|LeakSanitizer' err
}

no_files_but() {  # the directory holds exactly the named files (besides out/err)
    local expected actual
    expected=$(printf '%s\n' out err "$@" | sort)
    actual=$(ls -A | sort)
    [ "$expected" = "$actual" ]
}

finish() {
    echo "$passes passed, $failures failed"
    [ "$failures" -eq 0 ]
}
