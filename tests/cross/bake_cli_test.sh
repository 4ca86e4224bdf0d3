#!/usr/bin/env bash
# `fxr bake` as a user runs it: the header written, the name it declares, and every bad usage or
# input refused with a message, the right exit status and no file left behind.
# Usage: bake_cli_test.sh PATH/TO/fxr TEST_DATA_DIR
set -u
# shellcheck source=../cli_checks.sh
source "$(dirname "$0")/../cli_checks.sh"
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

# Bad usage: exit 2, a message, no file.
for args in "" "x.obj" "x.obj -o" "x.obj -o a.h --name" "x.obj -o a.h --name 9lives" "x.obj -o a.h --name a-b" \
            "x.obj -o a.h --bogus" "a.obj b.obj -o a.h" "x.obj --output="; do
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
