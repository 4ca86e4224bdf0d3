#!/usr/bin/env bash
# format_test.sh SOURCE_DIR: every C++ source of the repository is as Debian 12's clang-format 14
# writes it with the repository's .clang-format (`clang-format-14 -i FILE` fixes one). Left out:
# tests/data (inputs) and examples/smallest/teapot.hpp (written by `fxr bake`).
set -uo pipefail
cd "$1" || exit 2
format=$(command -v clang-format-14 || command -v clang-format) ||
    { echo "FAIL: clang-format not found: as root, bash scripts/install-deps.sh (clang-format-14)"; exit 1; }
if git rev-parse --is-inside-work-tree >/dev/null 2>&1; then
    mapfile -t files < <(git ls-files '*.cpp' '*.hpp' '*.h' '*.c')
else  # a tree without .git (git archive, the clean root)
    mapfile -t files < <(find . -path ./build -prune -o -path ./.git -prune -o -type f \
                              \( -name '*.cpp' -o -name '*.hpp' -o -name '*.h' -o -name '*.c' \) -print | sed 's|^\./||')
fi
sources=()
for file in "${files[@]}"; do
    case $file in tests/data/* | examples/smallest/teapot.hpp | build/*) ;; *) sources+=("$file") ;; esac
done
[ "${#sources[@]}" -gt 100 ] || { echo "FAIL: only ${#sources[@]} C++ files found in $1"; exit 1; }
if ! "$format" --dry-run --Werror "${sources[@]}" 2>"${TMPDIR:-/tmp}/format_test.$$"; then
    grep -E '^[^ ].*(error|warning):' "${TMPDIR:-/tmp}/format_test.$$" | cut -d: -f1,2 | sort -u | head -n 20 | sed 's/^/FAIL: not formatted: /'
    rm -f "${TMPDIR:-/tmp}/format_test.$$"
    echo "fix with: $format -i FILE (the repository's .clang-format)"
    exit 1
fi
rm -f "${TMPDIR:-/tmp}/format_test.$$"
echo "${#sources[@]} C++ files as .clang-format writes them ($("$format" --version | head -n 1))"
