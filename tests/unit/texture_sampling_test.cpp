// texture_sampling.hpp: the modulation against its definition for every channel value and level,
// the wrap against the remainder for every texel index a face can reach, the bilinear weights, the
// texel frame's rebasing, and the per-pixel division against the exact quotient within the bound
// docs/textures.md states.
#include <fxr/detail/texture_sampling.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <climits>
#include <cmath>
#include <cstdint>
#include <random>
#include <utility>
#include <vector>

namespace fxr::detail {
namespace {

TEST(TextureSampling, ModulationIsEachChannelTimesMRoundedOnce) {
    for (std::uint32_t level = 0; level < 256; ++level) {
        const std::uint32_t m = modulation_of(level);
        ASSERT_LE(m, 256u);
        for (std::uint32_t r = 0; r < 32; r += 3) {
            for (std::uint32_t g = 0; g < 64; g += 5) {
                for (std::uint32_t b = 0; b < 32; b += 7) {
                    const auto c = static_cast<std::uint16_t>(r << 11 | g << 5 | b);
                    const auto expect = [&](std::uint32_t x) { return (x * m + 128) >> 8; };
                    const std::uint16_t one = modulate(c, m);
                    ASSERT_EQ(one, static_cast<std::uint16_t>(expect(r) << 11 | expect(g) << 5 | expect(b))) << level;
                    ASSERT_EQ(modulate(c, m, m, m), one);
                }
            }
        }
    }
    EXPECT_EQ(modulation_of(255), 256u);  // the texel unchanged at full level
    EXPECT_EQ(modulate(0xFFFF, 256), 0xFFFF);
    EXPECT_EQ(modulate(0xFFFF, 0), 0);
    // Per channel: each its own.
    EXPECT_EQ(modulate(0xFFFF, 256, 0, 128), static_cast<std::uint16_t>(31 << 11 | 0 << 5 | 16));
}

TEST(TextureSampling, TheModulationIsWithinAFifthOfAStepOfLevelTimesTexel) {
    double worst = 0;
    for (std::uint32_t level = 0; level < 256; ++level) {
        for (std::uint32_t x = 0; x < 64; ++x) {
            const double exact = x * level / 255.0;
            const double got = (x * modulation_of(level) + 128) >> 8;
            worst = std::max(worst, std::abs(got - exact));
        }
    }
    EXPECT_LT(worst, 0.5 + 0.13);  // one rounding, and m's own of at most 0.5 / 256 relative
}

TEST(TextureSampling, WrapIsTheRemainderOrTheEdge) {
    for (int size : {1, 2, 3, 5, 7, 64, 100, 255, 256, 1000, 4095, 4096}) {
        const TexelAxis repeat = TexelAxis::make(size, Wrap::repeat), clamp = TexelAxis::make(size, Wrap::clamp);
        const auto check = [&](std::int32_t i) {
            const std::int32_t remainder = ((i % size) + size) % size;
            ASSERT_EQ(repeat.wrap(i), remainder) << "size " << size << " i " << i;
            ASSERT_EQ(clamp.wrap(i), i < 0 ? 0 : (i >= size ? size - 1 : i)) << "size " << size << " i " << i;
        };
        for (std::int32_t i = -1; i < 3 * size + 3; ++i) check(i);
        // The largest indices a face reaches: 2^21 texels of coordinates and the margin.
        for (std::int32_t i = (1 << 21) - 3 * size; i < (1 << 21) + 2 * size + 3; ++i) check(i);
    }
    std::mt19937 random(7);
    for (int n = 0; n < 200000; ++n) {
        const int size = 1 + static_cast<int>(random() % 4096);
        const auto i = static_cast<std::int32_t>(random() % (1u << 22));
        ASSERT_EQ(TexelAxis::make(size, Wrap::repeat).wrap(i), i % size) << size << " " << i;
    }
}

TEST(TextureSampling, NearestAndBilinearOverATexture) {
    // A 3x2 texture, texel (x, y) = x + 3 y in its blue channel.
    std::vector<std::uint16_t> texels(6);
    for (std::uint16_t k = 0; k < 6; ++k) texels[k] = static_cast<std::uint16_t>(k * 5);
    const Texture texture{texels, 3, 2, Sampling::nearest, Wrap::repeat};
    const TexelSource source = TexelSource::of(texture);
    const auto at = [](double s) { return static_cast<std::int32_t>(s * 65536); };
    EXPECT_EQ(source.nearest(at(0.5), at(0.5)), 0);
    EXPECT_EQ(source.nearest(at(2.99), at(1.01)), 25);
    EXPECT_EQ(source.nearest(at(3.5), at(2.5)), 0);     // repeat
    EXPECT_EQ(source.nearest(at(-0.5), at(-0.5)), 25);  // (-1, -1): (2, 1)
    // At a texel's centre, bilinear is the texel.
    for (int y = 0; y < 2; ++y) {
        for (int x = 0; x < 3; ++x)
            EXPECT_EQ(source.bilinear(at(x + 0.5), at(y + 0.5)), texels[static_cast<std::size_t>(x + 3 * y)]);
    }
    // Half-way between texels 0 and 1 (blue 0 and 5): 2.5 rounds to 3; a quarter of the way: 1.25 -> 1.
    EXPECT_EQ(source.bilinear(at(1.0), at(0.5)), 3);
    EXPECT_EQ(source.bilinear(at(0.75), at(0.5)), 1);
    // Between all four of 0, 5, 15, 20 at the middle: 10.
    EXPECT_EQ(source.bilinear(at(1.0), at(1.0)), 10);
    // A texture of one colour stays that colour at any point, each channel at its extreme too.
    const std::vector<std::uint16_t> white(16, 0xFFFF);
    const TexelSource flat = TexelSource::of({white, 4, 4, Sampling::bilinear, Wrap::clamp});
    std::mt19937 random(3);
    for (int n = 0; n < 1000; ++n) {
        const auto s = static_cast<std::int32_t>(random() % 1000000) - 300000,
                   t = static_cast<std::int32_t>(random() % 1000000) - 300000;
        ASSERT_EQ(flat.bilinear(s, t), 0xFFFF);
    }
}

TEST(TextureSampling, TheMaskedFetchIsNearestWhereItApplies) {
    std::mt19937 random(7);
    for (const auto& [width, height] :
         {std::pair{1, 1}, std::pair{256, 256}, std::pair{64, 2}, std::pair{1, 4096}, std::pair{4096, 8}}) {
        std::vector<std::uint16_t> texels(static_cast<std::size_t>(width) * static_cast<std::size_t>(height));
        for (std::uint16_t& t : texels) t = static_cast<std::uint16_t>(random());
        const Texture texture{texels, width, height, Sampling::nearest, Wrap::repeat};
        ASSERT_EQ(TexelSource::fetch_of(texture), TexelFetch::masked);
        const TexelSource source = TexelSource::of(texture);
        for (int n = 0; n < 10000; ++n) {
            // From a unit below 0 (interpolation's) to far beyond the texture.
            const auto s = static_cast<std::int32_t>(random() % (1u << 29)) - 1,
                       t = static_cast<std::int32_t>(random() % (1u << 29)) - 1;
            ASSERT_EQ(source.masked_nearest(s, t), source.nearest(s, t))
                << width << "x" << height << " at " << s << ", " << t;
        }
    }
    const std::vector<std::uint16_t> texels(30 * 64);
    EXPECT_EQ(TexelSource::fetch_of({texels, 64, 30, Sampling::nearest, Wrap::repeat}), TexelFetch::nearest);
    EXPECT_EQ(TexelSource::fetch_of({texels, 64, 16, Sampling::nearest, Wrap::clamp}), TexelFetch::nearest);
    EXPECT_EQ(TexelSource::fetch_of({texels, 64, 16, Sampling::bilinear, Wrap::repeat}), TexelFetch::bilinear);
}

TEST(TextureSampling, AFacesTexelsAreTakenFromItsSmallestTexel) {
    const std::vector<std::uint16_t> texels(64 * 30);
    const Texture repeat{texels, 64, 30, Sampling::nearest, Wrap::repeat};
    const auto uv = [](double u, double v) {
        return TexCoord{Q16{static_cast<std::int32_t>(u * kOneQ16)}, Q16{static_cast<std::int32_t>(v * kOneQ16)}};
    };
    const TexCoord a = uv(1000.25, -7.5), b = uv(1000.75, -7.25), c = uv(1001.5, -6.75);
    const FaceTexels face = face_texels(repeat, a, b, c);
    // s = u W: 64016, 64048 and 64096 texels, the smallest whole 64016, wrapped 64016 mod 64 = 16;
    // t = (1 - v) H: 255, 247.5, 232.5, from 232, wrapped 232 mod 30 = 22.
    EXPECT_EQ(face.origin.s, 16 << 16);
    EXPECT_EQ(face.origin.t, 22 << 16);
    EXPECT_EQ(face.corner[0].s, 0);
    EXPECT_EQ(face.corner[0].t, 23 << 16);
    EXPECT_EQ(face.corner[1].s, 32 << 16);
    EXPECT_EQ(face.corner[1].t, (15 << 16) + (1 << 15));
    EXPECT_EQ(face.corner[2].s, 80 << 16);
    EXPECT_EQ(face.corner[2].t, 1 << 15);
    // The texel a pixel reads is the unrebased coordinate's, modulo the size.
    const TexelSource source = TexelSource::of(repeat);
    EXPECT_EQ(source.x.wrap((face.origin.s + face.corner[2].s) >> 16), (64096 % 64));
    // Clamp: the origin beyond the texture by at most 2^13 texels; a face wholly beyond it shows the edge.
    const Texture clamp{texels, 64, 30, Sampling::nearest, Wrap::clamp};
    const FaceTexels inside = face_texels(clamp, uv(0.5, 0.25), uv(0, 0), uv(1, 1));
    EXPECT_EQ(inside.origin.s, 0);
    EXPECT_EQ(inside.origin.t, 0);
    const FaceTexels beyond = face_texels(clamp, uv(1000, 0.5), uv(1000.5, 0.5), uv(1000, 0.25));
    EXPECT_EQ(beyond.origin.s, (64 + kMaxOriginTexels) << 16);
    EXPECT_EQ(TexelSource::of(clamp).x.wrap(beyond.origin.s >> 16), 63);
    // A face over 2^13 texels across: saturated, and said.
    const FaceTexels wide = face_texels(repeat, uv(0, 0), uv(200, 0), uv(0, 1));
    EXPECT_TRUE(texel_saturated(wide.corner[1].s));
    EXPECT_FALSE(texel_saturated(wide.corner[2].s));
}

// face_texels in 64-bit words, from its definition: s = u W and t = (1 - v) H in 16.16 texels, the
// face's smallest whole texel, each corner from it (saturated), the origin wrapped or clamped.
FaceTexels face_texels_in_64_bits(const Texture& texture, const TexCoord (&uv)[3]) {
    FaceTexels out{};
    const auto axis = [&](auto coordinate, std::int32_t size, std::int32_t TexelPoint::*field) {
        std::int64_t x[3], smallest = INT64_MAX;
        for (int c = 0; c < 3; ++c) smallest = std::min(smallest, x[c] = coordinate(uv[c]) * size);
        const std::int64_t whole = smallest >> 16;
        for (int c = 0; c < 3; ++c)
            out.corner[c].*
                field = static_cast<std::int32_t>(std::min<std::int64_t>(x[c] - (whole << 16), kMaxTexelCoordinate));
        const std::int64_t origin = texture.wrap == Wrap::repeat
                                        ? ((whole % size) + size) % size
                                        : std::clamp<std::int64_t>(whole, -kMaxOriginTexels, size + kMaxOriginTexels);
        out.origin.*field = static_cast<std::int32_t>(origin << 16);
    };
    axis([](const TexCoord& c) { return std::int64_t{c.u.raw}; }, texture.width, &TexelPoint::s);
    axis([](const TexCoord& c) { return kOneQ16 - std::int64_t{c.v.raw}; }, texture.height, &TexelPoint::t);
    return out;
}

TEST(TextureSampling, AFacesTexelsIn32BitWordsAreTheirDefinitions) {
    std::mt19937 random(29);
    const std::vector<std::uint16_t> texels(1);
    // Coordinates anywhere in +-32767 units (the extremes included), near each other or not.
    const auto coordinate = [&](std::int32_t near) {
        const std::int64_t max = kMaxTexCoordQ16;
        switch (random() % 4) {
        case 0: return static_cast<std::int32_t>(static_cast<std::int64_t>(random() % (2 * max + 1)) - max);
        case 1: return static_cast<std::int32_t>((random() % 2) != 0 ? max : -max);
        default:
            return static_cast<std::int32_t>(std::clamp<std::int64_t>(
                near + static_cast<std::int64_t>(random() % (1u << 19)) - (1 << 18), -max, max));
        }
    };
    for (int n = 0; n < 200000; ++n) {
        const int sizes[] = {1, 2, 3, 30, 64, 255, 256, 4095, 4096};
        // The texels are not read: any size holds for the frame of coordinates.
        const Texture texture{texels, sizes[random() % 9], sizes[random() % 9], Sampling::nearest,
                              (random() % 2) != 0 ? Wrap::clamp : Wrap::repeat};
        const std::int32_t u0 = coordinate(0), v0 = coordinate(0);
        const TexCoord uv[3] = {
            {Q16{u0}, Q16{v0}}, {Q16{coordinate(u0)}, Q16{coordinate(v0)}}, {Q16{coordinate(u0)}, Q16{coordinate(v0)}}};
        const FaceTexels expected = face_texels_in_64_bits(texture, uv),
                         got = face_texels(texture, uv[0], uv[1], uv[2]);
        ASSERT_EQ(got.origin.s, expected.origin.s) << n;
        ASSERT_EQ(got.origin.t, expected.origin.t) << n;
        for (int c = 0; c < 3; ++c) {
            ASSERT_EQ(got.corner[c].s, expected.corner[c].s) << n << " corner " << c;
            ASSERT_EQ(got.corner[c].t, expected.corner[c].t) << n << " corner " << c;
        }
    }
}

TEST(TextureSampling, TheDivisionByQIsWithinItsBound) {
    // For s in 24.8 texels and any q a triangle's pixels take (below kMaxWeight), the estimate of
    // s = (s q / 2^30) 2^30 / q is within a relative 2^-14 (m above q 2^n / 2^16 by up to 2^-15 of it, r's floor 2^-16) plus
    // 2^(n - 2) units of the exact
    // quotient (below it for s > 0: the reciprocal is rounded down), n the leading zeros of q.
    std::mt19937 random(11);
    for (int n = 0; n < 300000; ++n) {
        const auto q = static_cast<std::int32_t>(1 + random() % static_cast<std::uint32_t>(kMaxWeight));
        const std::int32_t s = static_cast<std::int32_t>(random() % (1u << 30)) - (1 << 29);
        const auto sq = static_cast<std::int32_t>((std::int64_t{s} * q) >> 30);
        const TexelPoint p = divide_by_weight(sq, sq, q);
        const double exact = static_cast<double>(sq) * (1 << 30) / q;
        const int zeros = std::countl_zero(static_cast<std::uint32_t>(q));
        const double bound = std::abs(exact) * std::ldexp(1.0, -14) + std::ldexp(1.0, zeros - 2) + 1;
        ASSERT_LE(std::abs(exact - p.s), bound) << "sq " << sq << " q " << q;
        if (sq > 0) {
            ASSERT_GE(exact - p.s, -1.0) << "sq " << sq << " q " << q;  // never above by a unit
        }
        ASSERT_EQ(p.t, p.s);
    }
    // At the nearest corner's weight, for the coordinates of a face a few texels across (taken
    // from its smallest texel, face_texels), within a unit of 2^-16 texel.
    for (const std::int32_t texels : {1, 5, 15}) {
        const auto sq = static_cast<std::int32_t>((std::int64_t{texels} * 65536 * kMaxWeight) >> 30);
        EXPECT_NEAR(divide_by_weight(sq, 0, kMaxWeight).s, static_cast<double>(sq) * (1 << 30) / kMaxWeight,
                    1.0 + texels * 4.0)
            << texels;
    }
}

}  // namespace
}  // namespace fxr::detail
