// The line and token rules OBJ, MTL, scene and panel config text share: LF, CRLF or a lone CR
// ends a line, UTF-8 byte-order marks before the first line are skipped (one or more), a backslash right before a line end continues
// the line on the next (the logical line reports the number of its first line), tokens are
// separated by blanks (space, tab, VT, FF; decimal.hpp's is_blank_at) and '#' starts a comment that
// runs to the end of the logical line.
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <string_view>

#include <fxr/config.hpp>

FXR_BEGIN_NAMESPACE

inline constexpr std::uint32_t kMaxLineCount = std::numeric_limits<std::uint32_t>::max();

std::string_view skip_blanks(std::string_view s);
// The text without blanks at its end.
std::string_view trim_end(std::string_view s);

struct Token {
    std::string_view token;  // empty when only blanks are left
    std::string_view rest;
};
Token next_token(std::string_view s);
std::size_t count_tokens(std::string_view s);

// Reads the text one logical line at a time (continued lines joined); number() is the 1-based
// number of the first line of the last one read.
class LineReader {
public:
    explicit LineReader(std::string_view text);
    bool next(std::string_view& line);
    std::uint32_t number() const { return first_; }

private:
    std::size_t end_of_line(std::size_t pos);
    std::size_t after_line_end(std::size_t end) const;
    std::uint32_t count_line();

    std::string_view text_;
    std::size_t pos_ = 0;
    std::uint32_t number_ = 0;  // the last physical line read
    std::uint32_t first_ = 0;
    static constexpr std::size_t kNotFound = std::numeric_limits<std::size_t>::max();
    std::size_t next_lf_ = kNotFound;  // the first LF at or after the last line's start, or the end
};

// A line split into its keyword (the first token) and what follows it, the comment removed.
struct KeywordLine {
    std::string_view keyword;
    std::string_view arguments;
};
KeywordLine split_keyword(std::string_view line);

FXR_END_NAMESPACE
