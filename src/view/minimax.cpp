#include <fxr/config.hpp>
#include <fxr/detail/minimax.hpp>

#include <fxr/fixed.hpp>
#include <fxr/detail/arithmetic.hpp>

FXR_BEGIN_NAMESPACE
namespace detail {
namespace {

Vec3q16 corner(const Box3& box, int k) {
    return {(k & 1) ? box.max.x : box.min.x, (k & 2) ? box.max.y : box.min.y, (k & 4) ? box.max.z : box.min.z};
}

// The running bounds of 24.8 screen positions.
struct ScreenBounds {
    std::int32_t x0 = 0x7FFFFFFF, y0 = 0x7FFFFFFF, x1 = -0x7FFFFFFF, y1 = -0x7FFFFFFF;
    void add(const ScreenVertex& s) {
        if (s.x_q8 < x0) x0 = s.x_q8;
        if (s.x_q8 > x1) x1 = s.x_q8;
        if (s.y_q8 < y0) y0 = s.y_q8;
        if (s.y_q8 > y1) y1 = s.y_q8;
    }
    // The pixels holding them (floor), widened by margin_q8.
    PixelRect pixels(std::int64_t margin_q8) const {
        const auto pixel = [](std::int64_t q8) { return static_cast<std::int32_t>(q8 >> kSubpixelBits); };
        return {pixel(x0 - margin_q8), pixel(y0 - margin_q8), pixel(x1 + margin_q8), pixel(y1 + margin_q8)};
    }
};

}  // namespace

Box3 bounding_box(std::span<const Vec3q16> points) { return bounding_box_of(points); }

Box3 box_union(const Box3& a, const Box3& b) {
    const auto lo = [](std::int32_t p, std::int32_t q) { return p < q ? p : q; };
    const auto hi = [](std::int32_t p, std::int32_t q) { return p > q ? p : q; };
    return {{lo(a.min.x, b.min.x), lo(a.min.y, b.min.y), lo(a.min.z, b.min.z)},
            {hi(a.max.x, b.max.x), hi(a.max.y, b.max.y), hi(a.max.z, b.max.z)}};
}

Bounds bounding_sphere(const Box3& box) {
    // floor((min + max) / 2): the centre is at most half a unit below the middle, so the farther
    // face of each axis is max - centre away (ceil of half the extent).
    const auto middle = [](std::int32_t lo, std::int32_t hi) {
        return static_cast<std::int32_t>((std::int64_t{lo} + hi) >> 1);
    };
    const Vec3q16 centre{middle(box.min.x, box.max.x), middle(box.min.y, box.max.y), middle(box.min.z, box.max.z)};
    const Vec3<std::int64_t, kQ16> half{std::int64_t{box.max.x} - centre.x, std::int64_t{box.max.y} - centre.y,
                                        std::int64_t{box.max.z} - centre.z};
    const std::uint64_t squared = static_cast<std::uint64_t>(dot64(half, half));
    const std::uint32_t root = isqrt64(squared);
    const std::uint64_t radius = std::uint64_t{root} * root == squared ? root : std::uint64_t{root} + 1;
    return {centre, static_cast<std::int32_t>(radius)};
}

BodyExtent box_extent(const View& view, const Box3& box) {
    BodyExtent extent{{}, kEverywhere, 0x7FFFFFFF, false};
    std::int32_t farthest_z = -0x7FFFFFFF;
    ScreenBounds bounds;
    bool drawable = true;
    for (int k = 0; k < 8; ++k) {
        const Vec3q16 v = to_view_space(view, corner(box, k));
        extent.corners[k] = v;
        if (v.z < extent.nearest_z) extent.nearest_z = v.z;
        if (v.z > farthest_z) farthest_z = v.z;
        const ScreenVertex s = project_view_point(view, v);
        drawable = drawable && s.drawable;
        if (s.drawable) bounds.add(s);
    }
    // A vertex's view depth is at most the largest corner's plus one unit (each within 1/2 of exact).
    extent.behind = farthest_z + 1 < kNearMinQ16;
    if (!drawable || extent.nearest_z < kNearMinQ16 + 2) return extent;
    if (view.orthographic) {
        // The projection is affine: every vertex within the box projects within the corners' rect,
        // but for the rounding of its view coordinates (half a unit: f / 2^17 px) and its own.
        extent.rect = bounds.pixels(static_cast<std::int32_t>((view.focal_q16 >> (2 * kQ16 - kSubpixelBits)) + 3));
        return extent;
    }
    // The margin (see minimax.hpp): 256 (f + 8193) / z_lo in 24.8, rounded up, plus the two roundings
    // of the projection and one more; z_lo the nearest corner less one unit, a bound on every vertex's
    // depth. f + 8193 < 2^24 (kMaxFrameSide, kMinFovQ16), so the numerator fits 32 bits.
    const std::int64_t z_lo = std::int64_t{extent.nearest_z} - 1;
    const std::int64_t focal_px = (view.focal_q16 >> kQ16) + 1;
    const std::int64_t margin_q8 = (256 * (focal_px + kGuardPx + 1) + z_lo - 1) / z_lo + 2;
    extent.rect = bounds.pixels(margin_q8);
    return extent;
}

bool beyond_area(const View& view, const BodyExtent& extent, const PixelRect& area) {
    // f in 24.8 per unit of x/z, rounded down: X_q8 = centre + x f / z. A field of view keeps it
    // below 2^30 (f < 2^22 px), but a fitted lab projection reaches 2^39 (2^31 px, a tiny sphere) and
    // a small lab window 2^47: beyond 2^31 the products a f below could pass 2^63, so no plane is
    // tested (the body is drawn, never wrongly skipped). Below it, |a f| < 2^62 and |K z| < 2^53.
    const std::int64_t f = view.focal_q16 >> (kQ16 - kSubpixelBits);
    if (f >= (std::int64_t{1} << 31) || view.orthographic) return false;  // orthographic: the rect alone
    constexpr std::int64_t kPixel = std::int64_t{1} << kSubpixelBits;
    // Each plane: s a f - K z > S for every corner, a = x or y, s its sign towards the outside, K the
    // edge's offset (24.8) from the centre towards the outside, one pixel beyond it. Screen y runs
    // down: the row below the area is towards -y.
    struct Plane {
        bool along_x;
        int sign;
        std::int64_t k;
    };
    const Plane planes[4] = {
        {true, 1, (area.x1 + 1 + 1) * kPixel - view.centre_x_q8},    // right of column x1
        {true, -1, view.centre_x_q8 - (area.x0 - 1) * kPixel},       // left of column x0
        {false, -1, (area.y1 + 1 + 1) * kPixel - view.centre_y_q8},  // below row y1
        {false, 1, view.centre_y_q8 - (area.y0 - 1) * kPixel},       // above row y0
    };
    for (const Plane& plane : planes) {
        const auto a_of = [&](const Vec3q16& c) { return plane.sign * std::int64_t{plane.along_x ? c.x : c.y}; };
        std::int64_t largest_a = 0;
        for (const Vec3q16& c : extent.corners) {
            const std::int64_t a = a_of(c) < 0 ? -a_of(c) : a_of(c);
            if (a > largest_a) largest_a = a;
        }
        const std::int64_t k = plane.k;
        // |v.a| of a vertex is at most the largest corner's plus one unit.
        const std::int64_t slack = 2 * (f + (k < 0 ? -k : k)) + largest_a + 4;
        bool beyond = true;
        for (const Vec3q16& c : extent.corners) beyond = beyond && a_of(c) * f - k * c.z > slack;
        if (beyond) return true;
    }
    return false;
}

PixelRect vertex_rect(std::span<const ScreenVertex> screen) {
    ScreenBounds bounds;
    for (const ScreenVertex& s : screen) {
        if (!projected(s)) continue;  // no face drawn uses it
        if (!s.drawable) return kEverywhere;
        bounds.add(s);
    }
    if (screen.empty()) return {0, 0, -1, -1};
    return bounds.pixels(0);
}

}  // namespace detail
FXR_END_NAMESPACE
