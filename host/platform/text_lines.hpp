// The lines of a settings file (a scene, a panel config) under the rules the OBJ reader follows
// (the core's mesh/text_lines.hpp): LF, CRLF or a lone CR ends a line, byte-order marks before the
// first line are skipped, a backslash right before a line end continues the line; blanks are
// space, tab, VT, FF and a continuation's backslash and line end; '#' starts a comment.
#pragma once

#include <cstdint>
#include <string_view>
#include <vector>

namespace fxr::host {

struct TextLine {
    std::string_view text;  // a view into the text given, without its line end
    std::uint32_t number;   // 1-based: the number of its first physical line
};

// Every logical line of `text`, blank ones included.
std::vector<TextLine> text_lines(std::string_view text);

// The line without its comment (from '#') and without blanks at either end.
std::string_view trimmed(std::string_view line);

// The blank-separated words of a line, without its comment.
std::vector<std::string_view> words_of(std::string_view line);

}  // namespace fxr::host
