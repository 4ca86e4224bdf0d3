#include "text_lines.hpp"

#include "mesh/text_lines.hpp"

namespace fxr::host {

std::vector<TextLine> text_lines(std::string_view text) {
    std::vector<TextLine> lines;
    LineReader reader(text);
    std::string_view line;
    while (reader.next(line)) lines.push_back({line, reader.number()});
    return lines;
}

std::string_view trimmed(std::string_view line) { return trim_end(skip_blanks(line.substr(0, line.find('#')))); }

std::vector<std::string_view> words_of(std::string_view line) {
    std::vector<std::string_view> words;
    for (Token t = next_token(line.substr(0, line.find('#'))); !t.token.empty(); t = next_token(t.rest))
        words.push_back(t.token);
    return words;
}

}  // namespace fxr::host
