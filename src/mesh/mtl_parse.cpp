#include "mesh/mtl_parse.hpp"

#include <array>

#include "mesh/decimal.hpp"
#include "mesh/text_lines.hpp"

FXR_BEGIN_NAMESPACE
namespace {

// A decimal token (decimal.hpp's syntax, ending at the token's end), Q32.32.
DecimalResult parse_number_token(std::string_view token) {
    DecimalResult number = parse_decimal_q32(token);
    if (number.status == Status::ok && number.length != token.size())
        number = {Status::bad_number, 0, number.length, kZeroOrder};
    return number;
}

bool is_number(std::string_view token) { return parse_number_token(token).status == Status::ok; }

// A coefficient in [0, 1], Q1.15 rounded to nearest, from Q32.32; outside it, clamped and counted.
Q15 coefficient_q15(std::int64_t value_q32, std::uint32_t& clamped) {
    if (value_q32 < 0) return ++clamped, Q15{0};
    if (value_q32 > kOneQ32) return ++clamped, Q15{kOneQ15};
    return Q15{static_cast<std::int32_t>((value_q32 + (std::int64_t{1} << 16)) >> 17)};
}

// `Ka r [g b]` (one number: grey), each in [0, 1].
Status read_color(std::string_view arguments, ChannelK& color, std::uint32_t& clamped) {
    std::array<std::int64_t, 3> values{};
    std::size_t count = 0;
    for (Token t = next_token(arguments); !t.token.empty(); t = next_token(t.rest)) {
        const DecimalResult number = parse_number_token(t.token);
        if (number.status != Status::ok) return number.status;
        if (count == values.size()) return Status::bad_statement;
        values[count++] = number.value_q32;
    }
    if (count != 1 && count != 3) return Status::bad_statement;
    for (std::size_t c = 0; c < kChannels; ++c) color[c] = coefficient_q15(values[count == 1 ? 0 : c], clamped);
    return Status::ok;
}

// `Ns n`: rounded to an integer in 0 .. kMaxShininess.
Status read_shininess(std::string_view arguments, std::int32_t& shininess, std::uint32_t& clamped) {
    const Token t = next_token(arguments);
    if (t.token.empty() || !next_token(t.rest).token.empty()) return Status::bad_statement;
    const DecimalResult number = parse_number_token(t.token);
    if (number.status != Status::ok) return number.status;
    const std::int64_t rounded = (number.value_q32 + (std::int64_t{1} << 31)) >> 32;
    if (rounded < 0 || rounded > kMaxShininess) ++clamped;
    shininess = static_cast<std::int32_t>(rounded < 0 ? 0 : (rounded > kMaxShininess ? kMaxShininess : rounded));
    return Status::ok;
}

// How many arguments a texture map option takes: a fixed count, or (o, s, t) up to three numbers.
struct MapOption {
    std::string_view name;
    int arguments;  // -1: one to three numbers
};
constexpr std::array<MapOption, 13> kMapOptions{{{"-blendu", 1},
                                                 {"-blendv", 1},
                                                 {"-cc", 1},
                                                 {"-clamp", 1},
                                                 {"-bm", 1},
                                                 {"-boost", 1},
                                                 {"-texres", 1},
                                                 {"-imfchan", 1},
                                                 {"-type", 1},
                                                 {"-mm", 2},
                                                 {"-o", -1},
                                                 {"-s", -1},
                                                 {"-t", -1}}};

// `map_Kd [options] FILE`: the options consumed (-clamp on kept, the others noted as ignored), the
// file the rest of the line (it may hold blanks).
Status read_map(std::string_view arguments, MtlMaterial& m, std::uint32_t& ignored) {
    std::string_view rest = skip_blanks(arguments);
    for (Token t = next_token(rest); t.token.size() > 1 && t.token[0] == '-' && !is_number(t.token);
         t = next_token(rest)) {
        int take = 1;
        for (const MapOption& option : kMapOptions) {
            if (option.name == t.token) take = option.arguments;
        }
        rest = t.rest;
        if (t.token == "-clamp") {
            const Token value = next_token(rest);
            m.texture_clamp = value.token == "on";
            rest = value.rest;
            continue;
        }
        ignored |= 1u << static_cast<int>(MtlKeyword::texture_option);
        for (int k = 0; take < 0 ? k < 3 : k < take; ++k) {
            const Token value = next_token(rest);
            if (value.token.empty() || (take < 0 && !is_number(value.token))) break;
            rest = value.rest;
        }
    }
    const std::string_view file = trim_end(skip_blanks(rest));
    if (file.empty()) return Status::bad_statement;
    m.texture = file;
    return Status::ok;
}

struct IgnoredKeyword {
    std::string_view keyword;
    MtlKeyword bit;
};
constexpr std::array<IgnoredKeyword, 30> kIgnored{{
    {"d", MtlKeyword::d},           {"Tr", MtlKeyword::tr},         {"illum", MtlKeyword::illum},
    {"Ni", MtlKeyword::ni},         {"Ke", MtlKeyword::ke},         {"Tf", MtlKeyword::tf},
    {"map_Ka", MtlKeyword::map_ka}, {"map_Ks", MtlKeyword::map_ks}, {"map_Ns", MtlKeyword::map_ns},
    {"map_d", MtlKeyword::map_d},   {"bump", MtlKeyword::bump},     {"map_bump", MtlKeyword::bump},
    {"map_Bump", MtlKeyword::bump}, {"norm", MtlKeyword::bump},     {"map_Kn", MtlKeyword::bump},
    {"disp", MtlKeyword::disp},     {"decal", MtlKeyword::decal},   {"refl", MtlKeyword::refl},
    {"map_refl", MtlKeyword::refl}, {"Pr", MtlKeyword::pbr},        {"Pm", MtlKeyword::pbr},
    {"Ps", MtlKeyword::pbr},        {"Pc", MtlKeyword::pbr},        {"Pcr", MtlKeyword::pbr},
    {"aniso", MtlKeyword::pbr},     {"anisor", MtlKeyword::pbr},    {"map_Pr", MtlKeyword::pbr},
    {"map_Pm", MtlKeyword::pbr},    {"map_Ps", MtlKeyword::pbr},    {"map_Ke", MtlKeyword::ke},
}};

}  // namespace

std::uint32_t count_mtl(std::string_view text) {
    std::uint32_t count = 0;
    LineReader lines(text);
    for (std::string_view line; lines.next(line);) {
        if (split_keyword(line).keyword == "newmtl" && count != kMaxLineCount) ++count;
    }
    return count;
}

MtlResult parse_mtl(std::string_view text, std::uint16_t library, std::span<MtlMaterial> out, MaterialReport& report) {
    std::uint32_t count = 0;
    MtlMaterial* current = nullptr;
    LineReader lines(text);
    const auto fail = [&](Status status) { return MtlResult{status, lines.number(), count}; };
    for (std::string_view line; lines.next(line);) {
        const KeywordLine l = split_keyword(line);
        if (l.keyword.empty()) continue;
        if (l.keyword == "newmtl") {
            const std::string_view name = trim_end(skip_blanks(l.arguments));
            if (name.empty()) return fail(Status::bad_statement);
            if (count == out.size()) return fail(Status::too_many_materials);
            current = &out[count++];
            *current = MtlMaterial{};
            current->name = name;
            current->line = lines.number();
            current->library = library;
            continue;
        }
        const bool ka = l.keyword == "Ka", kd = l.keyword == "Kd", ks = l.keyword == "Ks", ns = l.keyword == "Ns";
        const bool map = l.keyword == "map_Kd";
        bool ignored = false;
        for (const IgnoredKeyword& k : kIgnored) {
            if (k.keyword == l.keyword) {
                report.ignored |= 1u << static_cast<int>(k.bit);
                ignored = true;
            }
        }
        if (!(ka || kd || ks || ns || map || ignored)) {
            if (report.unknown_lines++ == 0)
                report.first_unknown_line = lines.number(), report.first_unknown_library = library;
            continue;
        }
        if (current == nullptr) return fail(Status::bad_statement);
        if (ignored) {
            ++report.ignored_lines;
            continue;
        }
        Material& m = current->material;
        Status status = Status::ok;
        if (ka) status = read_color(l.arguments, m.ambient_k, current->clamped);
        if (kd) status = read_color(l.arguments, m.diffuse_k, current->clamped);
        if (ks) status = read_color(l.arguments, m.specular_k, current->clamped);
        if (ns) status = read_shininess(l.arguments, m.shininess, current->clamped);
        if (ks || ns) m.own_specular = true;
        if (map) {
            status = read_map(l.arguments, *current, report.ignored);
            current->texture_line = lines.number();
        }
        if (status != Status::ok) return fail(status);
    }
    return {Status::ok, 0, count};
}

FXR_END_NAMESPACE
