#include "render.hpp"

#include "cull.hpp"
#include "line.hpp"
#include "raster.hpp"
#include "target.hpp"

namespace fxr {
namespace {

bool lighting_in_range(const Lighting& l) {
    const auto level = [](std::int32_t v) { return v >= 0 && v <= 255; };
    const auto k = [](std::int32_t v) { return v >= 0 && v <= kOneQ15; };
    const auto coordinate = [](std::int32_t c) { return c >= -kMaxSceneQ16 && c <= kMaxSceneQ16; };
    return level(l.ambient_level) && level(l.diffuse_level) && k(l.ambient_k_q15) && k(l.diffuse_k_q15) &&
           coordinate(l.light_position.x) && coordinate(l.light_position.y) && coordinate(l.light_position.z);
}

// The rasteriser's corner: depth 0 .. 2^30 into its margins (d - d / 2^14 + 2^15, monotonic), the
// intensity Q8.8 -> Q8.22 below 255.5 (levels from 255.5 up round to 255 all the same).
RasterVertex raster_vertex(const ScreenVertex& s, std::uint16_t intensity_q8) {
    const std::int32_t intensity_q22 = std::int32_t{intensity_q8} << 14;
    return {s.x_q8, s.y_q8, s.depth_q30 - (s.depth_q30 >> 14) + kDepthMarginQ30,
            intensity_q22 < kMaxRasterIntensityQ22 ? intensity_q22 : kMaxRasterIntensityQ22};
}

// The mean of three placed positions (|c| <= 2^16, so the sums fit 32 bits and a 32-bit CPU
// divides them itself), rounded half away from zero.
Vec3q16 centroid(const Vec3q16& a, const Vec3q16& b, const Vec3q16& c) {
    const auto mean = [](std::int32_t p, std::int32_t q, std::int32_t r) {
        const std::int32_t sum = p + q + r;
        return sum >= 0 ? (sum + 1) / 3 : -((-sum + 1) / 3);
    };
    return {mean(a.x, b.x, c.x), mean(a.y, b.y, c.y), mean(a.z, b.z, c.z)};
}

// What one frame shares between its triangles: the body, the scene and the projected vertices.
struct Frame {
    const Body& body;
    const Scene& scene;
    const FrameScratch& scratch;
    LightTerms light;
};

// Checks the inputs, projects every vertex and (Gouraud) lights it (6.7 with the normals of 6.4).
Status prepare_frame(const Body& body, const Scene& scene, const FrameScratch& scratch, Viewport viewport,
                     LightTerms& light) {
    const std::size_t vertices = body.positions.size();
    if (scratch.screen.size() < vertices || scratch.intensity_q8.size() < vertices) return Status::storage_too_small;
    if (!lighting_in_range(scene.lighting)) return Status::out_of_range;
    View view;
    const Status status = make_view(scene.camera, viewport, kWorkSpaceBounds, view);
    if (status != Status::ok) return status;
    light = light_terms(scene.lighting);
    const bool gouraud = scene.mode == ShadeMode::gouraud;
    for (std::size_t v = 0; v < vertices; ++v) {
        scratch.screen[v] = project(view, body.positions[v]);
        if (gouraud) scratch.intensity_q8[v] = intensity_q8(light, body.vertex_normals[v], body.positions[v]);
    }
    return Status::ok;
}

enum class Verdict : std::uint8_t { culled, rejected, drawn };

// The corners of triangle i as the rasteriser takes them. Returns whether they run
// counter-clockwise on the screen (the orientation test, 6.3).
bool corners(const Frame& f, std::size_t i, RasterVertex& a, RasterVertex& b, RasterVertex& c) {
    const Triangle& t = f.body.triangles[i];
    const bool gouraud = f.scene.mode == ShadeMode::gouraud;
    const auto shade = [&](std::uint32_t v) { return gouraud ? f.scratch.intensity_q8[v] : std::uint16_t{0}; };
    a = raster_vertex(f.scratch.screen[t.a], shade(t.a));
    b = raster_vertex(f.scratch.screen[t.b], shade(t.b));
    c = raster_vertex(f.scratch.screen[t.c], shade(t.c));
    return faces_viewer(a, b, c);
}

// With culling off a face seen from behind is drawn with its corners swapped.
void face_the_viewer(RasterVertex& b, RasterVertex& c) {
    const RasterVertex swap = b;
    b = c;
    c = swap;
}

// Back-face removal (6.1 in the scene, 6.3 on the screen) and the corners as the rasteriser takes
// them: counter-clockwise on the screen.
Verdict classify(const Frame& f, std::size_t i, RasterVertex& a, RasterVertex& b, RasterVertex& c) {
    const Triangle& t = f.body.triangles[i];
    if (f.scene.cull == CullMode::scene && !faces_eye(f.body.face_normals[i], f.body.positions[t.a], f.scene.camera.eye)) {
        return Verdict::culled;
    }
    const ScreenVertex* const s = f.scratch.screen.data();
    if (!s[t.a].drawable || !s[t.b].drawable || !s[t.c].drawable) return Verdict::rejected;
    if (corners(f, i, a, b, c)) return Verdict::drawn;
    if (f.scene.cull != CullMode::none) return Verdict::culled;  // after the scene test: edge-on faces
    face_the_viewer(b, c);
    return Verdict::drawn;
}

// The corners of a triangle classify() found drawn.
void drawn_corners(const Frame& f, std::size_t i, RasterVertex& a, RasterVertex& b, RasterVertex& c) {
    if (!corners(f, i, a, b, c)) face_the_viewer(b, c);
}

template <typename Target>
void draw(Target& target, const Frame& f, std::size_t i, const RasterVertex& a, const RasterVertex& b,
          const RasterVertex& c) {
    target.begin_face(static_cast<std::uint32_t>(i));
    switch (f.scene.mode) {
    case ShadeMode::wire:
        draw_line(target, a.x_q8, a.y_q8, b.x_q8, b.y_q8, 255);
        draw_line(target, b.x_q8, b.y_q8, c.x_q8, c.y_q8, 255);
        draw_line(target, c.x_q8, c.y_q8, a.x_q8, a.y_q8, 255);
        break;
    case ShadeMode::flat: {
        // Constant shading: (6.7) once per face, L from the face's centre.
        const Triangle& t = f.body.triangles[i];
        const Vec3q16 centre = centroid(f.body.positions[t.a], f.body.positions[t.b], f.body.positions[t.c]);
        fill_triangle<false>(target, a, b, c, level_of(intensity_q8(f.light, f.body.face_normals[i], centre)));
        break;
    }
    case ShadeMode::gouraud:
        fill_triangle<true>(target, a, b, c, 0);
        break;
    }
}

void count(RenderStats& stats, Verdict verdict) {
    switch (verdict) {
    case Verdict::culled: ++stats.culled; break;
    case Verdict::rejected: ++stats.rejected; break;
    case Verdict::drawn: ++stats.drawn; break;
    }
}

// The bands a drawn triangle touches: the rows of its corners' pixels (which hold every pixel its
// fill or its edges can write), clipped to the frame.
struct BandSpan {
    std::uint32_t first, last;  // last < first: no row of the frame
};
BandSpan band_span(const RasterVertex& a, const RasterVertex& b, const RasterVertex& c, int height, int band_rows) {
    const auto row = [](std::int32_t y_q8) { return y_q8 >> kSubpixelBits; };
    std::int32_t top = row(a.y_q8), bottom = top;
    for (const std::int32_t y : {row(b.y_q8), row(c.y_q8)}) {
        if (y < top) top = y;
        if (y > bottom) bottom = y;
    }
    if (top < 0) top = 0;
    if (bottom >= height) bottom = height - 1;
    if (bottom < top) return {1, 0};
    return {static_cast<std::uint32_t>(top / band_rows), static_cast<std::uint32_t>(bottom / band_rows)};
}

} // namespace

template <typename Target>
Status render(const Body& body, const Scene& scene, const FrameScratch& scratch, Target& target, RenderStats& stats) {
    stats = {static_cast<std::uint32_t>(body.triangles.size()), 0, 0, 0};
    LightTerms light;
    const Status status = prepare_frame(body, scene, scratch, {target.width, target.height}, light);
    if (status != Status::ok) return status;
    const RowRange rows = rows_held(target);
    if (rows.begin < 0 || target.depth_buffer.depth.size() < static_cast<std::size_t>(target.width) *
                                                                 static_cast<std::size_t>(rows.end > rows.begin ? rows.end - rows.begin : 0)) {
        return Status::storage_too_small;
    }
    const Frame frame{body, scene, scratch, light};
    for (std::size_t i = 0; i < body.triangles.size(); ++i) {
        RasterVertex a, b, c;
        const Verdict verdict = classify(frame, i, a, b, c);
        count(stats, verdict);
        if (verdict == Verdict::drawn) draw(target, frame, i, a, b, c);
    }
    return Status::ok;
}

std::size_t band_bin_entries(std::size_t triangles, int height, int band_rows) {
    const std::size_t bands = band_rows < 1 ? 0 : static_cast<std::size_t>((height + band_rows - 1) / band_rows);
    return 3 * triangles + bands + 1;
}

Status render_bands(const Body& body, const Scene& scene, const FrameScratch& scratch, const BandStorage& storage,
                    const BandSink& sink, RenderStats& stats) {
    stats = {static_cast<std::uint32_t>(body.triangles.size()), 0, 0, 0};
    const int width = storage.width, height = storage.height, band_rows = storage.band_rows;
    if (band_rows < 1 || band_rows > height) return Status::bad_frame_size;
    LightTerms light;
    Status status = prepare_frame(body, scene, scratch, {width, height}, light);
    if (status != Status::ok) return status;
    const std::size_t band_pixels = static_cast<std::size_t>(width) * static_cast<std::size_t>(band_rows);
    const std::size_t triangles = body.triangles.size();
    if (storage.pixels.size() < band_pixels || storage.depth.size() < band_pixels ||
        storage.bins.size() < band_bin_entries(triangles, height, band_rows) || triangles > 0xFFFFFFFEu) {
        return Status::storage_too_small;
    }
    const Frame frame{body, scene, scratch, light};
    const std::uint32_t bands = static_cast<std::uint32_t>((height + band_rows - 1) / band_rows);

    // Binning: the drawn triangles by their first band (a counting sort, so each bucket keeps the
    // triangles in the body's order). The arena holds bands + 1 bucket offsets, the buckets, and two
    // lists of the triangles active in a band.
    const std::span<std::uint32_t> offsets = storage.bins.first(bands + 1);
    const std::span<std::uint32_t> buckets = storage.bins.subspan(bands + 1, triangles);
    std::span<std::uint32_t> active = storage.bins.subspan(bands + 1 + triangles, triangles);
    std::span<std::uint32_t> next_active = storage.bins.subspan(bands + 1 + 2 * triangles, triangles);
    // The first band of each triangle (kNotBinned: none) waits in the first active list.
    constexpr std::uint32_t kNotBinned = 0xFFFFFFFF;
    for (std::uint32_t& o : offsets) o = 0;
    for (std::size_t i = 0; i < triangles; ++i) {
        RasterVertex a, b, c;
        const Verdict verdict = classify(frame, i, a, b, c);
        count(stats, verdict);
        active[i] = kNotBinned;
        if (verdict != Verdict::drawn) continue;
        const BandSpan span = band_span(a, b, c, height, band_rows);
        if (span.first > span.last) continue;
        active[i] = span.first;
        ++offsets[span.first + 1];
    }
    for (std::uint32_t band = 0; band < bands; ++band) offsets[band + 1] += offsets[band];
    for (std::size_t i = 0; i < triangles; ++i) {
        if (active[i] != kNotBinned) buckets[offsets[active[i]]++] = static_cast<std::uint32_t>(i);
    }
    // offsets[band] is now where bucket band + 1 starts: bucket band is [offsets[band - 1], offsets[band]).

    Rgb565Target target{storage.pixels.first(band_pixels), {storage.depth.first(band_pixels)}, width, height,
                        storage.palette, {0, 0}};
    std::size_t active_count = 0;
    for (std::uint32_t band = 0; band < bands; ++band) {
        // The triangles of this band in the body's order: those still active from the band above,
        // merged with the bucket of triangles that start here.
        const std::uint32_t bucket_begin = band == 0 ? 0 : offsets[band - 1], bucket_end = offsets[band];
        std::size_t merged = 0, kept = 0;
        std::uint32_t from_bucket = bucket_begin;
        while (kept < active_count || from_bucket < bucket_end) {
            const bool take_bucket = kept == active_count || (from_bucket < bucket_end && buckets[from_bucket] < active[kept]);
            next_active[merged++] = take_bucket ? buckets[from_bucket++] : active[kept++];
        }
        const std::span<std::uint32_t> swap = active;
        active = next_active;
        next_active = swap;
        active_count = merged;

        const int first_row = static_cast<int>(band) * band_rows;
        target.band = {first_row, first_row + band_rows > height ? height : first_row + band_rows};
        target.clear(storage.background);
        std::size_t still_active = 0;
        for (std::size_t k = 0; k < active_count; ++k) {
            const std::uint32_t i = active[k];
            RasterVertex a, b, c;
            drawn_corners(frame, i, a, b, c);
            draw(target, frame, i, a, b, c);
            if (band_span(a, b, c, height, band_rows).last > band) active[still_active++] = i;
        }
        active_count = still_active;
        status = sink.deliver(sink.context, target);
        if (status != Status::ok) return status;
    }
    return Status::ok;
}

template Status render(const Body&, const Scene&, const FrameScratch&, Rgb565Target&, RenderStats&);
template Status render(const Body&, const Scene&, const FrameScratch&, Intensity8Target&, RenderStats&);
template Status render(const Body&, const Scene&, const FrameScratch&, FaceIdTarget&, RenderStats&);

} // namespace fxr
