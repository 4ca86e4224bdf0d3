// Decimal text to fixed point, without floating point and correctly rounded.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string_view>

#include <fxr/config.hpp>
#include <fxr/status.hpp>

FXR_BEGIN_NAMESPACE

// The decimal order of a number's leading nonzero digit: n where 10^n <= |value| < 10^(n+1) (the
// exact value, before any rounding: 0.00042 is -4, 5e8 is 8), or kZeroOrder for zero. Saturates
// at +-kMaxOrder (an exponent of 10^15 digits).
inline constexpr std::int64_t kMaxOrder = 2'000'000'000'000'000;
inline constexpr std::int64_t kZeroOrder = -kMaxOrder - 1;

struct DecimalResult {
    Status status;           // ok, bad_number, or number_out_of_range
    std::int64_t value_q32;  // Q32.32, round-half-to-even of the exact decimal value; 0 on error
    std::size_t length;      // characters consumed from the start of the text (for bad_number:
                             // the offset where the syntax broke)
    std::int64_t order;      // the exact value's decimal order (above), unshifted; also for
                             // number_out_of_range (kZeroOrder for bad_number)
};

// Parses one number at the start of `text` (no leading whitespace):
//
//   [+-] ( digits [ . [digits] ] | . digits ) [ (e|E) [+-] digits ]
//
// so "1.", "+.25" and "1E5" are numbers; "", ".", "-", "1e", "e5", "--1", "nan" and "inf" are not.
// The number must end at the end of the text, at a blank (is_blank_at) or at a '/'; any other
// character right after it (as in "1.2.3", "1x", "1,5" or a NUL) makes it bad_number. The exact decimal value is rounded to the nearest Q32.32 (ties to even, symmetric
// for negative values), however many digits and however large an exponent it has: "1e-400" is 0.
// |value| after rounding must stay below 2^30 (raw <= kMaxRawQ32) or the result is
// number_out_of_range. Syntax is checked first, so "1e400x" is bad_number.
// `decimal_shift` multiplies the exact value by 10^decimal_shift before it is rounded (the point
// moved, no arithmetic: exact at any shift), so that a body far below or above Q32.32's range is
// read at full precision (prepare.cpp's placement from exact decimals).
DecimalResult parse_decimal_q32(std::string_view text, std::int64_t decimal_shift = 0);

// Whether text[pos] (pos < text.size()) is a blank of OBJ text, which separates tokens: space,
// tab, CR, LF, VT, FF, or a backslash right before CR, LF or the end of the text (a line
// continuation). Inline: the line and token scans call it for every character of the text.
inline bool is_blank_at(std::string_view text, std::size_t pos) {
    const char c = text[pos];
    const auto line_end = [](char e) { return e == '\n' || e == '\r'; };
    if (c == '\\') return pos + 1 == text.size() || line_end(text[pos + 1]);
    return c == ' ' || c == '\t' || c == '\v' || c == '\f' || line_end(c);
}

// The optional sign of a number at text[pos]: its length (1 for '+' or '-', 0 for none), and in
// `negative` whether it is '-'. The number scan and the OBJ corner scan read signs with it.
inline std::size_t sign_length(std::string_view text, std::size_t pos, bool& negative) {
    const bool sign = pos < text.size() && (text[pos] == '+' || text[pos] == '-');
    negative = sign && text[pos] == '-';
    return sign ? 1 : 0;
}

FXR_END_NAMESPACE
