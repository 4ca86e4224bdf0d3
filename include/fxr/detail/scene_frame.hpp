// Scenes of several bodies as templates over the target (scenes.hpp declares them): each body's
// extent checked against the frame or band (minimax, 6.1.2) and drawn by render() into one target.
#pragma once

#include <type_traits>

#include <fxr/config.hpp>
#include <fxr/scenes.hpp>

#include <fxr/detail/frame.hpp>
#include <fxr/detail/minimax.hpp>
#include <fxr/detail/view.hpp>

FXR_BEGIN_NAMESPACE
namespace detail::scenes {

// Faces numbered for the whole scene (FaceIdTarget) stay below this.
inline constexpr std::uint64_t kMaxSceneFaces = 0x7FFFFFFF;

inline bool empty(const PixelRect& r) { return r.x1 < r.x0 || r.y1 < r.y0; }

inline void add(RenderStats& sum, const RenderStats& body) {
    sum.triangles += body.triangles;
    sum.culled += body.culled;
    sum.rejected += body.rejected;
    sum.drawn += body.drawn;
    sum.clipped += body.clipped;
}

// Calls f(i) for the index i of every pixel of `area` (frame rows within the target's) in the target.
template <typename Target, typename F>
void for_each_pixel(const Target& target, const PixelRect& area, F f) {
    const RowRange rows = rows_held(target);
    const std::size_t width = static_cast<std::size_t>(target.width);
    for (std::int32_t y = area.y0; y <= area.y1; ++y) {
        const std::size_t row = static_cast<std::size_t>(y - rows.begin) * width;
        for (std::int32_t x = area.x0; x <= area.x1; ++x) f(row + static_cast<std::size_t>(x));
    }
}

// The view as render() builds it, each body's extent and whether it is outside `frame` (the rows the
// target holds: behind the eye, its rectangle missing them, or beyond a plane of their frustum), and
// the order to draw them in.
inline Status prepare_scene(std::span<const SceneBody> bodies, const Scene& scene, DrawOrder order,
                            const SceneScratch& scratch, Viewport viewport, const PixelRect& frame, View& view,
                            SceneStats& stats) {
    stats = {};
    if (scratch.bodies.size() < bodies.size() || scratch.order.size() < bodies.size()) return Status::storage_too_small;
    if (bodies.size() > kMaxSceneFaces) return Status::out_of_range;
    const Status status = make_view(scene.camera, viewport, scene.bounds.value_or(kWorkSpaceBounds), view);
    if (status != Status::ok) return status;
    stats.bodies = static_cast<std::uint32_t>(bodies.size());
    std::uint64_t faces = 0;
    for (std::size_t k = 0; k < bodies.size(); ++k) {
        faces += bodies[k].body.triangles.size();
        SceneBodyState& state = scratch.bodies[k];
        state.extent = box_extent(view, bodies[k].box);
        state.outside = state.extent.behind || empty(intersection(state.extent.rect, frame)) ||
                        beyond_area(view, state.extent, frame);
        state.drawn = false;
        scratch.order[k] = static_cast<std::uint32_t>(k);
        if (!state.outside) continue;
        ++stats.bodies_skipped;
        stats.faces_skipped += static_cast<std::uint32_t>(bodies[k].body.triangles.size());
        stats.vertices_skipped += static_cast<std::uint32_t>(bodies[k].body.positions.size());
    }
    if (faces > kMaxSceneFaces) return Status::out_of_range;
    if (order == DrawOrder::nearest_first && scene.mode != ShadeMode::wire) {
        // Insertion sort by the nearest corner's depth: stable, no storage, a handful of bodies.
        for (std::size_t n = 1; n < bodies.size(); ++n) {
            const std::uint32_t k = scratch.order[n];
            std::size_t m = n;
            for (; m > 0 && scratch.bodies[scratch.order[m - 1]].extent.nearest_z > scratch.bodies[k].extent.nearest_z;
                 --m) {
                scratch.order[m] = scratch.order[m - 1];
            }
            scratch.order[m] = k;
        }
    }
    return Status::ok;
}

// render()'s own checks of the scene and the target (lighting, camera, the depth buffer's size),
// made once by drawing a body without faces, so that a frame whose bodies are all skipped fails as
// one that draws them would.
template <typename Target>
Status check_target(const Scene& scene, const SceneScratch& scratch, Target& target) {
    RenderStats none{};
    return render(Body{}, scene, scratch.frame, target, none);
}

inline std::uint32_t first_face(std::span<const SceneBody> bodies, std::size_t k) {
    std::uint32_t first = 0;
    for (std::size_t j = 0; j < k; ++j) first += static_cast<std::uint32_t>(bodies[j].body.triangles.size());
    return first;
}

// One body into the target over `area` (its rectangle within the target): its palette, render(), and
// what the frame counts of it.
template <typename Target>
Status draw_body(std::span<const SceneBody> bodies, std::size_t k, const Scene& scene, const SceneScratch& scratch,
                 Target& target, const PixelRect& area, SceneStats& stats, RenderStats& body_stats) {
    const SceneBody& body = bodies[k];
    const bool counting = !scratch.depth_before.empty() && scene.mode != ShadeMode::wire;
    const std::span<std::uint16_t> depth = target.depth;
    if (counting) for_each_pixel(target, area, [&](std::size_t i) { scratch.depth_before[i] = depth[i]; });
    Status status;
    // Scene-wide face numbers (FaceIdTarget: its format's face_offset).
    if constexpr (requires { target.format.face_offset; }) target.format.face_offset = first_face(bodies, k);
    if constexpr (requires { target.palette; }) {
        const Palette* const own = target.palette;
        if (body.palette != nullptr) target.palette = body.palette;
        status = render(body.body, scene, scratch.frame, target, body_stats);
        target.palette = own;
    } else {
        status = render(body.body, scene, scratch.frame, target, body_stats);
    }
    if (status != Status::ok) return status;
    if (counting) {
        for_each_pixel(target, area,
                       [&](std::size_t i) { stats.pixels_won += depth[i] != scratch.depth_before[i] ? 1u : 0u; });
    }
    return Status::ok;
}

// After the last body: of the pixels written, those
// written again (the target's depth below far is each pixel written at least once).
template <typename Target>
void finish(const Scene& scene, const SceneScratch& scratch, Target& target, std::uint64_t won_before,
            SceneStats& stats) {
    if (scratch.depth_before.empty() || scene.mode == ShadeMode::wire) return;
    std::uint64_t covered = 0;
    for (const std::uint16_t d : target.depth) covered += d != kDepthFar ? 1u : 0u;
    stats.pixels_overwritten += stats.pixels_won - won_before - covered;
}

// The scene with its bounds (scene_bounds), for every body.
inline Scene in_scene_bounds(const Scene& scene, std::span<const SceneBody> bodies) {
    Scene bounded = scene;
    bounded.bounds = scene_bounds(bodies);
    return bounded;
}

}  // namespace detail::scenes

template <Target T>
Status render_scene(std::span<const SceneBody> bodies, const Scene& given, DrawOrder order, const SceneScratch& scratch,
                    T& target, SceneStats& stats) {
    using namespace detail;
    using namespace detail::scenes;
    const Scene scene = in_scene_bounds(given, bodies);
    const RowRange rows = rows_held(target);
    const PixelRect frame = rows_rect(target.width, rows);
    View view;
    Status status = prepare_scene(bodies, scene, order, scratch, {target.width, target.height}, frame, view, stats);
    if (status == Status::ok) status = check_target(scene, scratch, target);
    if (status != Status::ok) return status;
    if (!scratch.depth_before.empty() && scratch.depth_before.size() < target.depth.size()) {
        return Status::storage_too_small;
    }
    for (std::size_t n = 0; n < bodies.size(); ++n) {
        const std::uint32_t k = scratch.order[n];
        const SceneBodyState& state = scratch.bodies[k];
        if (state.outside) continue;
        RenderStats body_stats{};
        status =
            draw_body(bodies, k, scene, scratch, target, intersection(state.extent.rect, frame), stats, body_stats);
        if (status != Status::ok) return status;
        add(stats.faces, body_stats);
    }
    finish(scene, scratch, target, 0, stats);
    return Status::ok;
}

template <BandTarget T>
Status render_scene_bands(std::span<const SceneBody> bodies, const Scene& given, DrawOrder order,
                          const SceneScratch& scratch, T& target, int band_rows, const BandSink<T>& sink,
                          SceneStats& stats) {
    using namespace detail;
    using namespace detail::scenes;
    const Scene scene = in_scene_bounds(given, bodies);
    const int width = target.width, height = target.height;
    if (band_rows < 1 || band_rows > height || width < 1) return Status::bad_frame_size;
    const std::size_t band_pixels = static_cast<std::size_t>(width) * static_cast<std::size_t>(band_rows);
    if (!detail::pipeline::holds_rows(target, band_rows) ||
        (!scratch.depth_before.empty() && scratch.depth_before.size() < band_pixels)) {
        return Status::storage_too_small;
    }
    View view;
    Status status =
        prepare_scene(bodies, scene, order, scratch, {width, height}, rows_rect(width, {0, height}), view, stats);
    target.band = {0, band_rows};
    if (status == Status::ok) status = check_target(scene, scratch, target);
    if (status != Status::ok) return status;
    for (int first_row = 0; first_row < height; first_row += band_rows) {
        target.band = {first_row, first_row + band_rows > height ? height : first_row + band_rows};
        target.clear();
        const PixelRect band = rows_rect(width, target.band);
        const std::uint64_t won_before = stats.pixels_won;
        for (std::size_t n = 0; n < bodies.size(); ++n) {
            const std::uint32_t k = scratch.order[n];
            SceneBodyState& state = scratch.bodies[k];
            if (state.outside) continue;
            const PixelRect area = intersection(state.extent.rect, band);
            if (empty(area) || beyond_area(view, state.extent, band)) {
                ++stats.band_passes_skipped;
                stats.band_faces_skipped += bodies[k].body.triangles.size();
                continue;
            }
            ++stats.band_passes;
            RenderStats body_stats{};
            status = draw_body(bodies, k, scene, scratch, target, area, stats, body_stats);
            if (status != Status::ok) return status;
            if (state.drawn) continue;
            // Its faces once; from now on the rectangle of its projected vertices.
            state.drawn = true;
            add(stats.faces, body_stats);
            state.extent.rect = vertex_rect(scratch.frame.screen.first(bodies[k].body.positions.size()));
        }
        finish(scene, scratch, target, won_before, stats);
        status = sink.deliver(sink.context, target);
        if (status != Status::ok) return status;
    }
    return Status::ok;
}

FXR_END_NAMESPACE
