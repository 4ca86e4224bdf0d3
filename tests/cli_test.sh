#!/usr/bin/env bash
# The fxr CLI as a user runs it: exit codes, messages on stderr, and files written whole or not at
# all. Usage: cli_test.sh PATH/TO/fxr TEST_DATA_DIR
set -u
# shellcheck source=support/cli_checks.sh
source "$(dirname "$0")/support/cli_checks.sh"
start "$1" "$2"
cd "$work" || exit 1

run 0 --help
check "--help lists render" grep -q render out
run 0 --version
check "--version prints a version" grep -Eq '^fxr [0-9]+\.[0-9]+\.[0-9]+$' out
run 2
run 2 frobnicate
check "unknown command named" grep -q frobnicate err
run 0 render --help
check "render --help shows options" grep -q -- --mode out

# The conventions people type without thinking: help as a command, -v, --opt=value, and for a typo
# the nearest name and one line pointing to --help (not the whole usage).
run 0 help
check "help is --help" diff -q out <("$fxr" --help)
for command in render compare bake info; do
    run 0 help "$command"
    check "help $command is $command --help" diff -q out <("$fxr" "$command" --help)
done
run 0 help -h
check "help -h is --help" diff -q out <("$fxr" --help)
run 2 help rendr
check "help of an unknown command suggests the nearest" grep -qF "fxr: unknown command 'rendr' (did you mean render?)" err
run 2 help render info
check "help takes one command" grep -qF "fxr help: one command at most" err
run 0 -v
check "-v is --version" diff -q out <("$fxr" --version)
for typo in rendr comapre infoo bak; do
    run 2 "$typo"
    check "unknown command '$typo': a suggestion" grep -qE "^fxr: unknown command '$typo' \(did you mean (render|compare|info|bake)\?\)$" err
    check "unknown command '$typo': two lines, the second pointing to --help" \
        test "$(sed -n 2p err)" = "Try 'fxr --help' for more information." -a "$(wc -l <err)" -eq 2
done
run 2 -version
check "-version: did you mean --version" grep -qF "unknown command '-version' (did you mean --version?)" err
run 2 render --mdoe flat
check "render --mdoe: did you mean --mode" grep -qxF "fxr render: unknown option --mdoe (did you mean --mode?)" err
check "render --mdoe: one line to --help, no usage" test "$(tail -n +2 err)" = "Try 'fxr render --help' for more information."
for args in "render --sise 64x48" "render -size 64x48" "render --Size 64x48" "compare --gird 2" "compare --pnaels" \
            "info --jsno" "bake --nmae x -o x.h" "render --backgrond 000000" "compare --prespective"; do
    # shellcheck disable=SC2086
    run 2 $args
    check "'$args': a suggestion" grep -q "(did you mean --[a-z-]*?)$" err
    check "'$args': two lines" test "$(wc -l <err)" -eq 2
done
run 2 render --bogus 1
check "no suggestion when nothing is close" not grep -q "did you mean" err
run 2 render -x 1
check "no suggestion for a one-letter option" not grep -q "did you mean" err
for args in "render --mode shiny" "render --size" "compare --grid 0" "info a.obj b.obj" "bake" "render --scene"; do
    # shellcheck disable=SC2086
    run 2 $args
    check "usage error '$args': two lines, the second pointing to --help" \
        test "$(wc -l <err)" -eq 2 -a "$(sed -n 2p err)" = "Try 'fxr ${args%% *} --help' for more information."
done
run 0 render --size=64x48 --mode=flat --output=eq.ppm --eye=-1,1,3
check "--opt=value: the size" test "$(head -c 13 eq.ppm | tr '\n' ' ')" = "P6 64 48 255 "
run 0 render --size 64x48 --mode flat -o spaced.ppm --eye -1,1,3
check "--opt=value renders what --opt value does" cmp -s eq.ppm spaced.ppm
rm -f eq.ppm spaced.ppm
# Options apply in the order given, however spelt: a preset, then what overrides it.
run 0 render --preset=bench --size=64x48 -o late.ppm
check "--size=... after --preset=bench wins" test "$(head -c 13 late.ppm | tr '\n' ' ')" = "P6 64 48 255 "
run 0 render --size=64x48 --preset=bench -o early.ppm
check "--preset=bench after --size=... wins" test "$(head -c 15 early.ppm | tr '\n' ' ')" = "P6 240 240 255 "
rm -f late.ppm early.ppm

# The built-in body, default output name, and a PPM of the right size.
run 0 render
check "default output fxr.ppm" test -f fxr.ppm
check "PPM header 240x240" test "$(head -c 15 fxr.ppm | tr '\n' ' ')" = "P6 240 240 255 "
check "PPM size" test "$(stat -c %s fxr.ppm)" -eq $((15 + 240 * 240 * 3))
rm -f fxr.ppm

run 0 render "$data/models/fer/teddy.obj" --size 320x240 --mode flat -o teddy.ppm --png
check "PPM and PNG beside it" no_files_but teddy.ppm teddy.png
check "PNG signature" test "$(head -c 8 teddy.png | od -An -tx1 | tr -d ' \n')" = 89504e470d0a1a0a
rm -f teddy.ppm teddy.png
run 0 render "$data/models/real/bunny.obj" -o bunny.png --mode wire --fov 40 --eye 0,0.5,3.5
check "PNG by extension only" no_files_but bunny.png
rm -f bunny.png

# Bad usage: exit 2, a message naming the problem, no file.
for args in "--mode shiny" "--size 0x240" "--size 5000x10" "--size 240" "--eye 1,2" "--eye 1,2,x" \
            "--eye 2000,0,0" "--fov 180" "--fov 0" "--ambient 300,0.5" "--ambient 100,1.5" "--diffuse 100" \
            "--color 12345" "--color gggggg" "--cull sometimes" "--bogus 1" "-o" "a.obj b.obj"; do
    # shellcheck disable=SC2086
    run 2 render $args
    check "usage error for '$args' leaves no file" no_files_but
    check "usage error for '$args' says why" grep -q "fxr render:" err
done

# Runtime failures: exit 1, a message with the path (and line), no file.
run 1 render no-such-file.obj
check "missing file named" grep -q "no-such-file.obj" err
check "missing file leaves nothing" no_files_but
mkdir adir
run 1 render adir
check "directory refused" grep -q "adir: not a regular file" err
rmdir adir
printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf 1 2 9\n' >bad.obj
run 1 render bad.obj
check "bad index reported with file:line" grep -q "bad.obj:5:" err
printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1.2.3 0 0\nf 1 2 3\n' >num.obj
run 1 render num.obj
check "bad number reported with file:line" grep -q "num.obj:4:" err
printf 'v 1 1 1\nv 1 1 1\nv 1 1 1\nf 1 2 3\n' >point.obj
run 1 render point.obj
check "zero extent reported" grep -q "point.obj: .*zero extent" err
check "failures leave no image" no_files_but bad.obj num.obj point.obj
rm -f bad.obj num.obj point.obj
run 1 render --eye 0,0,0
check "eye at the view point refused" grep -q "view point" err
run 1 render -o no-such-dir/out.ppm
check "unwritable output reported" grep -q "no-such-dir/out.ppm" err
check "unwritable output leaves nothing" no_files_but

# fxr compare: one JSON line on stdout, the heat map written whole, usage errors leave nothing.
run 0 compare --help
check "compare --help shows --grid" grep -q -- --grid out
run 0 compare --size 64x48
check "compare prints one line" test "$(wc -l <out)" -eq 1
check "compare prints a JSON object" grep -q '^{.*}$' out
check "compare names the built-in body" grep -q '"model":"<built-in cow>"' out
check "compare writes no file" no_files_but
run 0 compare "$data/models/fer/kocka.obj" --mode flat --size 64x64 --diff heat.ppm
check "compare --diff writes the PPM" test "$(head -c 13 heat.ppm | tr '\n' ' ')" = "P6 64 64 255 "
check "compare --diff PPM size" test "$(stat -c %s heat.ppm)" -eq $((13 + 64 * 64 * 3))
check "compare --diff writes only the map" no_files_but heat.ppm
rm -f heat.ppm
run 0 compare --mode wire --size 48x48 --grid 3 --diff heat.png
check "compare --diff by extension: PNG" test "$(head -c 8 heat.png | od -An -tx1 | tr -d ' \n')" = 89504e470d0a1a0a
check "compare --grid reports worst eyes" grep -q '"positions":3,.*"worst_eye":{' out
number='-?[0-9][0-9.e+-]*'
check "compare: the eye is an array of three numbers" grep -qE "\"eye\":\[$number,$number,$number\]" out
check "compare --grid: every worst eye is an array of three numbers" \
    test "$(grep -oE "\"[a-z0-9_]+\":\[$number,$number,$number\]" out | grep -vc '^"eye"')" -eq 17
check "compare --grid: no worst eye as a string" not grep -qE '"worst_eye":\{[^}]*:"' out
check "compare in wire mode: no face_mismatch" not grep -q face_mismatch out
rm -f heat.png
for args in "--bogus 1" "--grid 0" "--grid x" "--diff heat.bmp" "--diff" "-o x.ppm" "--png" "--mode shiny --diff heat.ppm"; do
    # shellcheck disable=SC2086
    run 2 compare $args
    check "compare usage error for '$args' leaves no file" no_files_but
    check "compare usage error for '$args' says why" grep -q "fxr compare:" err
    check "compare usage error for '$args' prints nothing on stdout" test ! -s out
done
run 1 compare no-such-file.obj --diff heat.ppm
check "compare: missing file named" grep -q "no-such-file.obj" err
printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf 1 2 9\n' >bad.obj
run 1 compare bad.obj --diff heat.ppm
check "compare: bad index reported with file:line" grep -q "bad.obj:5:" err
rm -f bad.obj
run 1 compare --eye 0,0,0 --diff heat.ppm
check "compare: eye at the view point refused" grep -q "view point" err
run 1 compare --size 16x16 --diff no-such-dir/heat.ppm
check "compare: unwritable map reported" grep -q "no-such-dir/heat.ppm" err
check "compare failures leave nothing" no_files_but

# The two PSNRs on a Gouraud scene: the levels' (the shading alone) well above the RGB565 image's.
json_number() { sed -nE "s/.*\"$1\":(-?[0-9][0-9.e+-]*).*/\1/p" out; }  # json_number KEY: a number's text
run 0 compare --size 64x64 --mode gouraud --grid 2
levels=$(json_number psnr_levels_db) rgb565=$(json_number psnr_rgb565_db)
check "compare: psnr_levels_db is a number ($levels)" test -n "$levels"
check "compare: psnr_rgb565_db is a number ($rgb565)" test -n "$rgb565"
check "compare: levels PSNR $levels dB above RGB565 PSNR $rgb565 dB" awk -v a="$levels" -v b="$rgb565" 'BEGIN { exit !(a > b + 3) }'
check "compare: no psnr_db of old" not grep -q '"psnr_db"' out
check "compare in gouraud: face_mismatch reported" grep -qE '"face_mismatch":[0-9]+,' out
check "compare in gouraud: face_mismatch's worst eye" grep -qE "\"face_mismatch\":\[$number,$number,$number\]" out

# compare --panels: three pictures side by side
run 0 compare "$data/models/fer/kocka.obj" --mode flat --diff panels.png --panels
check "panels PNG written" test -s panels.png
check "panels are three frames wide" test "$(od -An -tu1 -j16 -N4 panels.png | awk '{print $1 * 16777216 + $2 * 65536 + $3 * 256 + $4}')" -eq 720
rm -f panels.png

# compare --reference opengl: the scene drawn by OpenGL (OSMesa), or one line where it cannot be.
run 2 compare --reference vulkan
check "compare --reference: the two names" grep -q "(float or opengl)" err
run 0 compare --reference float --size 32x32
check "compare --reference float names it" grep -q '"reference":"float"' out
if "$fxr" compare --reference opengl --size 1x1 >/dev/null 2>&1; then
    run 0 compare "$data/models/fer/kocka.obj" --reference opengl --mode flat --size 64x64 --diff gl.png --panels
    check "compare --reference opengl names it and its renderer" grep -q '"reference":"opengl","renderer":"' out
    check "compare --reference opengl: the cube's coverage" grep -q '"coverage_iou":1.0,' out
    check "compare --reference opengl: panels written" test -s gl.png
    rm -f gl.png
    for refused in "--mode phong:phong" "--ortho 0:--ortho" "$data/models/textured/checker_plane.obj:--textures off"; do
        # shellcheck disable=SC2086
        run 2 compare --reference opengl --size 32x32 ${refused%%:*}
        check "compare --reference opengl refuses '${refused%%:*}' in one line" test "$(wc -l <err)" -eq 1
        check "compare --reference opengl refusal names ${refused#*:}" grep -qF -- "${refused#*:}" err
        check "compare --reference opengl refusal prints nothing on stdout" test ! -s out
    done
else
    run 1 compare --reference opengl --size 32x32
    check "compare --reference opengl without OSMesa: one line" test "$(wc -l <err)" -eq 1
    check "compare --reference opengl without OSMesa names the packages" grep -q "libosmesa6-dev and libglu1-mesa-dev" err
fi
check "compare --reference leaves nothing" no_files_but

# Winding: fxr info reports, render and compare repair by default, --winding trust keeps the file.
run 0 --help
check "--help lists info" grep -q "info " out
run 0 info --help
check "info --help shows --json" grep -q -- --json out
run 0 render --help
check "render --help shows --winding" grep -q -- --winding out
run 0 info "$data/models/fer/kocka.obj"
check "info: the cube's counts" grep -q "^vertices: 8$" out
check "info: the cube's bounds" grep -qF "bounds: x 0 .. 1, y 0 .. 1, z 0 .. 1" out
check "info: the cube is one closed part" grep -qF "parts: 1 (1 closed, 0 open), 0 inward" out
check "info: the cube needs nothing" grep -qF "repair: 0 faces turned over" out
check "info writes no file" no_files_but
awk '$1 == "f" { print "f", $2, $4, $3; next } { print }' "$data/models/fer/kocka.obj" >inward.obj
run 0 info inward.obj
check "info: an inward cube" grep -qF "parts: 1 (1 closed, 0 open), 1 inward" out
check "info: an inward cube is turned over" grep -qF "repair: 12 faces turned over" out
run 0 info inward.obj --json
check "info --json prints one line" test "$(wc -l <out)" -eq 1
check "info --json: the part" grep -qF '"part_list":[{"first_face":0,"faces":12,"closed":true,"orientable":true,"volume":"inward"' out
check "info --json: the bounds as numbers" grep -qF '"bounds":{"min":[0,0,0],"max":[1,1,1]}' out
printf 'v -0.1 0 0\nv 1073741823.5 0 0\nv 0 2.25 0\nf 1 2 3\n' >wide.obj
run 0 info wide.obj --json
check "info --json: fractional bounds as their shortest decimals" grep -qF '"bounds":{"min":[-0.1,0,0],"max":[1073741823.5,2.25,0]}' out
cp wide.obj "$(printf 'bad\377name.obj')"
run 0 info "$(printf 'bad\377name.obj')" --json
check "info --json: a file name that is not UTF-8 gets U+FFFD" grep -qF "\"model\":\"$(printf 'bad\357\277\275name.obj')\"" out
rm -f wide.obj "$(printf 'bad\377name.obj')"
run 0 render inward.obj --mode flat -o repaired.ppm
run 0 render "$data/models/fer/kocka.obj" --mode flat -o outward.ppm
run 0 render inward.obj --mode flat --winding trust -o trusted.ppm
check "render repairs an inward cube to the outward one's frame" cmp -s repaired.ppm outward.ppm
check "render --winding trust keeps the file's winding" not cmp -s trusted.ppm outward.ppm
rm -f repaired.ppm outward.ppm trusted.ppm
run 0 compare inward.obj --size 32x32
check "compare reports the winding policy" grep -qF '"winding":"repair"' out
run 0 compare inward.obj --size 32x32 --winding trust
check "compare --winding trust" grep -qF '"winding":"trust"' out
check "compare with the file's winding: the reference draws the same faces" grep -q '"coverage_mismatch":0,' out
rm -f inward.obj
run 1 info bad.obj
check "info: a missing file named" grep -q "fxr info: bad.obj" err
run 2 info a.obj b.obj
check "info: two models refused" grep -q "more than one model" err

# Welding: a mesh converted from STL (every triangle three vertices of its own) is welded back and
# drawn as the shared mesh is; --no-weld keeps it apart (open parts, faceted, two-sided).
awk '$1 == "v" { v[++n] = $0; next } $1 == "f" { print v[$2]; print v[$3]; print v[$4]; print "f -3 -2 -1" }' \
    "$data/models/real/bunny.obj" >unwelded.obj
run 0 info unwelded.obj
check "info: an unwelded mesh is welded" grep -qF "vertices: 1839 (welded from 11022: no face shared a vertex" out
check "info: welded, the bunny is one closed part" grep -qF "parts: 1 (1 closed, 0 open)" out
run 0 info unwelded.obj --json
check "info --json: the weld" grep -qF '"weld":{"welded":true,"unshared":true,"vertices_before":11022,"vertices_after":1839}' out
run 0 info unwelded.obj --no-weld
check "info --no-weld: every face its own part" grep -qF "parts: 3674 (0 closed, 3674 open)" out
run 0 render unwelded.obj -o welded.ppm
run 0 render "$data/models/real/bunny.obj" -o shared.ppm
run 0 render unwelded.obj --no-weld -o apart.ppm
check "render welds an unwelded mesh into the shared mesh's frame" cmp -s welded.ppm shared.ppm
check "render --no-weld draws it apart" not cmp -s apart.ppm shared.ppm
check "render --no-weld: its open faces counted as two-sided" grep -qF "3674 faces (3674 two-sided: open parts, drawn from behind too; --open one-sided culls them): " out
run 0 render "$data/models/real/bunny.obj" -o shared.ppm
check "a closed body: no two-sided count" grep -qF " 3674 faces: " out
run 0 info "$data/models/real/teapot.obj" --weld
check "info --weld merges the teapot's seams" grep -qF "vertices: 529 (welded from 792: --weld)" out
rm -f unwelded.obj welded.ppm shared.ppm apart.ppm

# Polygons: concave ones ear-clipped (a fan would fill the star's notches), counted by fxr info.
run 0 info "$data/models/made/star_prism.obj"
check "info: the star's caps are concave" grep -qF "polygons: 12 of four or more corners: 2 concave (ear-clipped), 0 non-simple" out
check "info: the star prism is closed" grep -qF "parts: 1 (1 closed, 0 open), 0 inward" out
run 0 info "$data/models/made/star_prism.obj" --json
check "info --json: the polygons" grep -qF '"polygons":{"count":12,"concave":2,"non_simple":0,"flat":0,"unchecked":0}' out

# Per-corner data, materials and textures (tests/data/models/textured): fxr info lists them, and a
# texture it cannot read is reported, not fatal.
textured=$data/models/textured
run 0 info "$textured/numbered_cube.obj"
check "info: the cube's vt" grep -qF "per-corner data: 24 texture coordinates (vt), normals (vn) not read, 0 coloured vertices, smoothing groups no" out
check "info: the cube's vt are used" grep -qF "  texture coordinates: used; normals: computed from the faces (--normals file reads the file's)" out
check "info: the cube's seams split 8 vertices into 19" grep -qF "  vertices: 8 before the split, 19 after" out
check "info: the cube's material, file:line" grep -qF "  0 numbers ($textured/numbered_cube.mtl:2): 12 faces, Ka 1, Kd 1, Ks 0, Ns 1, texture 0" out
check "info: the cube's texture, its size and addressing" grep -qF "  0 $textured/numbered_cube.png ($textured/numbered_cube.mtl:6): 192x128, nearest, repeat" out
check "info: nothing read and not used" not grep -q "read and not used" out
run 0 info "$textured/numbered_cube.obj" --json
check "info --json: the corners" grep -qF '"corners":{"texcoords":24,"normals":null,"colored_vertices":0,"colors_clamped":0,"smoothing_groups":false,"uvs":true,"textured":true,"normals_used":false,"corners_without_uv":0,"corners_without_normal":0,"vertices_before_split":8,"vertices_after_split":19}' out
check "info --json: the library" grep -qF "\"material_libraries\":[{\"name\":\"numbered_cube.mtl\",\"path\":\"$textured/numbered_cube.mtl\",\"found\":true}]" out
check "info --json: the material" grep -qF "\"materials\":[{\"name\":\"numbers\",\"library\":\"$textured/numbered_cube.mtl\",\"line\":2,\"faces\":12,\"ka\":[1.0,1.0,1.0],\"kd\":[1.0,1.0,1.0],\"ks\":[0.0,0.0,0.0],\"ns\":1,\"texture\":0,\"clamped\":0}]" out
check "info --json: the texture" grep -qF "\"textures\":[{\"path\":\"$textured/numbered_cube.png\",\"named_at\":\"$textured/numbered_cube.mtl:6\",\"file\":\"found\",\"problem\":null,\"width\":192,\"height\":128,\"sampling\":\"nearest\",\"wrap\":\"repeat\",\"transparent\":false}]" out
run 0 info "$textured/three_materials.obj"
check "info: three materials, each with its faces" test "$(grep -cE '^  [0-2] (red|green|blue) \(' out)" -eq 3
check "info: red's colours, Ks and Ns" grep -qF "  0 red ($textured/three_materials.mtl:2): 8 faces, Ka 0.9 0.1 0.1, Kd 0.9 0.1 0.1, Ks 0.5, Ns 32, no texture" out
check "info: materials split the prism's 12 vertices" grep -qF "  vertices: 12 before the split, 36 after" out
check "info: d and illum read and not used" grep -qxF "  material statements d, illum" out
run 0 info "$textured/three_materials.obj" --json
check "info --json: d and illum counted" grep -qF '"material_statements":["d","illum"],"material_statement_lines":6' out
run 0 info "$textured/cube-vertexcol.obj" --json
check "info --json: coloured vertices" grep -qF '"colored_vertices":8' out
run 0 info "$textured/smoothing-group-two-squares.obj"
check "info: smoothing groups" grep -qF "smoothing groups yes" out
run 0 info "$textured/spot.obj"
check "info: spot's vt are read and not used" grep -qF "  3,225 texture coordinates (vt: no material has a texture" out
run 0 info "$textured/spot.obj" --json
check "info --json: spot's vt counted as not used" grep -qF '"unused":{"texcoords":3225,' out
run 0 info "$textured/cornell_box.obj"
check "info: the light's values clamped" grep -qF "  1 light ($textured/cornell_box.mtl:21): 2 faces, Ka 1, Kd 1, Ks 0, Ns 1, no texture (3 values clamped)" out
for case in "missing_texture:absent.png:missing" "not_png_texture:not_a_png.png:unreadable: not a PNG or binary PPM (P6) image" \
            "truncated_texture:truncated.png:unreadable: damaged or truncated PNG"; do
    IFS=: read -r model file state <<<"$case"
    run 0 info "$textured/$model.obj"
    check "info: $file is $state" grep -qF "  0 $textured/$file ($textured/$model.mtl:6): $state" out
done
run 0 info "$textured/missing_texture.obj" --json
check "info --json: a missing texture" grep -qF '"file":"missing","problem":"No such file or directory","width":null' out
run 0 info "$textured/missing_mtl.obj"
check "info: a missing library listed" grep -qxF "  $textured/nowhere.mtl: missing" out
check "info: a missing library read and not used" grep -qF "  material library $textured/nowhere.mtl (named on line 2) not found" out
check "info: its usemtl read and not used" grep -qF "  1 usemtl lines (a library not found)" out
run 0 info "$textured/missing_mtl.obj" --json
check "info --json: the missing library" grep -qF "\"missing_libraries\":[\"$textured/nowhere.mtl\"]" out
check "info --json: its usemtl counted" grep -qF '"usemtl_unresolved":1' out
printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nvn 0 0 1\nvn 1 1 1\nf 1//1 2//1 3//1\nf 1//2 2//2 4//2\n' >vn.obj
run 0 info vn.obj --normals file
check "info --normals file: the vn read and used" grep -qF "per-corner data: 0 texture coordinates (vt), 2 normals (vn), 0 coloured vertices" out
check "info --normals file: the file's normals" grep -qF "normals: the file's" out
check "info --normals file: the vn split the shared corners" grep -qF "  vertices: 4 before the split, 6 after" out
run 2 info vn.obj --normals vn
check "info --normals vn refused as render refuses it" grep -qF "bad value for --normals: 'vn' (computed or file)" err
rm -f vn.obj
check "info writes no file" no_files_but

# 4-bit grey (--pixels gray4): grey 17 n in every pixel, the background's luma as a nibble, the same
# frame in bands; --orbit turns the eye; bad values and an odd width refused, nothing written.
run 0 render "$data/models/fer/kocka.obj" --size 32x16 --pixels gray4 --background 000000 -o grey.ppm
check "gray4: every channel a grey 17 n" test "$(tail -c 1536 grey.ppm | od -An -v -tu1 | tr -s ' ' '\n' | awk 'NF && $1 % 17 { bad = 1 } END { print bad + 0 }')" = 0
check "gray4: the cube lit" test "$(tail -c 1536 grey.ppm | od -An -v -tu1 | tr -s ' ' '\n' | awk '$1 > 0' | wc -l)" -gt 100
run 0 render "$data/models/fer/kocka.obj" --size 32x16 --pixels gray4 --background 000000 --band-rows 3 -o banded.ppm
check "gray4 in bands: the same frame" cmp -s grey.ppm banded.ppm
run 0 render "$data/models/fer/kocka.obj" --size 32x16 --pixels gray4-bayer --background 000000 -o dithered.ppm
check "gray4-bayer: another frame" not cmp -s grey.ppm dithered.ppm
run 0 render "$data/models/fer/kocka.obj" --size 32x16 --pixels gray4 --background 000000 --orbit 30 -o turned.ppm
check "--orbit 30: another frame" not cmp -s grey.ppm turned.ppm
run 0 render "$data/models/fer/kocka.obj" --size 32x16 --pixels gray4 --background 000000 --orbit 360 -o around.ppm
check "--orbit 360: the frame of 0" cmp -s grey.ppm around.ppm
run 0 render "$data/models/fer/kocka.obj" --size 32x16 --pixels gray4 --background 808080 -o bright.ppm
check "gray4: the background's luma as its nibble (128 -> 8, grey 136)" test "$(tail -c 3 bright.ppm | od -An -tu1 | tr -s ' ')" = " 136 136 136"
rm -f grey.ppm banded.ppm dithered.ppm turned.ppm around.ppm bright.ppm

# '-' reads the model from standard input: the file's frame, named <stdin>.
run 0 render "$data/models/real/teapot.obj" -o file.ppm
"$fxr" render - -o piped.ppm <"$data/models/real/teapot.obj" >out 2>err
check "render -: exit 0" test $? -eq 0
check "render -: the file's frame" cmp -s file.ppm piped.ppm
check "render -: named <stdin>" grep -qF "wrote piped.ppm: <stdin>, " out
"$fxr" info - <"$data/models/fer/kocka.obj" >out 2>err
check "info -: the model read from standard input" grep -qxF "model: <stdin>" out
printf 'v 0 0 0\nf 1 2 3\n' | "$fxr" render - -o bad.ppm >out 2>err
check "render - of a bad model: its line" grep -qF "<stdin>:2: " err
rm -f file.ppm piped.ppm bad.ppm

# --up-axis: the teapot written z-up ((x, y, z) -> (x, -z, y), the decimals kept: a sign added or
# taken off) renders with --up-axis z as the y-up file does, bit for bit; without it, another frame.
negate() { case $1 in -*) printf '%s' "${1#-}" ;; *) printf '%s' "-$1" ;; esac; }
while read -r word x y z rest; do
    if [ "$word" = v ]; then echo "v $x $(negate "$z") $y"; else echo "$word $x $y $z $rest"; fi
done <"$data/models/real/teapot.obj" >teapot_z_up.obj
run 0 render "$data/models/real/teapot.obj" -o y_up.ppm
run 0 render teapot_z_up.obj --up-axis z -o z_up.ppm
check "--up-axis z: the z-up file's frame is the y-up file's" cmp -s y_up.ppm z_up.ppm
run 0 render teapot_z_up.obj -o z_up_as_y.ppm
check "without --up-axis the z-up file lies on its back" not cmp -s y_up.ppm z_up_as_y.ppm
run 2 render teapot_z_up.obj --up-axis w -o w.ppm
check "--up-axis w refused" grep -qF "bad value for --up-axis: 'w' (y, z, x, -y, -z or -x)" err
run 0 bake teapot_z_up.obj --up-axis z -o z.h
run 0 bake "$data/models/real/teapot.obj" -o y.h
check "bake --up-axis z: the y-up file's arrays" cmp -s <(grep -v "^// Generated\|^namespace\|^} // namespace" z.h) <(grep -v "^// Generated\|^namespace\|^} // namespace" y.h)
rm -f teapot_z_up.obj y_up.ppm z_up.ppm z_up_as_y.ppm z.h y.h
run 2 render --pixels gray5 -o x.ppm
check "--pixels gray5 refused" grep -qF "rgb565, gray4 or gray4-bayer" err
run 2 render --pixels gray4 --size 33x16 -o x.ppm
check "--pixels gray4 with an odd width refused" grep -qF "even width" err
run 2 render --orbit north -o x.ppm
check "--orbit north refused" grep -qF "(degrees, -3600 to 3600)" err
check "refused renders write nothing" no_files_but

finish
