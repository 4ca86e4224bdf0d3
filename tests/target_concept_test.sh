#!/bin/bash
# target_concept_test.sh CXX INCLUDE_DIR: a target of one's own that lacks a member render() or
# render_bands() needs fails at the call, in words that name the member (fxr::Target and
# fxr::BandTarget, target.hpp), with no error from inside the pipeline (fxr/detail/); a whole one
# compiles; so does fxr::PixelTarget over a format, and a format lacking put_color fails naming it.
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
# fxr::PixelTarget over a format (target.hpp's PixelFormat): a whole format compiles; one without
# put_color fails where the target is named, in the concept's words, not inside the pipeline.
format() {
    local name=$1 members=$2
    {
        echo '#include <fxr/custom_target.hpp>'
        echo "struct Format { using Stored = std::uint8_t; static constexpr Stored kBackground = 0;"
        echo '    static constexpr std::size_t pixels_in(std::size_t n) { return n; }'
        echo "    $members };"
        echo 'fxr::Status draw(const fxr::Body& body, fxr::PixelTarget<Format>& target) {'
        echo '    fxr::FrameScratch scratch{};'
        echo '    fxr::RenderStats stats;'
        echo '    return fxr::render(body, fxr::Scene{}, scratch, target, stats);'
        echo '}'
    } >"$work/$name.cpp"
    "$cxx" -std=c++20 -fsyntax-only -I"$include" "$work/$name.cpp" >"$work/$name.out" 2>&1
}
put='void put(Stored*, fxr::PlaneRows, std::size_t, std::uint8_t) const {}'
put_color='void put_color(Stored*, fxr::PlaneRows, std::size_t, fxr::Rgb888) const {}'
format whole_format "$put $put_color" ||
    { echo "FAIL: a PixelTarget over a whole format does not compile:"; head -n 5 "$work/whole_format.out"; failed=1; }
if format no_put_color "$put"; then
    echo "FAIL: a PixelTarget over a format without put_color compiles"; failed=1
else
    grep -qF "format.put_color(plane, rows, i, levels)" "$work/no_put_color.out" ||
        { echo "FAIL: no 'format.put_color(plane, rows, i, levels)' in:"; grep -m3 -E 'error|note' "$work/no_put_color.out"; failed=1; }
    if grep -E '^[^ ]*fxr/detail/[^ ]*: error' "$work/no_put_color.out" >/dev/null; then
        echo "FAIL: a format without put_color: an error inside the pipeline:"; grep -m2 -E 'fxr/detail/[^ ]*: error' "$work/no_put_color.out"; failed=1
    fi
fi
[ "$failed" -eq 0 ] && echo "a target lacking any of 7 members, or a pixel format lacking put_color, fails at the call, naming it; whole ones compile"
exit "$failed"
