#!/usr/bin/env bash
# Instructions per frame of the core's render() (clear excluded) on the reference scene
# (fxr render --preset bench), counted by callgrind: a stable figure, whatever the machine's load.
# Usage: bench/count_instructions.sh [PATH/TO/fxr] [MODEL ...]   (default build/release/fxr)
set -euo pipefail
cd "$(dirname "$0")/.."
fxr=${1:-build/release/fxr}
shift || true
models=("$@")
[ ${#models[@]} -gt 0 ] || models=(fer/kocka real/bunny fer/teddy real/cow fer/frog fer/dragon)
frames=4
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
echo "| body | triangles | wire | flat | gouraud |"
echo "|---|---|---|---|---|"
for model in "${models[@]}"; do
    row="| $model"
    triangles=""
    for mode in wire flat gouraud; do
        valgrind --tool=callgrind --callgrind-out-file="$work/out" \
            '--toggle-collect=fxr::Status fxr::render<fxr::Rgb565Target>*' \
            "$fxr" render "tests/data/models/$model.obj" --preset bench --mode "$mode" --frames "$frames" \
            -o "$work/frame.ppm" >"$work/stdout" 2>/dev/null
        triangles=$(sed -E 's/.*, ([0-9]+) faces.*/\1/' "$work/stdout")
        total=$(callgrind_annotate "$work/out" 2>/dev/null | awk '/PROGRAM TOTALS/ {gsub(",", "", $1); print $1}')
        row+=" | $(awk -v t="$total" -v f="$frames" 'BEGIN { printf "%.2f M", t / f / 1e6 }')"
    done
    echo "| $model | $triangles${row#"| $model"} |"
done
