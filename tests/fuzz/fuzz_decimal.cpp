// libFuzzer target: the core's decimal reader (src/mesh/decimal.hpp) and the command line's value
// parsers (host/platform/options.hpp) on arbitrary text. Checks: results in their stated ranges;
// the reader's length within the text and its number alone reading the same; a value printed with
// the exact printers (q32_decimal, q16_decimal), and a coefficient with q15_decimal, reading back to
// itself; parse_q16 the Q32.32 value rounded to Q16.16; parse_vec3 the fields' parse_q16; sizes,
// counts and colours printed reading back.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

#include <fxr/fixed.hpp>

#include "mesh/decimal.hpp"
#include "options.hpp"

namespace {

void check_reader(std::string_view text) {
    const fxr::DecimalResult d = fxr::parse_decimal_q32(text);
    if (d.length > text.size()) std::abort();
    if (d.status != fxr::Status::ok) {
        if (d.value_q32 != 0) std::abort();
        if (d.status != fxr::Status::bad_number && d.status != fxr::Status::number_out_of_range) std::abort();
        return;
    }
    if (d.value_q32 < -fxr::kMaxRawQ32 || d.value_q32 > fxr::kMaxRawQ32 || d.length == 0) std::abort();
    const fxr::DecimalResult alone = fxr::parse_decimal_q32(text.substr(0, d.length));
    if (alone.status != fxr::Status::ok || alone.value_q32 != d.value_q32 || alone.length != d.length) std::abort();
    const std::string printed = fxr::host::q32_decimal(d.value_q32);
    const fxr::DecimalResult back = fxr::parse_decimal_q32(printed);
    if (back.status != fxr::Status::ok || back.value_q32 != d.value_q32 || back.length != printed.size()) std::abort();
}

void check_q16(std::string_view text) {
    const auto v = fxr::host::parse_q16(text);
    if (!v) return;
    // parse_q16 takes the whole text as one number: the reader's value, rounded once to Q16.16.
    const fxr::DecimalResult d = fxr::parse_decimal_q32(text);
    if (d.status != fxr::Status::ok || d.length != text.size()) std::abort();
    const std::int64_t error = (std::int64_t{*v} << 16) - d.value_q32;
    if (error < -(std::int64_t{1} << 15) || error > (std::int64_t{1} << 15)) std::abort();
    if (fxr::host::parse_q16(fxr::host::q16_decimal(*v)) != v) std::abort();
}

void check_others(std::string_view text) {
    if (const auto q = fxr::host::parse_q15(text)) {
        if (q->raw < 0 || q->raw > fxr::kOneQ15 || fxr::host::parse_q15(fxr::host::q15_decimal(*q)) != q) std::abort();
    }
    if (const auto v = fxr::host::parse_vec3(text)) {
        const std::size_t a = text.find(','), b = text.find(',', a + 1);
        if (fxr::host::parse_q16(text.substr(0, a)) != v->x ||
            fxr::host::parse_q16(text.substr(a + 1, b - a - 1)) != v->y ||
            fxr::host::parse_q16(text.substr(b + 1)) != v->z) {
            std::abort();
        }
    }
    if (const auto n = fxr::host::parse_count(text); n && (*n < 0 || fxr::host::parse_count(std::to_string(*n)) != n)) {
        std::abort();
    }
    if (const auto s = fxr::host::parse_size(text)) {
        if (fxr::host::parse_size(std::to_string(s->first) + "x" + std::to_string(s->second)) != s) std::abort();
    }
    if (const auto c = fxr::host::parse_color(text)) {
        char hex[8];
        std::snprintf(hex, sizeof hex, "%02x%02x%02x", c->r, c->g, c->b);
        if (fxr::host::parse_color(hex) != c) std::abort();
    }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    check_reader(text);
    check_q16(text);
    check_others(text);
    return 0;
}
