// Parsing of command-line values. Decimals go through the core's exact decimal reader, so a scene
// given on the command line is the same bits on every machine.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>

#include <fxr/color.hpp>
#include <fxr/fixed.hpp>
#include <fxr/vec.hpp>

namespace fxr::host {

// "1.5" -> Q16.16, rounded to nearest; nullopt if malformed or beyond +-32767.
std::optional<std::int32_t> parse_q16(std::string_view text);
// "0.25" -> a coefficient in [0, 1], Q1.15, rounded once from the exact decimal; nullopt otherwise.
std::optional<Q15> parse_q15(std::string_view text);
// "A,B" -> the two fields, unparsed.
std::optional<std::pair<std::string_view, std::string_view>> split_pair(std::string_view text);
// "X,Y,Z" -> Q16.16 components.
std::optional<Vec3q16> parse_vec3(std::string_view text);
// "WxH" -> positive integers.
std::optional<std::pair<int, int>> parse_size(std::string_view text);
// "RRGGBB" (optionally with a leading '#') -> colour.
std::optional<Rgb888> parse_color(std::string_view text);
// A non-negative decimal integer below 2^31.
std::optional<int> parse_count(std::string_view text);
// A Q16.16 value as its exact decimal ("1.5", "-0.0000152587890625"); parse_q16 reads it back.
std::string q16_decimal(std::int32_t v);
// A coefficient (Q1.15, 0 .. 1) as the shortest decimal that parse_q15 reads back to it ("0.9"
// for 29491, where the exact value is 0.899993896484375).
std::string q15_decimal(Q15 k);
// A Q32.32 value within parse_decimal_q32's range (|raw| <= kMaxRawQ32) as the shortest decimal
// that reads back to the same value ("0.5", "-3000.25").
std::string q32_decimal(std::int64_t raw);

}  // namespace fxr::host
