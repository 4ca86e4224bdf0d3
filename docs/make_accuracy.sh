#!/usr/bin/env bash
# Writes docs/accuracy.md: the integer core against the float reference (fxr compare --grid 16) for
# every shipped body, mode and size, and the side-by-side pictures in docs/images/accuracy/.
# Usage: docs/make_accuracy.sh [PATH/TO/fxr]   (default build/release/fxr)
set -euo pipefail
cd "$(dirname "$0")/.."
fxr=${1:-build/release/fxr}
out=docs/accuracy.md
grid=16

field() {  # field JSON KEY: the value of a top-level number or string (worst_eye, the nested object, cut off)
    sed -E "s/,\"worst_eye\".*//; s/.*\"$2\":(\"[^\"]*\"|[^,}]*).*/\1/" <<<"$1" | tr -d '"'
}
percent() { awk -v v="$1" 'BEGIN { printf "%.3f", 100 * v }'; }

view=(--eye 1,1,3 --window 1.5)
{
    echo "# Accuracy: the integer core against the float reference"
    echo
    echo "Made by \`docs/make_accuracy.sh\` with \`fxr compare ${view[*]} --grid $grid\` (16 eyes orbiting the"
    echo "body at the distance of (1,1,3), one turn of a spiral from above to below, the lab exercise's"
    echo "square [-1.5, 1.5]^2 of the projection plane; tests/integration/accuracy_test.cpp holds the"
    echo "same view to these bounds); each figure is the worst over"
    echo "the 16 eyes. The float reference (\`host/reference/\`) is the same pipeline in double on GLM."
    echo
    echo "- **coverage**: pixels covered by exactly one renderer, in % of the pixels the core covers"
    echo "  (wire: also those with nothing of the other renderer within one pixel, \`1px\`)."
    echo "- **max err** / **within 1**: the core's 0-255 levels against the float intensities rounded"
    echo "  to the nearest level, over all the pixels both cover."
    echo "- **other face**: pixels both cover that show a different face in each, in %: an edge that"
    echo "  the rounding of its corners to 1/256 px puts on the other side of a pixel centre, or two"
    echo "  surfaces closer than a depth step ordered the other way. Such a pixel carries the whole"
    echo "  step between two faces' levels; **max err** and **within 1** include these pixels."
    echo "- **shading**: max err and within 1 over the pixels that show the same face in both, left"
    echo "  aside faces thinner than half a pixel; **same face with slivers**: the max err with them, whose"
    echo "  interpolated levels change by their whole range within a fraction of a pixel."
    echo "- **565**: pixels whose RGB565 channels are equal or one step apart (all pixels)."
    echo "  **vertex**: the largest distance between a vertex projected by each, in pixels."
    echo
    echo "## Pictures"
    echo
    echo "Core | float reference | heat map (black: equal; grey: 64 per level of difference; magenta:"
    echo "covered by one only), at the eye of the 16 with the most differing pixels."
    echo
    mkdir -p docs/images/accuracy
    for pick in fer/teddy:flat real/bunny:gouraud fer/tsd00:gouraud fer/frog:wire; do
        model=${pick%%:*} mode=${pick##*:}
        picture=docs/images/accuracy/$(basename "$model")_$mode.png
        "$fxr" compare "tests/data/models/$model.obj" "${view[@]}" --mode "$mode" --grid "$grid" --diff "$picture" --panels >/dev/null
        echo "**$model, $mode**"
        echo
        echo "![$model $mode: core, float, heat map](images/accuracy/$(basename "$picture"))"
        echo
    done
    for size in 240x240 320x240; do
        echo "## $size"
        echo
        echo "| body | mode | coverage % | max err | within 1 % | other face % | shading: max err | shading: within 1 % | same face with slivers: max err | 565 % | vertex px |"
        echo "|---|---|---|---|---|---|---|---|---|---|---|"
        for model in tests/data/models/fer/*.obj tests/data/models/real/*.obj; do
            name=${model#tests/data/models/}
            for mode in flat gouraud wire; do
                json=$("$fxr" compare "$model" "${view[@]}" --mode "$mode" --size "$size" --grid "$grid")
                covered=$(field "$json" covered_int)
                coverage=$(awk -v m="$(field "$json" coverage_mismatch)" -v c="$covered" 'BEGIN { printf "%.3f", 100 * m / (c > 0 ? c : 1) }')
                vertex=$(awk -v v="$(field "$json" vertex_err_px)" 'BEGIN { printf "%.4f", v }')
                if [ "$mode" = wire ]; then  # no face_mismatch: wire lines are no faces' pixels
                    far=$(awk -v m="$(field "$json" coverage_mismatch_1px)" -v c="$covered" 'BEGIN { printf "%.3f", 100 * m / (c > 0 ? c : 1) }')
                    echo "| $name | wire | $coverage (1px: $far) | | | | | | | $(percent "$(field "$json" within_565)") | $vertex |"
                else
                    faces=$(awk -v m="$(field "$json" face_mismatch)" -v c="$covered" 'BEGIN { printf "%.3f", 100 * m / (c > 0 ? c : 1) }')
                    echo "| $name | $mode | $coverage | $(field "$json" max_abs_err) | $(percent "$(field "$json" within_1)") | $faces | $(field "$json" max_abs_err_shading) | $(percent "$(field "$json" within_1_shading)") | $(field "$json" max_abs_err_same_face) | $(percent "$(field "$json" within_565)") | $vertex |"
                fi
            done
        done
        echo
    done
} >"$out.tmp"
mv "$out.tmp" "$out"
echo "wrote $out"
