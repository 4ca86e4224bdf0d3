// Decimal text to Q32.32, correctly rounded, with integer arithmetic only.
//
// The text is first checked against the syntax (see decimal.hpp) and split into its digits. The
// number is then the digit string D = (integer digits)(fraction digits) with the decimal point
// after `point` digits, point = (number of integer digits) + exponent, so that digit D[i] has the
// weight 10^(point-1-i). From D:
//
// - The integer part (digits with i < point, then point - |D| zeros when the exponent moves the
//   point past the end) is accumulated in 64 bits and rejected as soon as it reaches 2^30.
// - The fraction (digits with i >= point) is kept exactly down to 10^-36, in four base-10^9
//   limbs; any nonzero digit below 10^-36 only sets a sticky flag.
// - The 32 fraction bits and the round bit are the integer part of the fraction times 2^33, found
//   by multiplying the limbs by 2^33 from the lowest up. Whatever is left in the limbs below 1, or
//   the sticky flag, means the value lies above the half-way point; a round bit with nothing
//   above it is a tie, which goes to the even raw value.
//
// Why 36 digits are exact: every boundary that decides a bit or the rounding is a multiple of
// 2^-33 = 5^33 / 10^33, a decimal with at most 33 fractional digits. The value V and its truncation
// T to 36 digits (T <= V < T + 10^-36) therefore lie on the same side of each boundary; when T is
// exactly on one, V is on it too if and only if the sticky flag is clear.

#include "mesh/decimal.hpp"

#include <algorithm>
#include <array>

#include <fxr/config.hpp>
#include <fxr/fixed.hpp>
#include <fxr/detail/arithmetic.hpp>

FXR_BEGIN_NAMESPACE
namespace {

constexpr std::uint32_t kLimbBase = 1'000'000'000;  // each limb holds 9 decimal digits
constexpr std::size_t kDigitsPerLimb = 9;
constexpr std::size_t kLimbCount = 4;
constexpr auto kKeptFractionDigits = static_cast<std::int64_t>(kDigitsPerLimb * kLimbCount);  // 36
constexpr std::array<std::uint32_t, kDigitsPerLimb> kDigitWeightInLimb = {
    100'000'000, 10'000'000, 1'000'000, 100'000, 10'000, 1'000, 100, 10, 1};

constexpr int kRoundedBits = kQ32 + 1;                           // the 32 fraction bits and the round bit
constexpr std::uint64_t kIntegerLimit = std::uint64_t{1} << 30;  // |value| must stay below this

// Exponents saturate at +-10^15: far beyond the length of any text, so a saturated exponent still
// moves every digit out of range (positive) or below 10^-36 (negative), exactly as the real one.
constexpr std::int64_t kExponentLimit = 1'000'000'000'000'000;

bool is_digit(char c) { return c >= '0' && c <= '9'; }

std::uint32_t digit_value(char c) { return static_cast<std::uint32_t>(c - '0'); }

// A number ends at a blank, a '/' (OBJ face corners) or the end of the text.
bool ends_number(std::string_view text, std::size_t pos) {
    return pos == text.size() || is_blank_at(text, pos) || text[pos] == '/';
}

// The characters [begin, end) of text (without substr, which may throw).
std::string_view chars_between(std::string_view text, std::size_t begin, std::size_t end) {
    return {text.data() + begin, end - begin};
}

std::size_t skip_digits(std::string_view text, std::size_t pos) {
    while (pos < text.size() && is_digit(text[pos])) ++pos;
    return pos;
}

// The exponent's digits as a number, saturated at kExponentLimit.
std::int64_t saturated_exponent(std::string_view digits) {
    std::int64_t value = 0;
    for (const char c : digits) {
        value = value * 10 + static_cast<std::int64_t>(digit_value(c));
        if (value > kExponentLimit) return kExponentLimit;
    }
    return value;
}

// The pieces of a number whose syntax is valid (ok), or where the syntax broke (length).
struct NumberText {
    bool ok;
    bool negative;
    std::string_view integer_digits;
    std::string_view fraction_digits;
    std::int64_t exponent;
    std::size_t length;
};

NumberText failed_at(std::size_t pos) { return {false, false, {}, {}, 0, pos}; }

// Scans [+-](digits[.[digits]] | .digits)[(e|E)[+-]digits] followed by a terminator.
NumberText scan_number(std::string_view text) {
    NumberText number{};
    std::size_t pos = sign_length(text, 0, number.negative);
    const std::size_t integer_end = skip_digits(text, pos);
    number.integer_digits = chars_between(text, pos, integer_end);
    pos = integer_end;
    if (pos < text.size() && text[pos] == '.') {
        const std::size_t fraction_end = skip_digits(text, pos + 1);
        number.fraction_digits = chars_between(text, pos + 1, fraction_end);
        pos = fraction_end;
    }
    if (number.integer_digits.empty() && number.fraction_digits.empty()) return failed_at(pos);
    if (pos < text.size() && (text[pos] == 'e' || text[pos] == 'E')) {
        ++pos;
        bool negative_exponent = false;
        pos += sign_length(text, pos, negative_exponent);
        const std::size_t exponent_end = skip_digits(text, pos);
        if (exponent_end == pos) return failed_at(pos);
        const std::int64_t magnitude = saturated_exponent(chars_between(text, pos, exponent_end));
        number.exponent = negative_exponent ? -magnitude : magnitude;
        pos = exponent_end;
    }
    if (!ends_number(text, pos)) return failed_at(pos);
    number.ok = true;
    number.length = pos;
    return number;
}

// The digit string D with the position of its decimal point.
class DigitString {
public:
    DigitString(const NumberText& number, std::int64_t shift)
        : integer_digits_(number.integer_digits),
          fraction_digits_(number.fraction_digits),
          point_(size_of(integer_digits_) + number.exponent + shift) {}

    std::int64_t size() const { return size_of(integer_digits_) + size_of(fraction_digits_); }
    std::int64_t point() const { return point_; }

    std::uint32_t digit(std::int64_t i) const {
        const std::int64_t integer_count = size_of(integer_digits_);
        return i < integer_count ? digit_value(integer_digits_[static_cast<std::size_t>(i)])
                                 : digit_value(fraction_digits_[static_cast<std::size_t>(i - integer_count)]);
    }

private:
    static std::int64_t size_of(std::string_view s) { return static_cast<std::int64_t>(s.size()); }

    std::string_view integer_digits_;
    std::string_view fraction_digits_;
    std::int64_t point_;
};

// floor(|value|), or kIntegerLimit when it is 2^30 or more.
std::uint64_t integer_part(const DigitString& digits) {
    const std::int64_t end = digits.point() < digits.size() ? digits.point() : digits.size();
    std::uint64_t value = 0;
    for (std::int64_t i = 0; i < end; ++i) {
        value = value * 10 + digits.digit(i);
        if (value >= kIntegerLimit) return kIntegerLimit;
    }
    // Zeros appended by an exponent that moves the point past the last digit.
    for (std::int64_t zeros = digits.point() - end; value != 0 && zeros > 0; --zeros) {
        value *= 10;
        if (value >= kIntegerLimit) return kIntegerLimit;
    }
    return value;
}

// The fraction truncated to 36 digits: limbs[0] holds digits 1-9 after the point, limbs[3] digits
// 28-36. sticky is set when a nonzero digit follows.
struct Fraction {
    std::array<std::uint32_t, kLimbCount> limbs;
    bool sticky;
};

Fraction fraction_part(const DigitString& digits) {
    Fraction fraction{};
    for (std::int64_t i = digits.point() > 0 ? digits.point() : 0; i < digits.size(); ++i) {
        const std::int64_t position = i - digits.point();  // 0 for the tenths
        const std::uint32_t digit = digits.digit(i);
        if (position < kKeptFractionDigits) {
            const auto kept_position = static_cast<std::size_t>(position);
            const std::size_t limb = kept_position / kDigitsPerLimb;
            const std::size_t place = kept_position % kDigitsPerLimb;
            fraction.limbs[limb] += digit * kDigitWeightInLimb[place];
        } else if (digit != 0) {
            fraction.sticky = true;
            break;
        }
    }
    return fraction;
}

// floor(fraction * 2^33): the 32 fraction bits of the result and the round bit. The limbs are
// left holding what remains of the product below 1. (A limb times 2^33 plus the carry stays below
// 10^9 * 2^33 + 2^33 < 2^64.)
std::uint64_t take_bits(std::array<std::uint32_t, kLimbCount>& limbs) {
    std::uint64_t carry = 0;
    for (std::size_t j = kLimbCount; j-- > 0;) {
        const std::uint64_t product = (std::uint64_t{limbs[j]} << kRoundedBits) + carry;
        limbs[j] = static_cast<std::uint32_t>(product % kLimbBase);
        carry = product / kLimbBase;
    }
    return carry;
}

// round(fraction * 2^32), ties to even; 2^32 when the fraction rounds up to the next integer.
std::uint64_t rounded_fraction_bits(Fraction fraction) {
    const std::uint64_t bits_and_round_bit = take_bits(fraction.limbs);
    const std::uint64_t bits = bits_and_round_bit >> 1;
    const bool round_bit = (bits_and_round_bit & 1) != 0;
    bool above_half = fraction.sticky;
    for (const std::uint32_t limb : fraction.limbs) above_half = above_half || limb != 0;
    const bool round_up = round_bit && (above_half || (bits & 1) != 0);
    return bits + (round_up ? 1 : 0);
}

// The unshifted value's decimal order: D[i] weighs 10^(point - 1 - i) (the point moved by `shift`);
// the point lies within |D| + kExponentLimit of D's ends, so the difference fits.
std::int64_t order_of(const DigitString& digits, std::int64_t shift) {
    std::int64_t leading = 0;  // the first nonzero digit's index in D
    while (leading < digits.size() && digits.digit(leading) == 0) ++leading;
    if (leading == digits.size()) return kZeroOrder;
    return std::clamp<std::int64_t>(digits.point() - shift - 1 - leading, -kMaxOrder, kMaxOrder);
}

}  // namespace

DecimalResult parse_decimal_q32(std::string_view text, std::int64_t decimal_shift) {
    const NumberText number = scan_number(text);
    if (!number.ok) return {Status::bad_number, 0, number.length, kZeroOrder};

    const DigitString digits(number, decimal_shift);
    const std::int64_t order = order_of(digits, decimal_shift);
    const std::uint64_t integer = integer_part(digits);
    if (integer >= kIntegerLimit) return {Status::number_out_of_range, 0, number.length, order};

    const std::uint64_t magnitude = (integer << kQ32) + rounded_fraction_bits(fraction_part(digits));
    if (magnitude > static_cast<std::uint64_t>(kMaxRawQ32)) {
        return {Status::number_out_of_range, 0, number.length, order};
    }
    const auto value = static_cast<std::int64_t>(magnitude);
    return {Status::ok, number.negative ? -value : value, number.length, order};
}

FXR_END_NAMESPACE
