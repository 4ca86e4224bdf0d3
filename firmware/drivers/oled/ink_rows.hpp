// Changed spans without the previous frame: per row, the bytes that may differ from what the
// display shows are those holding ink (a pixel other than the background) now or in the frame
// before. Outside both, the byte is background in both frames, so it is left as the display has
// it. Storage: one span per row (4 bytes), not a copy of the frame; what it sends is a superset of
// the bytes that changed (the ink's hull), exact in every pixel the display then shows.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

namespace fxr::oled {

// Byte columns [begin, end) of a row; begin == end: none.
struct ByteSpan {
    std::uint16_t begin = 0, end = 0;
    constexpr bool empty() const { return begin >= end; }
    friend constexpr bool operator==(const ByteSpan&, const ByteSpan&) = default;
};

// From the first to the last byte of `row` other than `background_pair`.
constexpr ByteSpan ink_span(std::span<const std::uint8_t> row, std::uint8_t background_pair) {
    std::size_t begin = 0, end = row.size();
    while (begin < end && row[begin] == background_pair) ++begin;
    while (end > begin && row[end - 1] == background_pair) --end;
    return {static_cast<std::uint16_t>(begin), static_cast<std::uint16_t>(end)};
}

// The smallest span holding both.
constexpr ByteSpan hull(ByteSpan a, ByteSpan b) {
    if (a.empty()) return b;
    if (b.empty()) return a;
    return {a.begin < b.begin ? a.begin : b.begin, a.end > b.end ? a.end : b.end};
}

class InkRows {
public:
    // `shown` holds one span per display row (the caller's storage), rows of `row_bytes` bytes
    // (at most 65535). Until the first frame, the display's content is unknown: every row whole.
    constexpr InkRows(std::span<ByteSpan> shown, std::uint16_t row_bytes) : shown_(shown), row_bytes_(row_bytes) {
        forget();
    }

    // The display no longer holds the frame before (cleared by someone else, reset, a failed
    // write): the next frame sends every row whole.
    constexpr void forget() {
        for (ByteSpan& s : shown_) s = {0, row_bytes_};
    }

    // The bytes of display row `y` (< the rows given) to send for `row`, its new content, and
    // notes the row's new ink.
    constexpr ByteSpan update(std::size_t y, std::span<const std::uint8_t> row, std::uint8_t background_pair) {
        const ByteSpan now = ink_span(row, background_pair);
        const ByteSpan send = hull(shown_[y], now);
        shown_[y] = now;
        return send;
    }

private:
    std::span<ByteSpan> shown_;
    std::uint16_t row_bytes_;
};

}  // namespace fxr::oled
