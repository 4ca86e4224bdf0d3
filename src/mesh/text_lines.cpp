#include "mesh/text_lines.hpp"

#include <cstring>

#include "mesh/decimal.hpp"

FXR_BEGIN_NAMESPACE
namespace {

constexpr std::string_view kUtf8ByteOrderMark = "\xEF\xBB\xBF";

}  // namespace

std::string_view skip_blanks(std::string_view s) {
    std::size_t pos = 0;
    while (pos < s.size() && is_blank_at(s, pos)) ++pos;
    s.remove_prefix(pos);
    return s;
}

std::string_view trim_end(std::string_view s) {
    std::size_t end = s.size();
    while (end > 0 && is_blank_at(s, end - 1)) --end;
    s.remove_suffix(s.size() - end);  // not substr: it may throw, and the core has no exceptions
    return s;
}

Token next_token(std::string_view s) {
    s = skip_blanks(s);
    std::size_t end = 0;
    while (end < s.size() && !is_blank_at(s, end)) ++end;
    std::string_view rest = s;
    rest.remove_prefix(end);
    return {std::string_view(s.data(), end), rest};
}

std::size_t count_tokens(std::string_view s) {
    std::size_t count = 0;
    for (Token t = next_token(s); !t.token.empty(); t = next_token(t.rest)) ++count;
    return count;
}

// Every mark at the start: a file converted twice carries two, and the second must not become
// part of line 1's first token.
LineReader::LineReader(std::string_view text) : text_(text) {
    std::string_view rest = text_;  // not substr: it may throw, and the core has no exceptions
    while (rest.starts_with(kUtf8ByteOrderMark)) {
        rest.remove_prefix(kUtf8ByteOrderMark.size());
        pos_ += kUtf8ByteOrderMark.size();
    }
}

bool LineReader::next(std::string_view& line) {
    if (pos_ >= text_.size()) return false;
    const std::size_t start = pos_;
    first_ = count_line();
    std::size_t end = end_of_line(start);
    // Continued while a backslash ends the line and another line follows.
    while (end > start && text_[end - 1] == '\\' && after_line_end(end) < text_.size()) {
        count_line();
        end = end_of_line(after_line_end(end));
    }
    line = std::string_view(text_.data() + start, end - start);
    pos_ = after_line_end(end);
    return true;
}

// The first CR or LF at or after `pos`, or the text's end. Two memchr scans: the next LF is kept
// between calls (a CR-only file's lines would otherwise each scan to the end of the text), then a
// CR is looked for before it, so each byte is read about twice whatever the line ends.
std::size_t LineReader::end_of_line(std::size_t pos) {
    if (next_lf_ < pos || next_lf_ == kNotFound) {
        const void* lf = std::memchr(text_.data() + pos, '\n', text_.size() - pos);
        next_lf_ = lf == nullptr ? text_.size() : static_cast<std::size_t>(static_cast<const char*>(lf) - text_.data());
    }
    const void* cr = std::memchr(text_.data() + pos, '\r', next_lf_ - pos);
    return cr == nullptr ? next_lf_ : static_cast<std::size_t>(static_cast<const char*>(cr) - text_.data());
}

// Past the line end at `end` (LF, CR or CRLF; none at the end of the text).
std::size_t LineReader::after_line_end(std::size_t end) const {
    if (end == text_.size()) return end;
    const bool crlf = text_[end] == '\r' && end + 1 < text_.size() && text_[end + 1] == '\n';
    return end + (crlf ? 2 : 1);
}

std::uint32_t LineReader::count_line() {
    if (number_ != kMaxLineCount) ++number_;
    return number_;
}

KeywordLine split_keyword(std::string_view line) {
    const std::size_t comment = line.find('#');
    if (comment != std::string_view::npos) line.remove_suffix(line.size() - comment);
    const Token keyword = next_token(line);
    return {keyword.token, keyword.rest};
}

FXR_END_NAMESPACE
