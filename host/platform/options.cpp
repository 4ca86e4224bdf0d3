#include "options.hpp"

#include <array>
#include <charconv>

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

} // namespace

std::optional<std::int32_t> parse_q16(std::string_view text) {
    const DecimalResult d = parse_decimal_q32(text);
    if (d.status != Status::ok || d.length != text.size()) return std::nullopt;
    const std::int64_t q16 = shift_round(d.value_q32, kQ32 - kQ16);
    if (q16 <= -(std::int64_t{1} << 31) || q16 >= (std::int64_t{1} << 31)) return std::nullopt;
    return static_cast<std::int32_t>(q16);
}

std::optional<Q15> parse_q15(std::string_view text) {
    const DecimalResult d = parse_decimal_q32(text);
    if (d.status != Status::ok || d.length != text.size() || d.value_q32 < 0 || d.value_q32 > kOneQ32) return std::nullopt;
    return Q15{static_cast<std::int32_t>(shift_round(d.value_q32, kQ32 - kQ15))};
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

} // namespace fxr::host
