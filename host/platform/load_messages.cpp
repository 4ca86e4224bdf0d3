#include "load_messages.hpp"

#include <vector>

#include "mesh/text_lines.hpp"

namespace fxr::host {
namespace {

// The keyword of the statement at `line`, and its arguments (the comment removed).
KeywordLine statement_at(std::string_view text, std::uint32_t line) { return split_keyword(text_line(text, line)); }

// Whether a newmtl statement comes before line `line`.
bool newmtl_before(std::string_view text, std::uint32_t line) {
    LineReader lines(text);
    for (std::string_view l; lines.next(l) && lines.number() < line;) {
        if (split_keyword(l).keyword == "newmtl") return true;
    }
    return false;
}

// The material names a library's newmtl lines define, "a, b, c" (the first few).
std::string defined_names(std::string_view text) {
    constexpr std::size_t kListed = 6;
    std::string names;
    std::size_t count = 0;
    LineReader lines(text);
    for (std::string_view l; lines.next(l);) {
        const KeywordLine k = split_keyword(l);
        if (k.keyword != "newmtl") continue;
        if (count++ == kListed) {
            names += ", ...";
            break;
        }
        names += (names.empty() ? "" : ", ") + quoted_line(trim_end(skip_blanks(k.arguments)));
    }
    return names;
}

std::string usemtl_problem(std::string_view name, std::span<const std::string_view> library_names,
                           std::span<const std::string_view> library_texts) {
    if (name.empty()) return "usemtl without a material name";
    std::string t = "usemtl " + quoted_line(name) + ": no material library defines it";
    std::string defined;
    for (std::size_t k = 0; k < library_names.size() && k < library_texts.size(); ++k) {
        const std::string names = defined_names(library_texts[k]);
        defined += (defined.empty() ? "" : "; ") + quoted_line(library_names[k]) +
                   (names.empty() ? " defines none" : " defines " + names);
    }
    return defined.empty() ? t : t + " (" + defined + ")";
}

}  // namespace

std::string_view text_line(std::string_view text, std::uint32_t number) {
    LineReader lines(text);
    for (std::string_view l; lines.next(l);) {
        if (lines.number() == number) return l;
        if (lines.number() > number) break;
    }
    return {};
}

std::string quoted_line(std::string_view line) {
    constexpr std::size_t kShown = 60;
    const std::string_view trimmed = trim_end(skip_blanks(line));
    std::string t = "'";
    for (std::size_t i = 0; i < trimmed.size() && i < kShown; ++i) {
        const auto c = static_cast<unsigned char>(trimmed[i]);
        t += c < 0x20 || c == 0x7F ? '?' : trimmed[i];
    }
    return t + (trimmed.size() > kShown ? "...'" : "'");
}

std::string obj_problem(Status status, std::string_view obj_text, std::uint32_t line,
                        std::span<const std::string_view> library_names,
                        std::span<const std::string_view> library_texts) {
    const KeywordLine k = statement_at(obj_text, line);
    const std::string statement = ": " + quoted_line(text_line(obj_text, line));
    if (k.keyword == "vt" && status == Status::number_out_of_range) {
        return "texture coordinate out of range (u and v within +-32767)" + statement;
    }
    if (k.keyword == "vt" && status == Status::missing_coordinate) {
        return "texture coordinate (vt) without one to three numbers (u [v [w]])" + statement;
    }
    if (k.keyword == "vn" && status == Status::missing_coordinate)
        return "normal (vn) without three numbers (x y z)" + statement;
    if (k.keyword == "s" && status == Status::bad_number)
        return "smoothing group (s) neither a number nor off" + statement;
    if (k.keyword == "usemtl" && status == Status::unknown_material) {
        return usemtl_problem(trim_end(skip_blanks(k.arguments)), library_names, library_texts);
    }
    return status_text(status);
}

std::string mtl_problem(Status status, std::string_view mtl_text, std::uint32_t line) {
    if (status != Status::bad_statement) return status_text(status);
    const KeywordLine k = statement_at(mtl_text, line);
    const std::string keyword(k.keyword), statement = ": " + quoted_line(text_line(mtl_text, line));
    if (k.keyword == "newmtl") return "newmtl without a material name";
    if (!newmtl_before(mtl_text, line))
        return keyword + " before any newmtl (a statement belongs to the material it follows)";
    if (k.keyword == "Ka" || k.keyword == "Kd" || k.keyword == "Ks")
        return keyword + " takes one number (grey) or three (r g b)" + statement;
    if (k.keyword == "Ns") return "Ns takes one number" + statement;
    if (k.keyword == "map_Kd") return "map_Kd without a file" + statement;
    return status_text(status) + statement;
}

}  // namespace fxr::host
