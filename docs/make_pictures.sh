#!/usr/bin/env bash
# Renders the pictures of the README and docs/gallery.md with the fxr CLI: docs/make_pictures.sh [PATH/TO/fxr]
set -euo pipefail
cd "$(dirname "$0")/.."
fxr=${1:-build/release/fxr}
models=tests/data/models
out=docs/images
for body in fer/teddy real/bunny fer/frog fer/bull; do
    name=$(basename "$body")
    for mode in wire flat gouraud; do
        "$fxr" render "$models/$body.obj" --mode "$mode" -o "$out/${name}_$mode.png" >/dev/null
    done
done
"$fxr" render -o "$out/default.png" >/dev/null
"$fxr" render "$models/fer/teddy.obj" --size 320x240 --eye -1.5,0.8,2.5 --light 3,3,2 --color 9fc3e8 -o "$out/teddy_320x240.png" >/dev/null
"$fxr" render "$models/fer/dragon.obj" --eye 0.4,0.6,2.4 --color c8e0a0 --fov 45 -o "$out/dragon_fov45.png" >/dev/null
# Winding repair: the course's tsd00.obj as the file winds it (inside out) and repaired.
for winding in trust repair; do
    "$fxr" render "$models/fer/tsd00.obj" --size 320x240 --mode flat --winding "$winding" -o "$out/tsd00_$winding.png" >/dev/null
done
# Near-plane clipping: the eye inside teddy.
"$fxr" render "$models/fer/teddy.obj" --eye 0,0,0.1 --target 0,0,1 --cull none --mode flat -o "$out/teddy_inside.png" >/dev/null
# The full lighting model and Phong shading (the same scenes as tests/golden/ LightingGolden).
two_lights=(--light -2,4,5:ff8040 --light 3,1,2:4080ff --specular 0.6,32 --ambient 255,0.1)
"$fxr" render "$models/real/bunny.obj" --mode phong "${two_lights[@]}" -o "$out/bunny_phong_two_lights.png" >/dev/null
"$fxr" render "$models/real/bunny.obj" --mode gouraud "${two_lights[@]}" -o "$out/bunny_gouraud_two_lights.png" >/dev/null
"$fxr" render "$models/fer/teddy.obj" --mode phong --diffuse 255,0.5 --specular 0.3,64 -o "$out/teddy_phong_specular.png" >/dev/null
"$fxr" render "$models/fer/teddy.obj" --mode flat --light -2,4,5:ff0000 --light 2,4,5:00ff00 --sun 0,-1,1:0000ff \
    --sun 0,1,0:ffffff --ambient 255,0.3 --range frame-max -o "$out/teddy_flat_four_lights_frame_max.png" >/dev/null
"$fxr" render "$models/fer/frog.obj" --distance 0.25 --eye 0.6,0.8,1.8 -o "$out/frog_gouraud_distance.png" >/dev/null
for interpolation in screen perspective; do
    "$fxr" render "$models/fer/kocka.obj" --mode phong $([ "$interpolation" = perspective ] && echo --perspective) \
        --eye 0.9,1.2,1.7 --light 0.3,0.4,1.4 --specular 0.7,128 -o "$out/kocka_phong_$interpolation.png" >/dev/null
done
# Open parts: the course's teapot from above, two-sided (the default) and one-sided.
for open in two-sided one-sided; do
    "$fxr" render "$models/fer/teapot.obj" --eye 0.6,2.2,1.2 --open "$open" -o "$out/teapot_$open.png" >/dev/null
done
# Scenes of several bodies (docs/scenes.md).
"$fxr" render --scene tests/data/scenes/four.scene -o "$out/scene_four.png" >/dev/null
"$fxr" render --scene tests/data/scenes/ring.scene --eye 0,0.25,0 --target 1.2,0,0 --fov 70 --size 320x240 --mode flat \
    -o "$out/scene_ring.png" >/dev/null
# A boxy body and the view: the default (the lab's projection, its square fitted to the body's
# sphere, the eye at (2,1.5,3)); far away (flatter, the same size); the lab exercise's fixed square
# from the old default eye (1,1,3): one face, the near corners cropped.
"$fxr" render "$models/real/cube.obj" --mode flat -o "$out/cube_default.png" >/dev/null
"$fxr" render "$models/real/cube.obj" --mode flat --eye 20,15,30 -o "$out/cube_far.png" >/dev/null
"$fxr" render "$models/real/cube.obj" --mode flat --eye 1,1,3 --window 1.5 -o "$out/cube_lab_window.png" >/dev/null
# Meshes as files give them: concave polygons ear-clipped (the star prism's 10-gon caps), and a
# mesh converted from STL (every triangle its own three vertices) welded back, or kept apart.
"$fxr" render "$models/made/star_prism.obj" --mode flat --eye 0.5,0.8,3 -o "$out/star_prism_flat.png" >/dev/null
awk '$1 == "v" { v[++n] = $0; next } $1 == "f" { print v[$2]; print v[$3]; print v[$4]; print "f -3 -2 -1" }' \
    "$models/real/bunny.obj" >"$out/unwelded.obj"
"$fxr" render "$out/unwelded.obj" -o "$out/unwelded_welded.png" >/dev/null
"$fxr" render "$out/unwelded.obj" --no-weld -o "$out/unwelded_apart.png" >/dev/null
rm -f "$out/unwelded.obj"
# Textures and materials (docs/textures.md): the numbered cube in each lit mode and unlit; sampling
# up close (its texture resampled to 48x32 texels, 16 a face side); the checkerboard floor at a grazing view,
# perspective-correct and screen-linear; Keenan Crane's spot with a UV grid; materials, vertex
# colours, the Cornell box; and the orthographic projection.
tex=$models/textured
for mode in flat gouraud phong; do
    "$fxr" render "$tex/numbered_cube.obj" --mode "$mode" --eye -1.6,1.4,2.6 --specular 0.4,32 -o "$out/numbered_cube_$mode.png" >/dev/null
done
"$fxr" render "$tex/numbered_cube.obj" --textures unlit --eye -1.6,1.4,2.6 -o "$out/numbered_cube_unlit.png" >/dev/null
for sampling in nearest bilinear; do
    "$fxr" render "$tex/numbered_cube.obj" --texture-size 48 --sampling "$sampling" --eye 0.6,0.8,3.6 --target 0,0,1 --fov 40 \
        -o "$out/numbered_cube_close_$sampling.png" >/dev/null
done
for mapping in perspective linear; do
    "$fxr" render "$tex/checker_plane.obj" --mode flat --eye 0,0.5,1.6 --target 0,0,-0.3 --fov 60 --texture-mapping "$mapping" \
        -o "$out/checker_$mapping.png" >/dev/null
done
"$fxr" render "$tex/spot.obj" --texture "$tex/spot_grid.png" --eye 1.6,0.8,2.4 --sampling bilinear -o "$out/spot_grid.png" >/dev/null
"$fxr" render "$tex/three_materials.obj" --mode phong --light -2,4,5:ffe8d0 -o "$out/three_materials_phong.png" >/dev/null
"$fxr" render "$tex/cube-vertexcol.obj" --eye -2,2.2,-3 --light -1,4,-5 -o "$out/cube_vertexcol.png" >/dev/null
"$fxr" render "$tex/cornell_box.obj" --eye 0,0,-3 --light 0,0.9,-0.5 --ambient 255,0.3 -o "$out/cornell_box.png" >/dev/null
"$fxr" render "$tex/uv_sphere.obj" --sampling bilinear --eye 1.5,1.2,2.8 -o "$out/uv_sphere.png" >/dev/null
"$fxr" render "$tex/numbered_cube.obj" --ortho 0 --eye 2,2,2 -o "$out/numbered_cube_ortho.png" >/dev/null
echo "pictures written to $out"
# The examples' frames (examples/): the smallest program's (the default scene and target: fxr
# render's defaults) and obj_text's scene, both as fxr render draws them (tests/examples checks that
# the programs do too).
"$fxr" render "$models/real/teapot.obj" -o "$out/example_smallest.png" >/dev/null
"$fxr" render "$models/real/teapot.obj" --size 320x240 --eye 0.9,1.2,2.6 --fov 40 --mode phong --light -2,3,4:ffdcb4 \
    --sun 1,0.2,-0.5:3c5aff --ambient 255,0.1 --specular 0.5,32 --color ffffff --background 181c18 \
    -o "$out/example_obj_text.png" >/dev/null
# A body turned under a fixed light (--turn, fxr::turned_body) beside the eye orbited (--orbit):
# the lights turn with the body, and its back is dark.
"$fxr" render "$models/real/cow.obj" --turn 150 -o "$out/cow_turned.png" >/dev/null
"$fxr" render "$models/real/cow.obj" --orbit -150 -o "$out/cow_orbited.png" >/dev/null
# An animation (fxr render --turntable): the bunny turning under two lights, Phong, 24 frames.
"$fxr" render "$models/real/bunny.obj" --size 160x160 --mode phong --light -2,4,5 --light 2,3,-5 --diffuse 255,0.6 \
    --specular 0.3,32 --eye 2,1.2,3 --turntable 24 -o "$out/bunny_turntable.gif" >/dev/null
