// wide_multiply.hpp's products in 32-bit words (what Armv6-M runs, where the compiler would call
// __aeabi_lmul) against the native 64-bit products: the corners of both ranges, every product of
// 16-bit-half boundaries (where the middle sum's and the low word's carries happen), and random
// operands.

#include <fxr/detail/wide_multiply.hpp>

#include <gtest/gtest.h>

#include <cstdint>
#include <limits>
#include <random>
#include <vector>

namespace fxr {
namespace {
using namespace fxr::detail;  // the core's internals under test

std::vector<std::uint32_t> edge_operands() {
    std::vector<std::uint32_t> values;
    for (const std::uint32_t base : {0u, 0xFFFFu, 0x10000u, 0x7FFFFFFFu, 0x80000000u, 0xFFFF0000u, 0xFFFFFFFFu}) {
        for (const std::uint32_t delta : {0u, 1u, 2u, 0xFFFFFFFFu, 0xFFFFFFFEu}) values.push_back(base + delta);
    }
    return values;
}

// multiply(a, b) against the native product, Word a times Word b widened to Wide, for every pair of
// edge operands and for 500,000 pairs of random words from `seed` (the operands' bits as Word).
template <typename Word, typename Wide, typename Multiply>
void expect_native_products(Multiply multiply, std::mt19937::result_type seed) {
    const std::vector<std::uint32_t> edges = edge_operands();
    for (const std::uint32_t a_bits : edges) {
        for (const std::uint32_t b_bits : edges) {
            const auto a = static_cast<Word>(a_bits), b = static_cast<Word>(b_bits);
            ASSERT_EQ(multiply(a, b), Wide{a} * b) << a << " " << b;
        }
    }
    std::mt19937 random(seed);
    for (int i = 0; i < 500000; ++i) {
        const auto a = static_cast<Word>(random()), b = static_cast<Word>(random());
        ASSERT_EQ(multiply(a, b), Wide{a} * b) << a << " " << b;
    }
}

TEST(WideMultiply, UnsignedWordsAreTheNativeProduct) {
    expect_native_products<std::uint32_t, std::uint64_t>(umul_wide_words, 16);
}

TEST(WideMultiply, SignedWordsAreTheNativeProduct) {
    expect_native_products<std::int32_t, std::int64_t>(mul_wide_words, 61);
}

// b in [-2^15, 2^15]: its ends and every boundary of a's 16-bit halves, then random operands.
TEST(WideMultiply, ShortWordsAreTheNativeProduct) {
    const std::vector<std::uint32_t> edges = edge_operands();
    for (const std::uint32_t a_bits : edges) {
        for (const std::int32_t b : {-32768, -32767, -1, 0, 1, 32767, 32768}) {
            const auto a = static_cast<std::int32_t>(a_bits);
            ASSERT_EQ(mul_wide_short_words(a, b), std::int64_t{a} * b) << a << " " << b;
        }
    }
    std::mt19937 random(15);
    for (int i = 0; i < 500000; ++i) {
        const auto a = static_cast<std::int32_t>(random());
        const auto b = static_cast<std::int32_t>(random() % 65537) - 32768;
        ASSERT_EQ(mul_wide_short_words(a, b), std::int64_t{a} * b) << a << " " << b;
    }
}

TEST(WideMultiply, SixtyFourByThirtyTwoIsTheProductWhereItFits) {
    std::mt19937_64 random(64);
    for (int i = 0; i < 200000; ++i) {
        const auto b = static_cast<std::int32_t>(random());
        const std::int64_t limit = std::numeric_limits<std::int64_t>::max() /
                                   (b == 0 ? 1 : (b < 0 ? -std::int64_t{b} : b));
        const auto a = static_cast<std::int64_t>(random() % static_cast<std::uint64_t>(limit)) * (i % 2 == 0 ? 1 : -1);
        ASSERT_EQ(mul_64_by_32_words(a, b), a * b) << a << " " << b;
    }
}

}  // namespace
}  // namespace fxr
