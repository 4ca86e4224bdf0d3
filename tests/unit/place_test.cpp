// place.hpp: place_in_work_space (lab 6.2): centre on the bounding box, scale by 2 / max extent.
//
// Expected values are worked out by hand for bodies with exact coordinates, and for the rest from
// an exact computation in the test (128-bit integers and long double, see expect_near_reference),
// compared with the Q16.16 output to within one unit.

#include "mesh/place.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <random>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include <fxr/fixed.hpp>
#include <fxr/detail/arithmetic.hpp>

namespace fxr {
namespace {

constexpr std::int64_t q(std::int64_t units) { return units * kOneQ32; }

// round(micro * 2^32 / 10^6): the raw Q32.32 value of a decimal with six places, in exact
// integer arithmetic (half away from zero).
constexpr std::int64_t micro(std::int64_t millionths) {
    const __int128 scaled = static_cast<__int128>(millionths < 0 ? -millionths : millionths) << 32;
    const std::int64_t r = static_cast<std::int64_t>((scaled + 500000) / 1000000);
    return millionths < 0 ? -r : r;
}

// Vectors as tuples, so that gtest prints their components when a comparison fails.
std::tuple<std::int32_t, std::int32_t, std::int32_t> t(const Vec3q16& v) { return {v.x, v.y, v.z}; }
std::tuple<std::int32_t, std::int32_t, std::int32_t> t(std::int32_t x, std::int32_t y, std::int32_t z) {
    return {x, y, z};
}

std::vector<Vec3q32> box_corners(const Vec3q32& lo, const Vec3q32& hi) {
    std::vector<Vec3q32> corners;
    for (int i = 0; i < 8; ++i) {
        corners.push_back({(i & 1) ? hi.x : lo.x, (i & 2) ? hi.y : lo.y, (i & 4) ? hi.z : lo.z});
    }
    return corners;
}

std::vector<Vec3q16> place(const std::vector<Vec3q32>& raw, Status expected = Status::ok) {
    std::vector<Vec3q16> placed(raw.size(), Vec3q16{0x12345, 0x12345, 0x12345});
    EXPECT_EQ(place_in_work_space(raw, placed), expected);
    return placed;
}

// The reference of every placed coordinate, compared to within `tolerance` Q16.16 units:
// 2 * (v - centre) = 2v - min - max exactly in 128 bits, then divided by the extent in long double
// (64-bit mantissa: the quotient is good to ~2^-63 relative, far below a Q16.16 unit). Returns one
// message per coordinate off by more than the tolerance.
std::vector<std::string> reference_violations(const std::vector<Vec3q32>& raw, const std::vector<Vec3q16>& placed,
                                              long double tolerance) {
    const auto axis = [](const Vec3q32& v, int k) { return k == 0 ? v.x : (k == 1 ? v.y : v.z); };
    const auto placed_axis = [](const Vec3q16& v, int k) { return k == 0 ? v.x : (k == 1 ? v.y : v.z); };
    std::int64_t lo[3], hi[3];
    for (int k = 0; k < 3; ++k) {
        lo[k] = hi[k] = axis(raw[0], k);
        for (const Vec3q32& v : raw) {
            lo[k] = std::min(lo[k], axis(v, k));
            hi[k] = std::max(hi[k], axis(v, k));
        }
    }
    __int128 extent = 0;
    for (int k = 0; k < 3; ++k) extent = std::max(extent, static_cast<__int128>(hi[k]) - lo[k]);
    std::vector<std::string> violations;
    for (std::size_t i = 0; i < raw.size(); ++i) {
        for (int k = 0; k < 3; ++k) {
            const __int128 twice_offset = 2 * static_cast<__int128>(axis(raw[i], k)) - lo[k] - hi[k];
            // placed = 2 (v - centre) / extent = twice_offset / extent, in units of 2^-16.
            const long double expected = static_cast<long double>(twice_offset) / static_cast<long double>(extent) *
                                         65536.0L;
            const std::int32_t got = placed_axis(placed[i], k);
            if (std::fabs(static_cast<long double>(got) - expected) > tolerance) {
                violations.push_back("vertex " + std::to_string(i) + " axis " + std::to_string(k) + ": placed " +
                                     std::to_string(got) + ", reference " +
                                     std::to_string(static_cast<double>(expected)));
            }
        }
    }
    return violations;
}

void expect_near_reference(const std::vector<Vec3q32>& raw, const std::vector<Vec3q16>& placed,
                           long double tolerance = 1.0L) {
    ASSERT_EQ(raw.size(), placed.size());
    const std::vector<std::string> violations = reference_violations(raw, placed, tolerance);
    EXPECT_TRUE(violations.empty()) << violations.size() << " coordinates off by more than "
                                    << static_cast<double>(tolerance)
                                    << ", first: " << (violations.empty() ? std::string() : violations.front());
}

TEST(Place, BoxByHand) {
    // Box (1,1,1)-(2,3,5): sizes (1,2,4), extent 4 along z, centre (1.5,2,3), scale 2/4 = 0.5.
    // x: (1 - 1.5) * 0.5 = -0.25 -> -16384, (2 - 1.5) * 0.5 = 0.25 -> 16384;
    // y: (1 - 2) * 0.5 = -0.5 -> -32768, 0.5 -> 32768; z: (1 - 3) * 0.5 = -1 -> -65536, 1 -> 65536.
    const std::vector<Vec3q32> raw = box_corners({q(1), q(1), q(1)}, {q(2), q(3), q(5)});
    const std::vector<Vec3q16> placed = place(raw);
    for (std::size_t i = 0; i < raw.size(); ++i) {
        EXPECT_EQ(placed[i].x, (i & 1) ? 16384 : -16384) << i;
        EXPECT_EQ(placed[i].y, (i & 2) ? 32768 : -32768) << i;
        EXPECT_EQ(placed[i].z, (i & 4) ? 65536 : -65536) << i;
    }
}

TEST(Place, InteriorPointsByHand) {
    // Same box plus interior points: (1.5,2,3) is the centre -> 0; (1.75, 2.5, 4) -> (0.125, 0.25,
    // 0.5) -> (8192, 16384, 32768); (1.25, 1.5, 1.5) -> (-0.125, -0.25, -0.75) -> (-8192, -16384,
    // -49152).
    std::vector<Vec3q32> raw = box_corners({q(1), q(1), q(1)}, {q(2), q(3), q(5)});
    raw.push_back({q(3) / 2, q(2), q(3)});
    raw.push_back({q(7) / 4, q(5) / 2, q(4)});
    raw.push_back({q(5) / 4, q(3) / 2, q(3) / 2});
    const std::vector<Vec3q16> placed = place(raw);
    EXPECT_EQ(t(placed[8]), t(0, 0, 0));
    EXPECT_EQ(t(placed[9]), t(8192, 16384, 32768));
    EXPECT_EQ(t(placed[10]), t(-8192, -16384, -49152));
}

TEST(Place, LongestAxisCanBeAnyAxis) {
    // Extent 8 along x: centre (0, 0.5, -1); (-4, 0, -1) -> (-1, -0.125, 0).
    const std::vector<Vec3q32> raw = {
        {q(-4), q(0), q(-1)}, {q(4), q(1), q(-1)}, {q(0), q(0), q(-2)}, {q(0), q(1), q(0)}};
    const std::vector<Vec3q16> placed = place(raw);
    EXPECT_EQ(t(placed[0]), t(-65536, -8192, 0));
    EXPECT_EQ(t(placed[1]), t(65536, 8192, 0));
    EXPECT_EQ(t(placed[2]), t(0, -8192, -16384));
    EXPECT_EQ(t(placed[3]), t(0, 8192, 16384));
}

TEST(Place, HalfUnitCoordinates) {
    // The course's small bodies: coordinates +-0.5, extent 1, scale 2; 0.1 -> 0.2 -> 13107.2.
    std::vector<Vec3q32> raw = box_corners({-q(1) / 2, -q(1) / 2, -q(1) / 2}, {q(1) / 2, q(1) / 2, q(1) / 2});
    raw.push_back({micro(100000), micro(-250000), micro(333333)});
    const std::vector<Vec3q16> placed = place(raw);
    for (std::size_t i = 0; i < 8; ++i) {
        EXPECT_EQ(t(placed[i]), t((i & 1) ? 65536 : -65536, (i & 2) ? 65536 : -65536, (i & 4) ? 65536 : -65536));
    }
    // 0.1 * 2 * 65536 = 13107.2 -> 13107; -0.25 * 2 = -0.5 -> -32768; 0.333333 * 2 * 65536 = 43690.6
    EXPECT_EQ(placed[8].x, 13107);
    EXPECT_EQ(placed[8].y, -32768);
    EXPECT_NEAR(placed[8].z, 43690.6, 1.0);
    expect_near_reference(raw, placed);
}

TEST(Place, BullRangeKeepsPrecision) {
    // bull.obj's bounding box: x -2060.574463..1978.578857, y 356.500702..3177.816406,
    // z -1429.878052..1580.072998; extent 4039.15332 along x, centre x -40.997803.
    const std::vector<Vec3q32> raw = {
        {micro(-2060574463), micro(356500702), micro(-1429878052)},
        {micro(1978578857), micro(3177816406), micro(1580072998)},
        {micro(-40997803), micro(1767158554), micro(75097473)},  // the centre
        {micro(123456789), micro(2000000000), micro(-1000000000)},
        {micro(-2000000001), micro(400000001), micro(1500000001)},
        {micro(1), micro(1000000000), micro(-1)},
    };
    const std::vector<Vec3q16> placed = place(raw);
    // The longest side spans [-1, 1] exactly.
    EXPECT_EQ(placed[0].x, -65536);
    EXPECT_EQ(placed[1].x, 65536);
    // The centre maps to 0 (to within the rounding of the decimal inputs: a millionth of 4039).
    EXPECT_NEAR(placed[2].x, 0, 1);
    EXPECT_NEAR(placed[2].y, 0, 1);
    EXPECT_NEAR(placed[2].z, 0, 1);
    // y: (356.500702 - 1767.158554) * 2 / 4039.15332 = -2821.315704 / 4039.15332 = -0.6984918,
    // * 65536 = -45776.36.
    EXPECT_NEAR(placed[0].y, -45776.36, 1.0);
    expect_near_reference(raw, placed);
}

// 50 random vertices in a cube of 2^scale_bits raw units, anywhere in the raw range.
std::vector<Vec3q32> random_body(std::mt19937_64& rng, int scale_bits) {
    const std::int64_t span = std::int64_t{1} << scale_bits;
    const std::int64_t room = kMaxRawQ32 - span;
    const std::int64_t offset = static_cast<std::int64_t>(rng() % static_cast<std::uint64_t>(room)) - room / 2;
    std::vector<Vec3q32> raw;
    for (int i = 0; i < 50; ++i) {
        const auto c = [&] { return offset + static_cast<std::int64_t>(rng() % static_cast<std::uint64_t>(span)); };
        raw.push_back({c(), c(), c()});
    }
    return raw;
}

TEST(Place, RandomBodiesOfEveryScale) {
    // Bodies from 2^-12 units (2^20 raw) up to 2^29 units across.
    std::mt19937_64 rng(61);
    for (int scale_bits = 20; scale_bits <= 61; ++scale_bits) {
        const std::vector<Vec3q32> raw = random_body(rng, scale_bits);
        const std::vector<Vec3q16> placed = place(raw);
        SCOPED_TRACE(scale_bits);
        expect_near_reference(raw, placed);
        for (const Vec3q16& p : placed) {
            EXPECT_LE(std::abs(p.x), 65536);
            EXPECT_LE(std::abs(p.y), 65536);
            EXPECT_LE(std::abs(p.z), 65536);
        }
    }
}

TEST(Place, SmallRandomBodiesKeepPrecision) {
    // Bodies 2^8..2^19 raw units across (6e-8..1.2e-4 units): the result must still be within one
    // Q16.16 unit of 2 (v - centre) / extent, centre = (min + max) / 2.
    std::mt19937_64 rng(62);
    for (int scale_bits = 8; scale_bits < 20; ++scale_bits) {
        SCOPED_TRACE(scale_bits);
        const std::vector<Vec3q32> raw = random_body(rng, scale_bits);
        expect_near_reference(raw, place(raw));
    }
}

TEST(Place, LargeBody) {
    // h = 2^61 raw (2^29 units): x and y span [-h, h], z [-h/2, h/2]: centre 0, extent 2h, so
    // placed = c / h: h/4 -> 0.25 -> 16384, -h/2 -> -32768.
    const std::int64_t h = std::int64_t{1} << 61;
    const std::vector<Vec3q16> placed = place({{-h, -h, 0}, {h, h, h / 2}, {h / 4, -h / 2, -h / 2}});
    EXPECT_EQ(t(placed[0]), t(-65536, -65536, 0));
    EXPECT_EQ(t(placed[1]), t(65536, 65536, 32768));
    EXPECT_EQ(t(placed[2]), t(16384, -32768, -32768));
}

TEST(Place, RawRangeExtremes) {
    // The largest raw coordinates the parser accepts (2^62 - 1, just below 2^30 units) on both
    // sides: the extent is 2^63 - 2, the largest there can be.
    const std::vector<Vec3q32> raw = {{-kMaxRawQ32, -kMaxRawQ32, 0},
                                      {kMaxRawQ32, kMaxRawQ32, 0},
                                      {0, -kMaxRawQ32, kMaxRawQ32 / 2},
                                      {kMaxRawQ32 / 2, 0, -kMaxRawQ32 / 2}};
    const std::vector<Vec3q16> placed = place(raw);
    // Centre (0, 0, 0), extent 2^63 - 2 along x and y, so each coordinate maps to c / 2^62 * 65536.
    EXPECT_EQ(t(placed[0]), t(-65536, -65536, 0));
    EXPECT_EQ(t(placed[1]), t(65536, 65536, 0));
    EXPECT_EQ(t(placed[2]), t(0, -65536, 32768));
    EXPECT_EQ(t(placed[3]), t(32768, 0, -32768));
}

TEST(Place, OneVertexOffTheCentreByARawUnit) {
    // Small bodies: the longest side must still span [-1, 1] exactly (place.hpp). Two vertices
    // 1 and 3 raw units apart along x, centre half-way between them.
    const std::vector<Vec3q16> one = place({{0, 0, 0}, {1, 0, 0}});
    EXPECT_EQ(t(one[0]), t(-65536, 0, 0));
    EXPECT_EQ(t(one[1]), t(65536, 0, 0));
    const std::vector<Vec3q16> three = place({{0, 0, 0}, {3, 0, 0}});
    EXPECT_EQ(t(three[0]), t(-65536, 0, 0));
    EXPECT_EQ(t(three[1]), t(65536, 0, 0));
    // Extent 9 along both x and y.
    const std::vector<Vec3q16> nine = place({{5, 7, 0}, {-4, -2, 0}});
    EXPECT_EQ(t(nine[0]), t(65536, 65536, 0));
    EXPECT_EQ(t(nine[1]), t(-65536, -65536, 0));
}

TEST(Place, OddExtentOfAnySize) {
    // Odd raw extents 2^k + 1: the ends of the longest side must map to exactly -1 and +1.
    for (int k = 1; k <= 61; ++k) {
        const std::int64_t size = (std::int64_t{1} << k) + 1;
        const std::vector<Vec3q16> placed = place({{-7, 0, 0}, {size - 7, 0, 0}});
        EXPECT_EQ(placed[0].x, -65536) << "k = " << k;
        EXPECT_EQ(placed[1].x, 65536) << "k = " << k;
    }
}

TEST(Place, SingleVertexIsZeroExtent) { place({{q(3), q(-2), q(1)}}, Status::zero_extent); }

TEST(Place, AllVerticesAtOnePointIsZeroExtent) {
    place({{q(3), q(-2), q(1)}, {q(3), q(-2), q(1)}, {q(3), q(-2), q(1)}}, Status::zero_extent);
}

TEST(Place, NoVertices) {
    std::vector<Vec3q16> placed(4);
    EXPECT_EQ(place_in_work_space({}, placed), Status::no_vertices);
    EXPECT_EQ(place_in_work_space({}, {}), Status::no_vertices);
}

TEST(Place, StorageTooSmall) {
    const std::vector<Vec3q32> raw = box_corners({q(1), q(1), q(1)}, {q(2), q(3), q(5)});
    std::vector<Vec3q16> placed(7);
    EXPECT_EQ(place_in_work_space(raw, placed), Status::storage_too_small);
    EXPECT_EQ(place_in_work_space(raw, {}), Status::storage_too_small);
    // Larger storage is fine.
    std::vector<Vec3q16> larger(9);
    EXPECT_EQ(place_in_work_space(raw, larger), Status::ok);
    EXPECT_EQ(t(larger[7]), t(16384, 32768, 65536));
}

}  // namespace
}  // namespace fxr
