// Decimal text to fixed point, without floating point and correctly rounded.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string_view>

#include <fxr/config.hpp>
#include <fxr/status.hpp>

FXR_BEGIN_NAMESPACE

struct DecimalResult {
    Status status;          // ok, bad_number, or number_out_of_range
    std::int64_t value_q32; // Q32.32, round-half-to-even of the exact decimal value; 0 on error
    std::size_t length;     // characters consumed from the start of the text (for bad_number:
                            // the offset where the syntax broke)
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
DecimalResult parse_decimal_q32(std::string_view text);

// Whether text[pos] (pos < text.size()) is a blank of OBJ text, which separates tokens: space,
// tab, CR, LF, VT, FF, or a backslash right before CR, LF or the end of the text (a line
// continuation).
bool is_blank_at(std::string_view text, std::size_t pos);

FXR_END_NAMESPACE
