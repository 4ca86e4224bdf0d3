// The frame's pipeline as templates over the target (render.hpp declares them), in three stages:
// per frame the checks, the view and the lighting (frame_setup.hpp); per face back-face removal,
// near-plane clipping, projection and lighting on first use (frame_faces.hpp); the drawing and,
// per band, the binning (frame_draw.hpp, and below). The library instantiates it for the built-in
// targets; custom_target.hpp includes it for yours.
#pragma once

#include <fxr/config.hpp>
#include <fxr/render.hpp>
#include <fxr/target.hpp>

#include <fxr/detail/frame_draw.hpp>
#include <fxr/detail/frame_faces.hpp>
#include <fxr/detail/frame_setup.hpp>

FXR_BEGIN_NAMESPACE
namespace detail::pipeline {

// What prepare_frame builds for a frame's faces, before they share it as a Frame.
struct FrameParts {
    LightTerms light;
    View view;
    std::int32_t scale_q16 = kOneQ16;
};

// The frame's checks and parts; for a body with a surface, its own checks and SurfaceFrame first.
template <bool kSurface>
inline Status set_up(const Body& body, const Scene& scene, const FrameScratch& scratch, Viewport viewport,
                     SurfaceFrame& surface, FrameParts& parts) {
    std::size_t channels = kWithRgb && scene.lighting.rgb ? kChannels : 1;
    if constexpr (kSurface) {
        const Status checked = prepare_surface(body, scene, surface);
        if (checked != Status::ok) return checked;
        channels = static_cast<std::size_t>(surface.channels);
    }
    return prepare_frame(body, scene, scratch, viewport, parts.light, parts.view, parts.scale_q16, channels);
}

// A body with a surface: the frame's SurfaceFrame, its channels and, for frame_max, the scale its
// materials reach.
inline void attach_surface(Frame& frame, SurfaceFrame& surface) {
    frame.surface = &surface;
    frame.channels = surface.channels;
    if (frame.scene.mode != ShadeMode::wire && frame.scene.lighting.range != RangePolicy::clamp) {
        frame.range_scale_q16 = range_scale_q16(frame.scene.lighting.range, surface_peak_q8(frame));
        surface.material = 0xFFFFFFFFu;  // the terms again, with the scale
    }
}

// Face i's FaceSurface (kSurface), in the frame's one slot for it: made for each face of a body with
// a surface that classify keeps past the scene test; a body without one takes kPlainFace, never read.
template <bool kSurface>
FXR_FORCE_INLINE inline const FaceSurface& surface_of(const Frame& frame, std::size_t i) {
    if constexpr (kSurface) {
        return face_surface(frame, i);
    } else {
        (void)frame, (void)i;
        return kPlainFace;
    }
}

// classify() with face i's FaceSurface made where it needs it; `face` then points at it.
template <bool kAttributes, bool kSurface>
FXR_FORCE_INLINE inline Verdict classify_face(const Frame& frame, std::size_t i, FacePolygon& polygon,
                                              const FaceSurface*& face) {
    face = &kPlainFace;
    return classify<kAttributes, kSurface>(
        frame, i, polygon, [&]() -> const FaceSurface& { return surface_of<kSurface>(frame, i); }, face);
}

// The faces of render(): each classified and drawn in the body's order.
template <bool kSurface, typename Target>
FXR_FORCE_INLINE inline void render_faces(const Frame& frame, Target& target, RenderStats& counted) {
    for (std::size_t i = 0; i < frame.body.triangles.size(); ++i) {
        FacePolygon polygon;
        const FaceSurface* face;
        const Verdict verdict = classify_face<true, kSurface>(frame, i, polygon, face);
        count(counted, verdict);
        note_drawn_whole(frame, i, verdict);
        if (is_drawn(verdict)) draw<kSurface>(target, frame, i, polygon, verdict, *face);
    }
}

template <bool kSurface, typename Target>
Status render_body(const Body& body, const Scene& scene, const FrameScratch& scratch, Target& target,
                   RenderStats& stats) {
    SurfaceFrame surface{};
    FrameParts parts;
    const Status status = set_up<kSurface>(body, scene, scratch, {target.width, target.height}, surface, parts);
    if (status != Status::ok) return status;
    const RowRange rows = rows_held(target);
    if (rows.begin < 0 || !holds_rows(target, rows.end - rows.begin)) return Status::storage_too_small;
    Frame frame = make_frame(body, scene, scratch, parts.light, parts.view, parts.scale_q16);
    if constexpr (kSurface) attach_surface(frame, surface);
    RenderStats counted = stats;  // a local: no reference to follow for each face's count
    render_faces<kSurface>(frame, target, counted);
    stats = counted;
    return Status::ok;
}

template <bool kSurface, typename Target>
Status render_body_bands(const Body& body, const Scene& scene, const FrameScratch& scratch, Target& target,
                         int band_rows, const BandSink<Target>& sink, RenderStats& stats) {
    const int width = target.width, height = target.height;
    if (band_rows < 1 || band_rows > height) return Status::bad_frame_size;
    SurfaceFrame surface{};
    FrameParts parts;
    Status status = set_up<kSurface>(body, scene, scratch, {width, height}, surface, parts);
    if (status != Status::ok) return status;
    const std::size_t triangles = body.triangles.size();
    if (!holds_rows(target, band_rows) || scratch.band_bins.size() < band_bin_entries(triangles, height, band_rows) ||
        triangles > 0xFFFFFFFEu) {
        return Status::storage_too_small;
    }
    Frame frame = make_frame(body, scene, scratch, parts.light, parts.view, parts.scale_q16);
    if constexpr (kSurface) attach_surface(frame, surface);
    const std::uint32_t bands = static_cast<std::uint32_t>((height + band_rows - 1) / band_rows);

    // Binning: the drawn triangles by their first band (a counting sort, so each bucket keeps the
    // triangles in the body's order). The arena holds bands + 1 bucket offsets, the buckets, and two
    // lists of the triangles active in a band.
    const std::span<std::uint32_t> offsets = scratch.band_bins.first(bands + 1);
    const std::span<std::uint32_t> buckets = scratch.band_bins.subspan(bands + 1, triangles);
    std::span<std::uint32_t> active = scratch.band_bins.subspan(bands + 1 + triangles, triangles);
    std::span<std::uint32_t> next_active = scratch.band_bins.subspan(bands + 1 + 2 * triangles, triangles);
    // The first band of each triangle (kNotBinned: none) waits in the first active list.
    constexpr std::uint32_t kNotBinned = 0xFFFFFFFF;
    for (std::uint32_t& o : offsets) o = 0;
    for (std::size_t i = 0; i < triangles; ++i) {
        FacePolygon polygon;
        const FaceSurface* face;
        const Verdict verdict = classify_face<false, kSurface>(frame, i, polygon, face);
        count(stats, verdict);
        note_drawn_whole(frame, i, verdict);
        active[i] = kNotBinned;
        if (!is_drawn(verdict)) continue;
        const BandSpan span = band_span(frame, i, polygon, verdict, height, band_rows);
        if (span.first > span.last) continue;
        active[i] = span.first;
        ++offsets[span.first + 1];
    }
    for (std::uint32_t band = 0; band < bands; ++band) offsets[band + 1] += offsets[band];
    for (std::size_t i = 0; i < triangles; ++i) {
        if (active[i] != kNotBinned) buckets[offsets[active[i]]++] = static_cast<std::uint32_t>(i);
    }
    // offsets[band] is now where bucket band + 1 starts: bucket band is [offsets[band - 1], offsets[band]).

    std::size_t active_count = 0;
    for (std::uint32_t band = 0; band < bands; ++band) {
        // The triangles of this band in the body's order: those still active from the band above,
        // merged with the bucket of triangles that start here.
        const std::uint32_t bucket_begin = band == 0 ? 0 : offsets[band - 1], bucket_end = offsets[band];
        std::size_t merged = 0, kept = 0;
        std::uint32_t from_bucket = bucket_begin;
        while (kept < active_count || from_bucket < bucket_end) {
            const bool take_bucket = kept == active_count ||
                                     (from_bucket < bucket_end && buckets[from_bucket] < active[kept]);
            next_active[merged++] = take_bucket ? buckets[from_bucket++] : active[kept++];
        }
        const std::span<std::uint32_t> swap = active;
        active = next_active;
        next_active = swap;
        active_count = merged;

        const int first_row = static_cast<int>(band) * band_rows;
        target.band = {first_row, first_row + band_rows > height ? height : first_row + band_rows};
        target.clear();
        std::size_t still_active = 0;
        for (std::size_t k = 0; k < active_count; ++k) {
            const std::uint32_t i = active[k];
            // The same verdict and polygon as when it was binned; a face drawn whole with shared
            // edges needs no polygon.
            FacePolygon polygon;
            const FaceSurface* face = &kPlainFace;
            const Verdict verdict = frame.drawn_faces != nullptr && drawn_whole(frame, i)
                                        ? (face = &surface_of<kSurface>(frame, i), Verdict::drawn)
                                        : classify_face<true, kSurface>(frame, i, polygon, face);
            draw<kSurface>(target, frame, i, polygon, verdict, *face);
            if (row_span(frame, i, polygon, verdict).bottom >= target.band.end)
                active[still_active++] = i;  // a band below
        }
        active_count = still_active;
        status = sink.deliver(sink.context, target);
        if (status != Status::ok) return status;
    }
    return Status::ok;
}

}  // namespace detail::pipeline

template <Target T>
Status render(const Body& body, const Scene& scene, const FrameScratch& scratch, T& target, RenderStats& stats) {
    using namespace detail;
    using namespace detail::pipeline;
    stats = {static_cast<std::uint32_t>(body.triangles.size()), 0, 0, 0, 0};
    if (!built_for(scene)) return Status::not_built;
    if (draws_surface(body)) return render_body<true>(body, scene, scratch, target, stats);
    return render_body<false>(body, scene, scratch, target, stats);
}

template <BandTarget T>
Status render_bands(const Body& body, const Scene& scene, const FrameScratch& scratch, T& target, int band_rows,
                    const BandSink<T>& sink, RenderStats& stats) {
    using namespace detail;
    using namespace detail::pipeline;
    stats = {static_cast<std::uint32_t>(body.triangles.size()), 0, 0, 0, 0};
    if (!built_for(scene)) return Status::not_built;
    if (draws_surface(body)) return render_body_bands<true>(body, scene, scratch, target, band_rows, sink, stats);
    return render_body_bands<false>(body, scene, scratch, target, band_rows, sink, stats);
}

FXR_END_NAMESPACE
