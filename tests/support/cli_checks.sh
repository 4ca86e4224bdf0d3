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

# The helpers below run no process of their own (builtins only: read, printf -v, globs): the CLI
# tests make some 4,000 checks, and a command substitution is a fork each.

# slurp FILE NAME: FILE's text (up to a NUL) in the variable NAME.
slurp() { IFS= read -r -d '' "$2" <"$1" || true; }

# matches ERE TEXT: TEXT holds a match of the extended regular expression ERE.
matches() { [[ $2 =~ $1 ]]; }

# contains STRING TEXT: TEXT holds STRING (a fixed string).
contains() { [[ $2 == *"$1"* ]]; }

# entries_here ARRAY: the entries of the current directory, dot files too, in the array ARRAY.
entries_here() {
    local -n entries=$1
    shopt -s nullglob dotglob
    entries=(*)
    shopt -u nullglob dotglob
}

# names_here NAME: the entries of the current directory, space-separated, in the variable NAME.
names_here() {
    local names
    entries_here names
    printf -v "$1" '%s ' "${names[@]}"
}

# run EXPECTED_STATUS ARGS...: runs $fxr (60 s at most), keeps stdout/stderr in out/err (and
# stderr's text in $err_text), checks the exit status and that no sanitizer spoke.
run() {
    local expected=$1 status args
    shift
    timeout "${run_timeout:-60}" "$fxr" "$@" >out 2>err
    status=$?
    slurp err err_text
    printf -v args '%.200s' "$*"
    check "fxr $args exits $expected (got $status: ${err_text:0:300})" test "$status" -eq "$expected"
    check "fxr $args: no sanitizer report" not matches 'runtime error|AddressSanitizer|LeakSanitizer' "$err_text"
}

no_files_but() {  # the directory holds exactly the named files (besides out/err)
    local names name
    entries_here names
    [ "${#names[@]}" -eq $(($# + 2)) ] || return 1
    for name in out err "$@"; do
        [ -e "$name" ] || [ -L "$name" ] || return 1
    done
}

finish() {
    echo "$passes passed, $failures failed"
    [ "$failures" -eq 0 ]
}
