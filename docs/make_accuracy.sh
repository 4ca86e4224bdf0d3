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
top() {  # top JSON KEY: a top-level figure of a body with a surface (its arrays and objects cut off)
    sed -E 's/,"(channels|surface|worst_eye)".*//; s/.*"'"$2"'":("[^"]*"|[^,}]*).*/\1/' <<<"$1" | tr -d '"'
}
nested() {  # nested JSON OBJECT KEY: a figure of one of the surface's objects (fields, textured_fields, texels)
    sed -E 's/.*"'"$2"'":\{([^}]*)\}.*/\1/; s/.*"'"$3"'":([^,}]*).*/\1/' <<<"$1"
}

# The worst over several runs of fxr compare (each a string of its options, the model's first) of a
# body with a surface: one table row's figures after LABEL. textured: coverage %, other face %,
# texels other % and far %, same texel max step, within 1 %, mean step; materials: coverage %,
# other face %, shading max err, within 1 %, mean, fields max step, within 1 %.
surface_row() {
    local kind=$1 label=$2 run json
    shift 2
    for run in "$@"; do
        read -ra args <<<"$run"
        json=$("$fxr" compare "${args[@]}" 2>/dev/null)
        if [ "$kind" = textured ]; then
            echo "$(top "$json" covered_int) $(top "$json" coverage_mismatch) $(top "$json" face_mismatch)" \
                 "$(nested "$json" texels other_ratio) $(nested "$json" texels far_ratio)" \
                 "$(nested "$json" textured_fields max_step) $(nested "$json" textured_fields within_1) $(nested "$json" textured_fields mean_step)"
        else
            echo "$(top "$json" covered_int) $(top "$json" coverage_mismatch) $(top "$json" face_mismatch)" \
                 "$(top "$json" max_abs_err_shading) $(top "$json" within_1_shading) $(top "$json" mean_abs_err_shading)" \
                 "$(nested "$json" fields max_step) $(nested "$json" fields within_1)"
        fi
    done | awk -v kind="$kind" -v label="$label" '
        function most(k, v) { if (NR == 1 || v > w[k]) w[k] = v }
        function least(k, v) { if (NR == 1 || v < w[k]) w[k] = v }
        { c = $1 > 0 ? $1 : 1; most("cov", 100 * $2 / c); most("face", 100 * $3 / c)
          if (kind == "textured") { most("other", 100 * $4); most("far", 100 * $5); most("max", $6); least("w1", 100 * $7); most("mean", $8) }
          else { most("smax", $4); least("sw1", 100 * $5); most("smean", $6); most("fmax", $7); least("fw1", 100 * $8) } }
        END { if (kind == "textured")
                  printf "| %s | %.3f | %.3f | %.2f | %.3f | %.3f | %.3f | %.3f |\n", label, w["cov"], w["face"], w["other"], w["far"], w["max"], w["w1"], w["mean"]
              else
                  printf "| %s | %.3f | %.3f | %d | %.3f | %.3f | %.3f | %.3f |\n", label, w["cov"], w["face"], w["smax"], w["sw1"], w["smean"], w["fmax"], w["fw1"] }'
}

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
    models=tests/data/models/textured
    echo "## Surfaces: textures, materials, vertex colours"
    echo
    echo "Made by \`docs/make_accuracy.sh\` with \`fxr compare MODEL --grid 4\` (4 eyes orbiting the default"
    echo "eye (2,1.5,3) at its distance, the default view's fitted square: sine of the elevation 0.675,"
    echo "0.225, -0.225, -0.675) and the options of each row; checker_plane from three grazing eyes"
    echo "(\`--eye 0,0.25,2.5\`, \`2.4,0.3,0.6\`, \`-1.8,0.2,-1.8\`), cornell_box from four in front of its"
    echo "open side (\`--eye 0,0,-3\`, \`0.8,0.5,-2.8\`, \`-0.9,-0.3,-2.8\`, \`0.3,1,-2.7\`); each figure is the"
    echo "worst over the eyes, 240x240. tests/integration/accuracy_textures_test.cpp holds the same scenes"
    echo "to the bounds below. A body with a surface is lit on three channels and measured in the RGB565"
    echo "fields the core writes (compare_command.hpp):"
    echo
    echo "- **texels**: over the pixels that show the same textured face in both (faces thinner than half"
    echo "  a pixel left aside), **other**: the share whose sample point falls in another texel than the"
    echo "  reference's (in %), **far**: more than one texel step away on either axis (one step: across"
    echo "  the texture's edge under repeat). The core's texel is found by rendering the body with"
    echo "  textures whose texels hold their own indices."
    echo "- **same texel**: the RGB565 fields of the pixels whose sample points fall in the same texel"
    echo "  in both, the core's against the reference's unrounded sample times its level, in steps of"
    echo "  each field (1/31 of red's and blue's range, 1/63 of green's): the largest, the share within"
    echo "  one step (%), the mean. The core rounds to whole fields: half a step is its floor."
    echo "- **shading** (materials, vertex colours): the 0-255 levels of the pixels that show the same"
    echo "  face, as in the tables above (max err, within 1 %, mean); **fields**: their RGB565 fields as"
    echo "  above (the largest, within one step %)."
    echo
    echo "Bounds the tests hold at every eye: coverage 0.1 % and other face 1.5 % (as above); texels far"
    echo "0; texels other 0.5 % (numbered_cube, uv_sphere), 8.5 % (checker_plane at its grazing eyes),"
    echo "0.3 % (spot); nearest sampling's same texel max step 0.75 and within one step at every pixel;"
    echo "bilinear's max step 2.5, 3.5, 3, 3 and within one step at 98, 89, 97, 97 % (numbered_cube,"
    echo "checker_plane, uv_sphere, spot); materials and vertex colours: shading max err 1, within 1"
    echo "99.9 %, mean 0.1 (unlit 0.9: 255 Kd is a tie of the rounding, three_materials' Kd 0.9 gives"
    echo "229.5), fields max step 0.75 and within one step everywhere."
    echo
    echo "A sample point falls in the neighbouring texel where the exact point lies within the core's"
    echo "error of a texel's edge: the division by q (docs/textures.md: a relative 2^-14 of the face's"
    echo "own texel extent, plus a unit of 2^-16 texel at the nearest corner) and the planes' stepping"
    echo "of s q, t q and q in 16.16 texels from each face's smallest texel (a rounding of 2^-17 texel"
    echo "a pixel). checker_plane's far texels are a fraction of a pixel along the view: there a point"
    echo "is always near an edge. Before the 16.16 coordinates (24.8 from whole periods of the texture)"
    echo "the stepping drifted 1/512 texel a pixel and the neighbour's share reached 30 % on"
    echo "numbered_cube's large faces; the float reference's comparison found it."
    echo
    echo "### Textures"
    echo
    echo "| body | mode | sampling | mapping | coverage % | other face % | texels: other % | texels: far % | same texel: max step | same texel: within 1 % | same texel: mean step |"
    echo "|---|---|---|---|---|---|---|---|---|---|---|"
    for body in numbered_cube checker_plane uv_sphere spot; do
        case $body in
            checker_plane) runs=("--eye 0,0.25,2.5" "--eye 2.4,0.3,0.6" "--eye -1.8,0.2,-1.8") ;;
            spot) runs=("--texture $models/spot_grid.png --grid 4") ;;
            *) runs=("--grid 4") ;;
        esac
        for mode in flat gouraud phong; do
            for sampling in nearest bilinear; do
                for mapping in perspective linear; do
                    options="--mode $mode --sampling $sampling --texture-mapping $mapping"
                    surface_row textured "$body | $mode | $sampling | $mapping" "${runs[@]/#/$models/$body.obj $options }"
                done
            done
        done
    done
    echo
    echo "### Materials and vertex colours"
    echo
    echo "Lighting: **one channel** the default light; **four lights** \`--rgb --color ffffff --ambient"
    echo "255,0.15 --diffuse 255,0.6 --specular 0.35,24 --light -2,4,5:ff503c --sun 1,1,1:3cdc5a --light"
    echo "2,-1,3:285aff --sun -1,-0.5,2:787878\` (white: rgb lighting takes the surface colour into ka and"
    echo "kd; the materials' own Ks and Ns where they give them); **frame-max** \`--ambient 255,0.4"
    echo "--diffuse 255,1 --range frame-max\`; **unlit** \`--textures unlit\`."
    echo
    echo "| body | mode | lighting | coverage % | other face % | shading: max err | shading: within 1 % | shading: mean | fields: max step | fields: within 1 % |"
    echo "|---|---|---|---|---|---|---|---|---|---|"
    four_lights="--rgb --color ffffff --ambient 255,0.15 --diffuse 255,0.6 --specular 0.35,24 --light -2,4,5:ff503c --sun 1,1,1:3cdc5a --light 2,-1,3:285aff --sun -1,-0.5,2:787878"
    for body in three_materials cornell_box cube-vertexcol; do
        case $body in
            cornell_box) runs=("--eye 0,0,-3" "--eye 0.8,0.5,-2.8" "--eye -0.9,-0.3,-2.8" "--eye 0.3,1,-2.7") ;;
            *) runs=("--grid 4") ;;
        esac
        for mode in flat gouraud phong; do
            for lighting in "one channel" "four lights" frame-max unlit; do
                case $lighting in
                    "one channel") options="" ;;
                    "four lights") options=$four_lights ;;
                    frame-max) options="--ambient 255,0.4 --diffuse 255,1 --range frame-max" ;;
                    unlit) options="--textures unlit" ;;
                esac
                surface_row materials "$body | $mode | $lighting" "${runs[@]/#/$models/$body.obj --mode $mode $options }"
            done
        done
    done
    echo
} >"$out.tmp"
mv "$out.tmp" "$out"
echo "wrote $out"
