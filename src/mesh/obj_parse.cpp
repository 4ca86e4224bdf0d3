// The OBJ reader. The text is read line by line: LF, CRLF or a lone CR (old Mac files) ends a
// line, and a UTF-8 byte-order mark before the first line is skipped. A backslash right before a
// line end continues the line on the next (the OBJ format's rule); the logical line is read as one,
// the backslash and the line end inside it being blanks, and reports the number of its first line.
// A line's keyword is its first token, tokens being separated by blanks (space, tab, VT, FF); a
// '#' starts a comment that runs to the end of the logical line. Only `v` and `f` lines are read:
//
//   v x y z [more numbers]       decimal numbers (decimal.hpp); numbers after z are ignored
//   f c1 c2 c3 [c4 ...]          corners i, i/t, i/t/n or i//n, with i, t, n [+-]digits
//
// count_obj and parse_obj share the line and keyword rules, so on a valid text the counts are
// exactly what parse_obj stores.

#include <fxr/config.hpp>
#include "mesh/obj_parse.hpp"

#include <array>
#include <cstddef>
#include <limits>

#include "mesh/decimal.hpp"
#include "mesh/polygon.hpp"

FXR_BEGIN_NAMESPACE
namespace {

constexpr std::uint32_t kMaxCount = std::numeric_limits<std::uint32_t>::max();

bool is_line_end(char c) { return c == '\n' || c == '\r'; }

bool is_digit(char c) { return c >= '0' && c <= '9'; }

std::string_view skip_blanks(std::string_view s) {
    std::size_t pos = 0;
    while (pos < s.size() && is_blank_at(s, pos)) ++pos;
    s.remove_prefix(pos);
    return s;
}

struct Token {
    std::string_view token;  // empty when only blanks are left
    std::string_view rest;
};

Token next_token(std::string_view s) {
    s = skip_blanks(s);
    std::size_t end = 0;
    while (end < s.size() && !is_blank_at(s, end)) ++end;
    std::string_view rest = s;
    rest.remove_prefix(end);
    return {std::string_view(s.data(), end), rest};
}

constexpr std::string_view kUtf8ByteOrderMark = "\xEF\xBB\xBF";

// Reads the text one logical line at a time (continued lines joined); number() is the 1-based
// number of the first line of the last one read.
class LineReader {
public:
    explicit LineReader(std::string_view text) : text_(text) {
        if (text_.starts_with(kUtf8ByteOrderMark)) pos_ = kUtf8ByteOrderMark.size();
    }

    bool next(std::string_view& line) {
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

    std::uint32_t number() const { return first_; }

private:
    std::size_t end_of_line(std::size_t pos) const {
        while (pos < text_.size() && !is_line_end(text_[pos])) ++pos;
        return pos;
    }

    // Past the line end at `end` (LF, CR or CRLF; none at the end of the text).
    std::size_t after_line_end(std::size_t end) const {
        if (end == text_.size()) return end;
        const bool crlf = text_[end] == '\r' && end + 1 < text_.size() && text_[end + 1] == '\n';
        return end + (crlf ? 2 : 1);
    }

    std::uint32_t count_line() {
        if (number_ != kMaxCount) ++number_;
        return number_;
    }

    std::string_view text_;
    std::size_t pos_ = 0;
    std::uint32_t number_ = 0;  // the last physical line read
    std::uint32_t first_ = 0;
};

enum class LineKind { vertex, face, other };

struct ObjLine {
    LineKind kind;
    std::string_view arguments;  // what follows the keyword, without the comment
};

ObjLine classify(std::string_view line) {
    const std::size_t comment = line.find('#');
    if (comment != std::string_view::npos) line.remove_suffix(line.size() - comment);
    const Token keyword = next_token(line);
    if (keyword.token == "v") return {LineKind::vertex, keyword.rest};
    if (keyword.token == "f") return {LineKind::face, keyword.rest};
    return {LineKind::other, {}};
}

std::uint32_t saturating_add(std::uint32_t a, std::size_t b) {
    return b > kMaxCount - a ? kMaxCount : static_cast<std::uint32_t>(a + b);
}

std::size_t count_tokens(std::string_view s) {
    std::size_t count = 0;
    for (Token t = next_token(s); !t.token.empty(); t = next_token(t.rest)) ++count;
    return count;
}

// A signed integer at the start of a corner: [+-]digits. The magnitude saturates at
// kIndexSaturation, above any vertex count, so that an overflowing index is out of range.
constexpr std::uint64_t kIndexSaturation = std::uint64_t{1} << 32;

struct SignedInteger {
    bool ok;
    bool negative;
    std::uint64_t magnitude;
    std::size_t length;
};

SignedInteger scan_integer(std::string_view s) {
    SignedInteger n{};
    std::size_t pos = 0;
    if (pos < s.size() && (s[pos] == '+' || s[pos] == '-')) {
        n.negative = s[pos] == '-';
        ++pos;
    }
    const std::size_t digits_start = pos;
    for (; pos < s.size() && is_digit(s[pos]); ++pos) {
        n.magnitude = n.magnitude * 10 + static_cast<std::uint64_t>(s[pos] - '0');
        if (n.magnitude > kIndexSaturation) n.magnitude = kIndexSaturation;
    }
    n.ok = pos > digits_start;
    n.length = pos;
    return n;
}

// Consumes a [+-]digits prefix of s; leaves s unchanged and returns false when there is none.
bool consume_integer(std::string_view& s) {
    const SignedInteger n = scan_integer(s);
    if (n.ok) s.remove_prefix(n.length);
    return n.ok;
}

// What follows the vertex index of a corner: "", "/t", "/t/n" or "//n".
bool valid_corner_references(std::string_view rest) {
    if (rest.empty()) return true;
    if (rest[0] != '/') return false;
    rest.remove_prefix(1);
    const bool has_texture = consume_integer(rest);
    if (rest.empty()) return has_texture;
    if (rest[0] != '/') return false;
    rest.remove_prefix(1);
    return consume_integer(rest) && rest.empty();
}

struct Corner {
    Status status;
    std::uint32_t vertex;  // 0-based
};

// One corner token; i is 1-based, or counts back from the last vertex read when negative.
Corner parse_corner(std::string_view token, std::uint32_t vertex_count) {
    const SignedInteger index = scan_integer(token);
    token.remove_prefix(index.length);
    if (!index.ok || !valid_corner_references(token)) return {Status::bad_corner, 0};
    if (index.magnitude == 0 || index.magnitude > vertex_count) return {Status::bad_index, 0};
    const auto magnitude = static_cast<std::uint32_t>(index.magnitude);
    return {Status::ok, index.negative ? vertex_count - magnitude : magnitude - 1};
}

class ObjReader {
public:
    explicit ObjReader(ObjStorage storage)
        : storage_(storage),
          vertex_capacity_(capped(storage.vertices.size())),
          triangle_capacity_(capped(storage.triangles.size())) {}

    std::uint32_t vertex_count() const { return vertex_count_; }
    std::uint32_t triangle_count() const { return triangle_count_; }

    // `v x y z ...`: at least three numbers, all of them valid.
    Status read_vertex(std::string_view arguments) {
        std::array<std::int64_t, 3> xyz{};
        std::size_t count = 0;
        for (arguments = skip_blanks(arguments); !arguments.empty();
             arguments = skip_blanks(arguments)) {
            const DecimalResult number = parse_decimal_q32(arguments);
            if (number.status != Status::ok) return number.status;
            if (count < xyz.size()) xyz[count] = number.value_q32;
            ++count;
            arguments.remove_prefix(number.length);
        }
        if (count < xyz.size()) return Status::missing_coordinate;
        if (vertex_count_ == vertex_capacity_) return Status::too_many_vertices;
        storage_.vertices[vertex_count_++] = {xyz[0], xyz[1], xyz[2]};
        return Status::ok;
    }

    // `f c1 c2 c3 ...`, stored fan-split into (c1, ck, ck+1) as the corners are read; a polygon of
    // four or more corners is then split again by its shape (polygon.hpp). A bad corner is reported
    // before a full storage, wherever on the line each occurs.
    Status read_face(std::string_view arguments) {
        std::array<std::uint32_t, kMaxClippedCorners> corner_list{};
        const std::uint32_t first_triangle = triangle_count_;
        std::uint32_t previous = 0;
        std::size_t corners = 0;
        bool storage_full = false;
        for (Token t = next_token(arguments); !t.token.empty(); t = next_token(t.rest)) {
            const Corner corner = parse_corner(t.token, vertex_count_);
            if (corner.status != Status::ok) return corner.status;
            if (corners < corner_list.size()) corner_list[corners] = corner.vertex;
            if (corners >= 2 && !store_triangle({corner_list[0], previous, corner.vertex})) storage_full = true;
            previous = corner.vertex;
            ++corners;
        }
        if (corners < 3) return Status::too_few_corners;
        if (storage_full) return Status::too_many_faces;
        if (corners > 3) split_polygon(std::span(corner_list).first(corners <= corner_list.size() ? corners : 0), first_triangle);
        return Status::ok;
    }

    const PolygonReport& polygons() const { return polygons_; }

private:
    static std::uint32_t capped(std::size_t size) {
        return size > kMaxCount ? kMaxCount : static_cast<std::uint32_t>(size);
    }

    // Replaces a polygon's fan by its shape's split; `corners` is empty past kMaxClippedCorners.
    void split_polygon(std::span<const std::uint32_t> corners, std::uint32_t first_triangle) {
        ++polygons_.polygons;
        if (corners.empty()) {
            ++polygons_.unchecked;
            return;
        }
        const std::span<Triangle> fan = storage_.triangles.subspan(first_triangle, corners.size() - 2);
        switch (triangulate_polygon(corners, storage_.vertices.first(vertex_count_), fan)) {
        case PolygonShape::convex: break;
        case PolygonShape::concave: ++polygons_.concave; break;
        case PolygonShape::non_simple: ++polygons_.non_simple; break;
        case PolygonShape::flat: ++polygons_.flat; break;
        }
    }

    bool store_triangle(const Triangle& triangle) {
        if (triangle_count_ == triangle_capacity_) return false;
        storage_.triangles[triangle_count_++] = triangle;
        return true;
    }

    ObjStorage storage_;
    std::uint32_t vertex_capacity_;
    std::uint32_t triangle_capacity_;
    std::uint32_t vertex_count_ = 0;
    std::uint32_t triangle_count_ = 0;
    PolygonReport polygons_{};
};

} // namespace

ObjCounts count_obj(std::string_view text) {
    ObjCounts counts{0, 0};
    LineReader lines(text);
    for (std::string_view line; lines.next(line);) {
        const ObjLine obj_line = classify(line);
        if (obj_line.kind == LineKind::vertex) counts.vertices = saturating_add(counts.vertices, 1);
        if (obj_line.kind == LineKind::face) {
            const std::size_t corners = count_tokens(obj_line.arguments);
            if (corners >= 3) counts.triangles = saturating_add(counts.triangles, corners - 2);
        }
    }
    return counts;
}

ObjResult parse_obj(std::string_view text, ObjStorage storage) {
    ObjReader reader(storage);
    LineReader lines(text);
    for (std::string_view line; lines.next(line);) {
        const ObjLine obj_line = classify(line);
        Status status = Status::ok;
        if (obj_line.kind == LineKind::vertex) status = reader.read_vertex(obj_line.arguments);
        if (obj_line.kind == LineKind::face) status = reader.read_face(obj_line.arguments);
        if (status != Status::ok) {
            return {status, lines.number(), reader.vertex_count(), reader.triangle_count(), reader.polygons()};
        }
    }
    Status status = Status::ok;
    if (reader.vertex_count() == 0) {
        status = Status::no_vertices;
    } else if (reader.triangle_count() == 0) {
        status = Status::no_faces;
    }
    return {status, 0, reader.vertex_count(), reader.triangle_count(), reader.polygons()};
}

FXR_END_NAMESPACE
