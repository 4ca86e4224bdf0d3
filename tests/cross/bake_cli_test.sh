#!/usr/bin/env bash
# `fxr bake` as a user runs it: the header written, the name it declares, and every bad usage or
# input refused with a message, the right exit status and no file left behind.
# Usage: bake_cli_test.sh PATH/TO/fxr TEST_DATA_DIR
set -u
# shellcheck source=../support/cli_checks.sh
source "$(dirname "$0")/../support/cli_checks.sh"
start "$1" "$2"
cd "$work" || exit 1

run 0 bake --help
check "bake --help shows --name" grep -q -- --name out
run 0 --help
check "fxr --help lists bake" grep -q bake out

run 0 bake "$data/models/fer/tetrahedron.obj" -o tet.h
check "header written" no_files_but tet.h
check "default name from the file" grep -q "^namespace fxr::baked::tetrahedron {" tet.h
check "four vertices" grep -q "vertex_count = 4;" tet.h
check "the body view" grep -qE "inline constexpr Body body\{positions, triangles, face_normals, vertex_normals, \{\}, neighbours, \{\{-?[0-9]+, -?[0-9]+, -?[0-9]+\}, [0-9]+\}\};" tet.h
check "summary names the namespace" grep -q "fxr::baked::tetrahedron::body" out
rm -f tet.h

run 0 bake -o cow.h
check "built-in body baked as cow" grep -q "^namespace fxr::baked::cow {" cow.h
rm -f cow.h
run 0 bake "$data/models/fer/kocka.obj" --name cube_1 -o k.h
check "--name sets the namespace" grep -q "^namespace fxr::baked::cube_1 {" k.h
rm -f k.h
run 0 bake "$data/models/fer/kocka.obj" --name=cube_2 --output=k.h
check "--name=... --output=...: as --name ... -o ..." grep -q "^namespace fxr::baked::cube_2 {" k.h
rm -f k.h
run 2 bake "$data/models/fer/kocka.obj" --nmae cube -o k.h
check "a typo: the nearest option" grep -qxF "fxr bake: unknown option --nmae (did you mean --name?)" err
check "a typo: one line pointing to --help, no usage" test "$(tail -n +2 err)" = "Try 'fxr bake --help' for more information."

# Welding: a mesh converted from STL is baked welded (8 vertices of the cube), or apart with --no-weld.
awk '$1 == "v" { v[++n] = $0; next } $1 == "f" { print v[$2]; print v[$3]; print v[$4]; print "f -3 -2 -1" }' \
    "$data/models/fer/kocka.obj" >unwelded.obj
run 0 bake unwelded.obj -o welded.h
check "bake welds an unwelded mesh" grep -q "inline constexpr std::size_t vertex_count = 8;" welded.h
run 0 bake unwelded.obj -o apart.h --no-weld
check "bake --no-weld keeps it apart" grep -q "inline constexpr std::size_t vertex_count = 36;" apart.h
rm -f unwelded.obj welded.h apart.h

# Surfaces: texture coordinates, materials and textures baked, the sizes stated; --texture-size
# resamples, --textures off bakes the materials' colours and reads no texture file.
textured=$data/models/textured
run 0 bake "$textured/numbered_cube.obj" -o cube.h
check "bake: the summary counts the material and the texture" grep -qF "19 vertices, 12 triangles, 1 material, 1 texture (49152 bytes of texels) as fxr::baked::numbered_cube::body" out
check "bake: the texels' array" grep -qF "inline constexpr std::uint16_t texels_0[192 * 128] = {" cube.h
check "bake: the texture" grep -qF "{.texels = texels_0, .width = 192, .height = 128, .sampling = Sampling::nearest, .wrap = Wrap::repeat}," cube.h
check "bake: the material" grep -qF ".shininess = 1, .own_specular = true, .texture = 0}," cube.h
check "bake: the body's surface" grep -qF "uvs, {}, face_materials, materials, textures};" cube.h
check "bake: flash stated" grep -qE "^// 19 vertices, 12 triangles, [0-9]+ bytes of constant data \(flash; 49152 of them texels\)\.$" cube.h
check "bake: RAM stated" grep -qE "^// [0-9]+ bytes \(16 a vertex, 2 a vertex and lit channel, 4 per 32 triangles; [0-9]+ in an RGB scene\),$" cube.h
check "bake: a grey textured body is lit on one channel" grep -qxF "inline constexpr int lit_channels_one_channel_scene = 1;" cube.h
run 0 bake "$textured/numbered_cube.obj" -o cube.h --texture-size 16 --sampling bilinear --wrap clamp
check "bake --texture-size 16: 192x128 to 16x11" grep -qF "{.texels = texels_0, .width = 16, .height = 11, .sampling = Sampling::bilinear, .wrap = Wrap::clamp}," cube.h
check "bake --texture-size: the comment says from what" grep -qF "16x11 (resampled from 192x128)" cube.h
run 0 bake "$data/models/fer/kocka.obj" -o cube.h
check "bake: the shared edges by default" grep -qF "inline constexpr std::uint32_t neighbours[3 * triangle_count] = {" cube.h
run 0 bake "$data/models/fer/kocka.obj" -o cube.h --edges off
check "bake --edges off: no neighbours" not grep -q "neighbours" cube.h
run 0 bake "$textured/numbered_cube.obj" -o cube.h --textures off
check "bake --textures off: no texels" not grep -q "texels" cube.h
check "bake --textures off: no texture coordinates" not grep -q "uvs" cube.h
check "bake --textures off: the material untextured" grep -qF ".texture = kNoTexture}," cube.h
check "bake --textures off: lit on three channels" grep -qxF "inline constexpr int lit_channels_one_channel_scene = 3;" cube.h
run 0 bake "$textured/missing_texture.obj" -o cube.h --textures off
check "bake --textures off reads no texture file" grep -qF "1 material as fxr::baked::missing_texture::body" out
run 1 bake "$textured/missing_texture.obj" -o cube.h
check "bake: a missing texture named with its MTL line" grep -qF "missing_texture.mtl:6: cannot read texture $textured/absent.png: No such file or directory" err
run 0 bake "$textured/three_materials.obj" -o cube.h
check "bake: the read and not used on stderr" grep -qF "fxr bake: $textured/three_materials.obj: read and not used: material statements d, illum" err
check "bake: each material's source" grep -qF "    // 1: green, $textured/three_materials.mtl:9" cube.h
check "bake: coloured materials lit on three channels" grep -qxF "inline constexpr int lit_channels_one_channel_scene = 3;" cube.h
run 0 bake "$textured/cube-vertexcol.obj" -o cube.h
check "bake: vertex colours" grep -qF "inline constexpr Rgb888 colors[vertex_count] = {" cube.h
run 0 bake "$textured/spot.obj" -o cube.h
check "bake: texture coordinates no face samples are left out" not grep -q "uvs" cube.h
check "bake: and said to be unused" grep -qF "read and not used: 3,225 texture coordinates" err
run 0 bake "$data/models/fer/kocka.obj" -o cube.h
check "bake: a body of one colour: no surface arrays" not grep -qE "uvs|colors|materials|textures" cube.h
check "bake: a body of one colour is lit on one channel" grep -qxF "inline constexpr int lit_channels_one_channel_scene = 1;" cube.h
rm -f cube.h

# Bad usage: exit 2, a message, no file.
for args in "" "x.obj" "x.obj -o" "x.obj -o a.h --name" "x.obj -o a.h --name 9lives" "x.obj -o a.h --name a-b" \
            "x.obj -o a.h --bogus" "a.obj b.obj -o a.h" "x.obj --output=" "x.obj -o a.h --textures maybe" \
            "x.obj -o a.h --texture-size 0" "x.obj -o a.h --texture-size 4097" "x.obj -o a.h --texture-size x" "x.obj -o a.h --edges none" \
            "x.obj -o a.h --sampling fuzzy" "x.obj -o a.h --wrap mirror" "x.obj -o a.h --normals vn" "x.obj -o a.h --crease 200"; do
    # shellcheck disable=SC2086
    run 2 bake $args
    check "usage error for '$args' leaves no file" no_files_but
    check "usage error for '$args' says why" grep -q "fxr bake:" err
done

# Runtime failures: exit 1, a message with the path (and line), no file.
run 1 bake no-such-file.obj -o a.h
check "missing model named" grep -q "no-such-file.obj" err
check "missing model leaves nothing" no_files_but
printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf 1 2 9\n' >bad.obj
run 1 bake bad.obj -o a.h
check "bad index reported with file:line" grep -q "bad.obj:5:" err
check "bad model leaves no header" no_files_but bad.obj
rm -f bad.obj
run 1 bake "$data/models/fer/kocka.obj" -o no-such-dir/a.h
check "unwritable output named" grep -q "no-such-dir/a.h" err
check "unwritable output leaves nothing" no_files_but
echo old >keep.h
printf 'v 0 0 0\n' >novertex.obj
run 1 bake novertex.obj -o keep.h
check "a failed bake keeps the old header" test "$(cat keep.h)" = old
rm -f keep.h novertex.obj

finish
