#include "options.hpp"

#include <array>
#include <charconv>
#include <cstdlib>
#include <string>

#include "mesh/decimal.hpp"
#include <fxr/fixed.hpp>
#include <fxr/detail/arithmetic.hpp>

namespace fxr::host {
namespace {

// Splits "a,b,c" into exactly `n` fields.
template <std::size_t N>
std::optional<std::array<std::string_view, N>> split(std::string_view text) {
    std::array<std::string_view, N> fields;
    for (std::size_t i = 0; i < N; ++i) {
        const std::size_t comma = text.find(',');
        if ((i + 1 < N) != (comma != std::string_view::npos)) return std::nullopt;
        fields[i] = text.substr(0, comma);
        text = comma == std::string_view::npos ? std::string_view{} : text.substr(comma + 1);
    }
    return fields;
}

// A fraction's exact decimal digits rounded half up to `digits` places, its trailing zeros dropped;
// `carry`: the rounding carried into the whole part (0.96 to one place: "", carry).
std::string rounded_fraction(const std::string& exact, std::size_t digits, bool& carry) {
    std::string kept = exact.substr(0, digits);
    carry = false;
    if (digits < exact.size() && exact[digits] >= '5') {
        std::size_t i = kept.size();
        while (i > 0 && kept[i - 1] == '9') kept[--i] = '0';
        if (i == 0)
            carry = true;
        else
            ++kept[i - 1];
    }
    while (!kept.empty() && kept.back() == '0') kept.pop_back();
    return kept;
}

}  // namespace

std::optional<std::int32_t> parse_q16(std::string_view text) {
    const DecimalResult d = parse_decimal_q32(text);
    if (d.status != Status::ok || d.length != text.size()) return std::nullopt;
    const std::int64_t q16 = detail::shift_round(d.value_q32, kQ32 - kQ16);
    if (q16 <= -(std::int64_t{1} << 31) || q16 >= (std::int64_t{1} << 31)) return std::nullopt;
    return static_cast<std::int32_t>(q16);
}

std::optional<Q15> parse_q15(std::string_view text) {
    const DecimalResult d = parse_decimal_q32(text);
    if (d.status != Status::ok || d.length != text.size() || d.value_q32 < 0 || d.value_q32 > kOneQ32)
        return std::nullopt;
    return Q15{static_cast<std::int32_t>(detail::shift_round(d.value_q32, kQ32 - kQ15))};
}

std::optional<std::pair<std::string_view, std::string_view>> split_pair(std::string_view text) {
    const auto fields = split<2>(text);
    if (!fields) return std::nullopt;
    return std::pair{(*fields)[0], (*fields)[1]};
}

std::optional<Vec3q16> parse_vec3(std::string_view text) {
    const auto fields = split<3>(text);
    if (!fields) return std::nullopt;
    const auto x = parse_q16((*fields)[0]), y = parse_q16((*fields)[1]), z = parse_q16((*fields)[2]);
    if (!x || !y || !z) return std::nullopt;
    return Vec3q16{*x, *y, *z};
}

std::optional<int> parse_count(std::string_view text) {
    int value = 0;
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (text.empty() || error != std::errc{} || end != text.data() + text.size() || value < 0) return std::nullopt;
    return value;
}

std::optional<std::pair<int, int>> parse_size(std::string_view text) {
    const std::size_t x = text.find('x');
    if (x == std::string_view::npos) return std::nullopt;
    const auto width = parse_count(text.substr(0, x)), height = parse_count(text.substr(x + 1));
    if (!width || !height) return std::nullopt;
    return std::pair{*width, *height};
}

std::optional<Rgb888> parse_color(std::string_view text) {
    if (!text.empty() && text[0] == '#') text.remove_prefix(1);
    unsigned value = 0;
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value, 16);
    if (text.size() != 6 || error != std::errc{} || end != text.data() + text.size()) return std::nullopt;
    return Rgb888{static_cast<std::uint8_t>(value >> 16), static_cast<std::uint8_t>(value >> 8),
                  static_cast<std::uint8_t>(value)};
}

std::string q16_decimal(std::int32_t v) {
    const std::int64_t magnitude = std::abs(std::int64_t{v});
    std::string text;
    if (v < 0) text.push_back('-');
    text.append(std::to_string(magnitude >> kQ16));
    // The fraction f / 2^16 = f * 152587890625 / 10^16 exactly (5^16 = 152587890625).
    const std::int64_t fraction = (magnitude & (kOneQ16 - 1)) * 152587890625LL;
    if (fraction != 0) {
        std::string digits = std::to_string(fraction);
        digits.insert(0, 16 - digits.size(), '0');
        while (digits.back() == '0') digits.pop_back();
        text.push_back('.');
        text.append(digits);
    }
    return text;
}

std::string q15_decimal(Q15 k) {
    // The exact decimal digits of k / 2^15 (at most 15), then the fewest of them, rounded half up,
    // that read back to k.
    const std::int32_t integer = k.raw >> kQ15;
    std::string exact;
    for (std::int32_t f = k.raw & (kOneQ15 - 1); f != 0; f &= kOneQ15 - 1) {
        f *= 10;
        exact.push_back(static_cast<char>('0' + (f >> kQ15)));
    }
    for (std::size_t digits = 0;; ++digits) {
        bool carry = false;
        const std::string kept = rounded_fraction(exact, digits, carry);
        const std::string text = std::to_string(integer + (carry ? 1 : 0)) + (kept.empty() ? "" : "." + kept);
        if (parse_q15(text) == k) return text;
    }
}

std::string q32_decimal(std::int64_t raw) {
    const std::uint64_t magnitude = detail::abs_u64(raw);
    const std::uint64_t fraction_mask = (std::uint64_t{1} << kQ32) - 1;
    // The exact decimal digits of the fraction f / 2^32 (at most 32: 2^-32 = 5^32 / 10^32).
    std::string exact;
    for (std::uint64_t f = magnitude & fraction_mask; f != 0; f &= fraction_mask) {
        f *= 10;
        exact.push_back(static_cast<char>('0' + (f >> kQ32)));
    }
    for (std::size_t digits = 0;; ++digits) {
        // Rounded to `digits` places, half up; the exact expansion (digits = size) always reads back.
        bool carry = false;
        const std::string kept = rounded_fraction(exact, digits, carry);
        const std::uint64_t integer = (magnitude >> kQ32) + (carry ? 1 : 0);
        std::string text = (raw < 0 && (integer != 0 || !kept.empty()) ? "-" : "") + std::to_string(integer);
        if (!kept.empty()) text += "." + kept;
        const DecimalResult back = parse_decimal_q32(text);
        if (back.status == Status::ok && back.value_q32 == raw) return text;
    }
}

}  // namespace fxr::host
