#!/usr/bin/env bash
# Every file the suite's builds and tests used comes from a package scripts/install-deps.sh names,
# or from one those depend on, or from Debian's required base: what a fresh Debian 12 machine gets
# from the Quick start's first line. A package installed by hand (and not named in the script)
# fails this test on the machine that installed it, before CI on a fresh machine would.
#
# What counts as used, per build directory given:
#   - every header a compilation read (ninja's dependency log: `ninja -t deps`);
#   - every file a link read, libraries and start files included (ld's --dependency-file, which
#     FXR_RECORD_LINK_INPUTS writes as NAME.link.d beside build.ninja);
#   - every program the build ran (the first word of each of ninja's commands: compilers, ar, ...)
#     and every program CMake found for the configure or for the tests (FILEPATH entries of
#     CMakeCache.txt, CMake's own candidates for tools, CMAKE_AR and the like, left to the former);
# and the programs the test scripts run (the list below).
# Files of the repository and of the build directories themselves are the project's, not packages'.
#
# Usage: check_deps.sh SOURCE_DIR BUILD_DIR...
set -euo pipefail
source_dir=$(realpath "$1")
shift
fail() { echo "FAIL: $*" >&2; exit 1; }
[ $# -ge 1 ] || fail "usage: check_deps.sh SOURCE_DIR BUILD_DIR..."
command -v dpkg-query >/dev/null || fail "not a Debian system (no dpkg-query)"

# Programs the test and build scripts run (tests/**/*.sh, firmware/*/*.sh, scripts/).
script_programs=(
    bash awk sed grep cmp diff od mkfifo timeout realpath mktemp stat head tail cut tr sort wc
    readelf addr2line file                                # binutils, file: the cross tests
    qemu-aarch64 qemu-arm qemu-system-arm                 # the Arm runs
    arm-none-eabi-g++ arm-none-eabi-nm arm-none-eabi-ar arm-none-eabi-c++filt arm-none-eabi-addr2line
    arm-none-eabi-size seq sleep paste                    # tests/oled, firmware/fxr-oled
    clang++-14 clang-14                                   # the fuzz build
    valgrind                                              # bench/count_instructions.sh
    apt-get dpkg dpkg-deb                                 # scripts/fetch-gpiod2.sh
)

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# The packages a fresh machine has after install-deps.sh: those it names, everything they depend
# on (Depends and Pre-Depends; --no-install-recommends), and Debian's essential and required ones.
bash "$source_dir/scripts/install-deps.sh" --list >"$work/named"
[ -s "$work/named" ] || fail "install-deps.sh --list printed no packages"
mapfile -t named <"$work/named"
{
    apt-cache depends --recurse --installed --no-recommends --no-suggests --no-conflicts --no-breaks \
        --no-replaces --no-enhances "${named[@]}" 2>/dev/null | grep -v '^ ' | grep -v '^<' || true
    printf '%s\n' "${named[@]}"
    dpkg-query -W -f '${Package}:${Architecture} ${Essential} ${Priority}\n' |
        awk '$2 == "yes" || $3 == "required" { print $1 }'
} | sed -E 's/:(amd64|all|any)$//' | sort -u >"$work/closure"

# Candidate paths of every file used: as written (normalised) and with symlinks resolved, each also
# without the leading /usr (Debian 12 is usr-merged; dpkg may have recorded /lib/... for /usr/lib/...).
used=$work/used
: >"$used"
for build in "$@"; do
    [ -f "$build/build.ninja" ] || fail "$build is not a Ninja build directory"
    ninja -C "$build" -t deps 2>/dev/null | awk '/^    \// { print $1 }' >>"$used"
    grep -qx 'FXR_RECORD_LINK_INPUTS:BOOL=ON' "$build/CMakeCache.txt" ||
        fail "$build was configured without -DFXR_RECORD_LINK_INPUTS=ON: its links are not recorded"
    # (ld ends the file with a phony rule per input, "PATH:": the inputs once more, left out.)
    find "$build" -name '*.link.d' -exec cat {} + | tr ' ' '\n' | sed 's/\\$//' | grep '^/' | grep -v ':$' >>"$used" || true
    ninja -C "$build" -t commands 2>/dev/null | sed -E 's/(&&|;)/\n/g' | awk '$1 ~ /^\// { print $1 }' >>"$used"
    # (CMAKE_* are CMake's candidate tools, counted above where a command runs them; GITCOMMAND and
    # COVERAGE_COMMAND are CTest's dashboard tools, which the suite never runs.)
    grep -vE '^(CMAKE_[A-Z0-9_]+|GITCOMMAND|COVERAGE_COMMAND):' "$build/CMakeCache.txt" |
        sed -nE 's/^[A-Za-z_0-9]+:FILEPATH=(\/.+)$/\1/p' >>"$used"
done
for program in "${script_programs[@]}"; do
    path=$(command -v "$program") || fail "$program (run by the test scripts) is not installed"
    echo "$path" >>"$used"
done

sort -u "$used" >"$work/uniq"
xargs -d '\n' -a "$work/uniq" realpath -s -m -- >"$work/normal"   # one call each way, a line per path
xargs -d '\n' -a "$work/uniq" realpath -m -- >"$work/resolved"
skip=$source_dir
for build in "$@"; do skip+=" $(realpath -m "$build")"; done
paste -d ' ' "$work/uniq" "$work/normal" "$work/resolved" | awk -v skip="$skip" '
    BEGIN { n = split(skip, prefix, " ") }
    {
        for (i = 1; i <= n; ++i) if (index($3, prefix[i] "/") == 1) next  # the project'\''s own files
        for (k = 2; k <= 3; ++k) { print $1 " " $k; if ($k ~ /^\/usr\//) print $1 " " substr($k, 5) }
    }' | sort -u >"$work/candidates"
cut -d' ' -f2 "$work/candidates" | sort -u >"$work/paths"

# Owner of each candidate path, from dpkg's file lists: one pass over them, the paths in a table.
awk -v paths="$work/paths" '
    BEGIN { while ((getline line < paths) > 0) wanted[line] = 1 }
    FNR == 1 { package = FILENAME; sub(/^.*\//, "", package); sub(/\.list$/, "", package); sub(/:(amd64|all)$/, "", package) }
    $0 in wanted { print $0 " " package }
' /var/lib/dpkg/info/*.list | sort -u >"$work/owners"

# Per used file: fine if any candidate's owner is in the closure; else it names what is missing.
missing=$work/missing
awk -v closure="$work/closure" -v owners="$work/owners" '
    BEGIN {
        while ((getline line < closure) > 0) ok[line] = 1
        while ((getline line < owners) > 0) { split(line, f, " "); owner[f[1]] = owner[f[1]] " " f[2] }
    }
    { file = $1; p = $2; seen[file] = 1; if (p in owner) { o[file] = o[file] owner[p]; n = split(owner[p], list, " ")
        for (i = 1; i <= n; ++i) if (list[i] in ok) good[file] = 1 } }
    END { for (file in seen) if (!(file in good)) print file " :" (file in o ? o[file] : " (no package: installed by hand?)") }
' "$work/candidates" | sort >"$missing"

files=$(cut -d' ' -f1 "$work/candidates" | sort -u | wc -l)
if [ -s "$missing" ]; then
    echo "Used by the builds or tests, but from no package that scripts/install-deps.sh names or pulls in:" >&2
    sed 's/^/  /' "$missing" >&2
    fail "$(wc -l <"$missing") file(s) above: name their packages in scripts/install-deps.sh"
fi
echo "deps OK: $files files used by $# build(s) and the test scripts, all from the $(wc -l <"$work/named") packages install-deps.sh names and their dependencies"
