#!/bin/bash
# target_concept_test.sh CXX INCLUDE_DIR: a target of one's own that lacks a member render() or
# render_bands() needs fails at the call, in words that name the member (fxr::Target and
# fxr::BandTarget, target.hpp), with no error from inside the pipeline (fxr/detail/); a whole one
# compiles.
set -uo pipefail
cxx=$1 include=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failed=0
# try NAME CALL MEMBERS...: a target with MEMBERS, rendered by CALL (render or render_bands).
try() {
    local name=$1 call=$2
    shift 2
    {
        echo '#include <fxr/custom_target.hpp>'
        echo 'struct Mine {'
        printf '    %s\n' "$@"
        echo '};'
        echo 'fxr::Status draw(const fxr::Body& body, Mine& target) {'
        echo '    fxr::FrameScratch scratch{};'
        echo '    fxr::RenderStats stats;'
        if [ "$call" = render ]; then
            echo '    return fxr::render(body, fxr::Scene{}, scratch, target, stats);'
        else
            echo '    const fxr::BandSink<Mine> sink{nullptr, [](void*, const Mine&) { return fxr::Status::ok; }};'
            echo '    return fxr::render_bands(body, fxr::Scene{}, scratch, target, 1, sink, stats);'
        fi
        echo '}'
    } >"$work/$name.cpp"
    "$cxx" -std=c++20 -fsyntax-only -I"$include" "$work/$name.cpp" >"$work/$name.out" 2>&1
}
whole=('int width = 0;' 'int height = 0;' 'std::span<std::uint16_t> depth;' 'fxr::RowRange band = fxr::kEveryRow;'
       'std::size_t pixels_held() const { return depth.size(); }'
       'bool depth_closer(std::size_t, std::uint16_t) { return true; }' 'void put(std::size_t, std::uint8_t) {}'
       'void put_color(std::size_t, fxr::Rgb888) {}' 'void begin_face(std::uint32_t) {}' 'void clear() {}')
for call in render render_bands; do
    try "whole_$call" "$call" "${whole[@]}" || { echo "FAIL: a whole target does not compile with $call:"; head -n 5 "$work/whole_$call.out"; failed=1; }
done
# without MEMBER (a prefix of its declaration), CALL must fail naming REQUIREMENT.
lacks() {
    local call=$1 member=$2 requirement=$3 kept=() m
    for m in "${whole[@]}"; do [[ $m == "$member"* ]] || kept+=("$m"); done
    local name="no_${member//[^a-z_]/_}_$call"
    if try "$name" "$call" "${kept[@]}"; then
        echo "FAIL: a target without $member compiles with $call"; failed=1; return
    fi
    grep -qF "$requirement" "$work/$name.out" ||
        { echo "FAIL: $call without $member: no '$requirement' in:"; grep -m3 -E 'error|note' "$work/$name.out"; failed=1; }
    if grep -E '^[^ ]*fxr/detail/[^ ]*: error' "$work/$name.out" >/dev/null; then
        echo "FAIL: $call without $member: an error inside the pipeline:"; grep -m2 -E 'fxr/detail/[^ ]*: error' "$work/$name.out"; failed=1
    fi
}
lacks render 'void put_color' "target.put_color(i, levels)"
lacks render 'std::span<std::uint16_t> depth' "target.depth"
lacks render 'void begin_face' "target.begin_face(face)"
lacks render 'bool depth_closer' "target.depth_closer(i, depth16)"
lacks render 'std::size_t pixels_held' "held.pixels_held()"
lacks render_bands 'void clear' "target.clear()"
lacks render_bands 'fxr::RowRange band' "target.band"
[ "$failed" -eq 0 ] && echo "a target lacking any of 7 members fails at the call, naming it; a whole one compiles"
exit "$failed"
