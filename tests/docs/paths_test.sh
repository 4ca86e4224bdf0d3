#!/usr/bin/env bash
# paths_test.sh SOURCE_DIR: every repository path a tracked file names (in a comment, a doc, a
# script) exists, so that a renamed or moved file cannot leave its old name behind. A path is a
# word starting with a top-level folder (src/ host/ tests/ docs/ firmware/ examples/ bench/
# scripts/ include/ toolchain/), looked up from the repository's root or, failing that, from the
# naming file's folder (tests/CMakeLists.txt naming its docs folder's scripts). Left out: a path followed
# by `*` or `.*` (matched as a glob), words with capitals (placeholders: `tests/data/models/NAME`),
# build outputs (fxr_* programs, .a, .elf, .map, images), and lines citing qemu's own tree. The
# tracked files of a git checkout, or every file but the builds' and the test data's without one.
set -uo pipefail
cd "$1" || exit 2
failed=0 checked=0
pattern="(^|[[:space:]\`\"'(\[])(src|host|tests|docs|firmware|examples|bench|scripts|include|toolchain)/[A-Za-z0-9_./-]*[A-Za-z0-9_]([.-]?\*)?"
while IFS= read -r hit; do
    file=${hit%%:*}
    line=${hit#*:}
    line=${line#*:}
    case "$line" in *[Qq][Ee][Mm][Uu]\'s*) continue ;; esac
    while read -r word; do
        [ -n "$word" ] || continue
        path=${word%%\**}  # up to a glob's star
        glob=$([ "$path" != "$word" ] && echo yes)
        path=${path%[.-]}
        case "$path" in *[A-Z][A-Z]*) continue ;; esac
        case "${path##*/}" in fxr_* | *.a | *.elf | *.map | *.ppm | *.png) continue ;; esac
        checked=$((checked + 1))
        if [ -n "$glob" ]; then
            { compgen -G "$path*" || compgen -G "$(dirname "$file")/$path*"; } >/dev/null && continue
        else
            { [ -e "$path" ] || [ -e "$(dirname "$file")/$path" ]; } && continue
        fi
        echo "FAIL: $file names $word, which does not exist"
        failed=$((failed + 1))
    done < <(grep -oE "$pattern" <<<"$line" | sed -E "s/^[[:space:]\`\"'(\[]//")
done < <(if git rev-parse --is-inside-work-tree >/dev/null 2>&1; then
             git grep -nIE "$pattern" -- ':!tests/data' ':!tests/golden' ':!tests/fuzz/corpus' ':!*.obj' ':!*.mtl'
         else  # a tree without .git (git archive, the clean root): its files, the builds left out
             grep -rnIE "$pattern" --exclude-dir=.git --exclude-dir=build --exclude-dir=data --exclude-dir=golden \
                 --exclude-dir=corpus --exclude='*.obj' --exclude='*.mtl' . | sed 's|^\./||'
         fi)
echo "$checked paths named, $failed missing"
[ "$failed" -eq 0 ]
