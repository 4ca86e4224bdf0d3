#!/usr/bin/env bash
# Renders the README's pictures with the fxr CLI: docs/make_pictures.sh [PATH/TO/fxr]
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
echo "pictures written to $out"
