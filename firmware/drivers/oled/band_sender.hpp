// A finished band of a Gray4Target to the SSD0323: its rows as they are (the band is the display's
// own format), whole or only the bytes that may have changed (InkRows). Rows next to each other
// with the same span share one window (6 command bytes); rows with nothing to send are skipped.
#pragma once

#include <cstddef>
#include <cstdint>

#include <fxr/target.hpp>

#include "ink_rows.hpp"
#include "ssd0323.hpp"

namespace fxr::oled {

// Sends the rows of `band` (frame width 128 or less, even; its frame rows within the panel's 64).
// With `ink`, only each row's span of possible change; without, every row whole.
template <panel::BusTransport Transport>
PanelStatus send_band(Ssd0323<Transport>& display, InkRows* ink, const Gray4Target& band) {
    const std::size_t row_bytes = static_cast<std::size_t>(band.width) / 2;
    const int first = band.band.begin, end = band.band.end < band.height ? band.band.end : band.height;
    if (band.width % 2 != 0 || row_bytes > static_cast<std::size_t>(kSsd0323RowBytes) || first < 0 ||
        end > kSsd0323Height) {
        return PanelStatus::window_outside_frame;
    }
    const std::uint8_t background_pair = static_cast<std::uint8_t>((band.background & 0x0Fu) * 0x11u);
    const auto row_of = [&](int y) {
        return band.bytes.subspan(static_cast<std::size_t>(y - first) * row_bytes, row_bytes);
    };
    const auto span_of = [&](int y) {
        return ink != nullptr ? ink->update(static_cast<std::size_t>(y), row_of(y), background_pair)
                              : ByteSpan{0, static_cast<std::uint16_t>(row_bytes)};
    };
    int y = first;
    ByteSpan span = y < end ? span_of(y) : ByteSpan{};
    while (y < end) {
        // Rows y .. run_end - 1 share `span`; `next` is the span of row run_end.
        int run_end = y + 1;
        ByteSpan next{};
        while (run_end < end && (next = span_of(run_end)) == span) ++run_end;
        if (!span.empty()) {
            PanelStatus status = display.set_window({2 * span.begin, 2 * span.end, y, run_end});
            for (int r = y; r < run_end && status == PanelStatus::ok; ++r) {
                status = display.write_pixels(
                    row_of(r).subspan(span.begin, static_cast<std::size_t>(span.end - span.begin)));
            }
            if (status != PanelStatus::ok) {
                if (ink != nullptr) ink->forget();
                return status;
            }
        }
        y = run_end;
        span = next;
    }
    return PanelStatus::ok;
}

}  // namespace fxr::oled
