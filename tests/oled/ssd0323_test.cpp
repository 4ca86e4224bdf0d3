// The SSD0323 driver (firmware/drivers/oled/) on a recording transport: the bytes and D/C levels it sends,
// its errors, and the band sender's changed spans played into a model of the controller's memory
// (the window commands and the pixel stream as the data sheet defines them): after any sequence of
// frames the memory holds the last frame exactly, with fewer bytes than whole frames.
#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include <fxr/target.hpp>

#include "band_sender.hpp"
#include "ink_rows.hpp"
#include "ssd0323.hpp"

namespace fxr::oled {
namespace {

// Every byte with the D/C level it went with; and, fed the stream, the controller's memory.
struct RecordingTransport {
    struct Sent {
        bool data;
        std::uint8_t byte;
    };
    std::vector<Sent> sent;
    bool dc = false;
    int dc_changes = 0;
    int fail_after = -1;      // >= 0: write() fails once this many bytes have gone
    bool line_fails = false;  // set_line() returns false
    std::uint32_t waited_us = 0;

    bool write(std::span<const std::uint8_t> bytes) {
        for (const std::uint8_t b : bytes) {
            if (fail_after >= 0 && static_cast<int>(sent.size()) >= fail_after) return false;
            sent.push_back({dc, b});
        }
        return true;
    }
    bool set_line(panel::Line line, bool high) {
        EXPECT_EQ(line, panel::Line::dc);  // the SSD0323 driver sets no other line
        if (line_fails) return false;
        dc = high;
        ++dc_changes;
        return true;
    }
    void delay_us(std::uint32_t us) { waited_us += us; }
};
static_assert(panel::BusTransport<RecordingTransport>);

// The controller's 64 x 64 bytes as the stream leaves them: 0x15 / 0x75 set the window, data fill
// it row by row. Other commands are checked to be the start-up's.
struct ControllerModel {
    std::uint8_t memory[64][64] = {};
    int col = 0, col_start = 0, col_end = 63, row = 0, row_start = 0, row_end = 63;

    void play(const std::vector<RecordingTransport::Sent>& stream, std::size_t from = 0) {
        for (std::size_t i = from; i < stream.size(); ++i) {
            if (stream[i].data) {
                memory[row][col] = stream[i].byte;
                if (++col > col_end) {
                    col = col_start;
                    if (++row > row_end) row = row_start;
                }
                continue;
            }
            const std::uint8_t op = stream[i].byte;
            if (op == 0x15 || op == 0x75) {
                ASSERT_LT(i + 2, stream.size());
                ASSERT_FALSE(stream[i + 1].data || stream[i + 2].data);
                (op == 0x15 ? col : row) = (op == 0x15 ? col_start : row_start) = stream[i + 1].byte;
                (op == 0x15 ? col_end : row_end) = stream[i + 2].byte;
                i += 2;
            }
        }
    }
};

TEST(Ssd0323, StartSendsTheSequenceAsCommands) {
    RecordingTransport t;
    Ssd0323 display(t);
    ASSERT_EQ(display.start(), PanelStatus::ok);
    ASSERT_EQ(t.sent.size(), sizeof kSsd0323Start);
    for (std::size_t i = 0; i < t.sent.size(); ++i) {
        EXPECT_FALSE(t.sent[i].data) << i;
        EXPECT_EQ(t.sent[i].byte, kSsd0323Start[i]) << i;
    }
    EXPECT_EQ(t.sent.front().byte, 0xAE);  // display off first
    EXPECT_GE(t.waited_us, 1000u);
    EXPECT_EQ(display.counts().command_bytes, sizeof kSsd0323Start);
    EXPECT_EQ(display.counts().data_bytes, 0u);
}

// The bus layer's run-time form: the compiled drivers' Transport, a BusTransport as well.
struct RunTimeTransport final : panel::Transport {
    RecordingTransport recorded;
    bool write(std::span<const std::uint8_t> bytes) override { return recorded.write(bytes); }
    bool set_line(panel::Line line, bool high) override { return recorded.set_line(line, high); }
    void delay_us(std::uint32_t us) override { recorded.delay_us(us); }
};

TEST(Ssd0323, RunsOnTheRunTimeTransportAsOnItsOwn) {
    RecordingTransport direct;
    RunTimeTransport run_time;
    Ssd0323 display(direct);
    Ssd0323<panel::Transport> through_table(run_time);
    ASSERT_EQ(display.start(), PanelStatus::ok);
    ASSERT_EQ(through_table.start(), PanelStatus::ok);
    ASSERT_EQ(run_time.recorded.sent.size(), direct.sent.size());
    for (std::size_t i = 0; i < direct.sent.size(); ++i) {
        EXPECT_EQ(run_time.recorded.sent[i].byte, direct.sent[i].byte) << i;
        EXPECT_EQ(run_time.recorded.sent[i].data, direct.sent[i].data) << i;
    }
    EXPECT_EQ(run_time.recorded.dc_changes, direct.dc_changes);
}

TEST(Ssd0323, ALineFailureIsReturnedAndNothingIsSent) {
    RecordingTransport t;
    t.line_fails = true;
    Ssd0323 display(t);
    EXPECT_EQ(display.start(), PanelStatus::line_failed);
    EXPECT_TRUE(t.sent.empty());
    t.line_fails = false;
    ASSERT_EQ(display.set_window({0, 2, 0, 1}), PanelStatus::ok);
    EXPECT_EQ(t.dc_changes, 1);  // set afresh: the failed attempt left it unknown
}

TEST(Ssd0323, WindowsAreInBytesAndRows) {
    std::uint8_t bytes[6];
    ASSERT_TRUE(encode_window({16, 34, 5, 9}, bytes));
    const std::uint8_t expected[6] = {0x15, 8, 16, 0x75, 5, 8};
    for (int i = 0; i < 6; ++i) EXPECT_EQ(bytes[i], expected[i]) << i;
    ASSERT_TRUE(encode_window({0, 128, 0, 64}, bytes));
    EXPECT_EQ(bytes[2], 63);
    EXPECT_EQ(bytes[5], 63);
}

TEST(Ssd0323, RejectsWindowsOffTheBytesOrThePanel) {
    RecordingTransport t;
    Ssd0323 display(t);
    for (const Ssd0323Window w : {Ssd0323Window{1, 8, 0, 1},
                                  {0, 7, 0, 1},
                                  {0, 130, 0, 1},
                                  {-2, 8, 0, 1},
                                  {0, 8, 0, 65},
                                  {0, 8, -1, 1},
                                  {8, 8, 0, 1},
                                  {0, 8, 3, 3}}) {
        EXPECT_EQ(display.set_window(w), PanelStatus::window_outside_frame)
            << w.x_begin << " " << w.x_end << " " << w.y_begin;
    }
    EXPECT_TRUE(t.sent.empty());
}

TEST(Ssd0323, PixelsGoWithDcHighAndDcChangesOnlyWhenNeeded) {
    RecordingTransport t;
    Ssd0323 display(t);
    const std::uint8_t pixels[3] = {0x12, 0x34, 0x56};
    ASSERT_EQ(display.set_window({0, 6, 0, 1}), PanelStatus::ok);
    ASSERT_EQ(display.write_pixels(pixels), PanelStatus::ok);
    ASSERT_EQ(display.write_pixels(pixels), PanelStatus::ok);
    ASSERT_EQ(t.sent.size(), 12u);
    for (std::size_t i = 6; i < 12; ++i) EXPECT_TRUE(t.sent[i].data);
    EXPECT_EQ(t.dc_changes, 2);  // low for the window, high for both writes
    EXPECT_EQ(display.counts().data_bytes, 6u);
}

TEST(Ssd0323, ABusFailureIsReturnedAndDcIsSetAgain) {
    RecordingTransport t;
    t.fail_after = 2;
    Ssd0323 display(t);
    EXPECT_EQ(display.start(), PanelStatus::write_failed);
    t.fail_after = -1;
    const int changes = t.dc_changes;
    ASSERT_EQ(display.set_window({0, 2, 0, 1}), PanelStatus::ok);
    EXPECT_EQ(t.dc_changes, changes + 1);  // the level after a failure is not trusted
}

TEST(InkRows, SpanIsFirstToLastNonBackgroundByte) {
    const std::uint8_t row[8] = {0x11, 0x11, 0x12, 0x11, 0x31, 0x11, 0x11, 0x11};
    EXPECT_EQ(ink_span(row, 0x11), (ByteSpan{2, 5}));
    const std::uint8_t blank[4] = {0, 0, 0, 0};
    EXPECT_TRUE(ink_span(blank, 0).empty());
    EXPECT_EQ(hull({2, 5}, {7, 9}), (ByteSpan{2, 9}));
    EXPECT_EQ(hull({}, {7, 9}), (ByteSpan{7, 9}));
}

// Frames of a bright rectangle moving over a dark background with a shaded left edge.
std::vector<std::uint8_t> frame_bytes(int x0, int y0, int w, int h) {
    std::vector<std::uint8_t> bytes(64 * 64, 0x00);
    for (int y = y0; y < y0 + h; ++y) {
        for (int x = x0; x < x0 + w; ++x)
            put_nibble(bytes.data(), static_cast<std::size_t>(y * 128 + x), x == x0 ? 7 : 15);
    }
    return bytes;
}

std::uint32_t send_frame(Ssd0323<RecordingTransport>& display, InkRows* ink, std::vector<std::uint8_t>& bytes,
                         int band_rows) {
    display.reset_counts();
    std::vector<std::uint16_t> depth(static_cast<std::size_t>(128 * band_rows));
    for (int first = 0; first < 64; first += band_rows) {
        Gray4Target band{std::span(bytes).subspan(static_cast<std::size_t>(first) * 64),
                         depth,
                         128,
                         64,
                         {first, first + band_rows},
                         0};
        EXPECT_EQ(send_band(display, ink, band), PanelStatus::ok);
    }
    return display.counts().command_bytes + display.counts().data_bytes;
}

TEST(BandSender, ChangedSpansLeaveTheDisplayHoldingEachFrame) {
    RecordingTransport t;
    Ssd0323 display(t);
    ByteSpan shown[64];
    InkRows ink(shown, 64);
    ControllerModel model;
    std::size_t played = 0;
    const int moves[][4] = {{10, 5, 30, 20},  {13, 6, 30, 20}, {40, 30, 50, 30},
                            {41, 30, 50, 30}, {0, 0, 0, 0},    {0, 0, 128, 64}};
    std::uint32_t first_frame_bytes = 0;
    for (std::size_t k = 0; k < std::size(moves); ++k) {
        std::vector<std::uint8_t> bytes = frame_bytes(moves[k][0], moves[k][1], moves[k][2], moves[k][3]);
        const std::uint32_t sent = send_frame(display, &ink, bytes, 16);
        model.play(t.sent, played);
        played = t.sent.size();
        for (int y = 0; y < 64; ++y) {
            for (int c = 0; c < 64; ++c)
                ASSERT_EQ(model.memory[y][c], bytes[static_cast<std::size_t>(y * 64 + c)]) << k << " " << y << " " << c;
        }
        if (k == 0) first_frame_bytes = sent;
        if (k == 1) {
            EXPECT_LT(sent, first_frame_bytes / 3) << "a small move sends a fraction of the frame";
        }
        if (k == 5) {
            EXPECT_GE(sent, 4096u);
        }
    }
    EXPECT_EQ(first_frame_bytes, 4096u + 4 * 6);  // frame 1 whole: one window per band
}

TEST(BandSender, WholeRowsWithoutInkAndOddBandsKeepTheirRows) {
    RecordingTransport t;
    Ssd0323 display(t);
    ControllerModel model;
    std::vector<std::uint8_t> bytes = frame_bytes(3, 7, 60, 40);
    EXPECT_EQ(send_frame(display, nullptr, bytes, 13), 4096u + 5 * 6);  // 5 bands of 13 rows, the last 12
    model.play(t.sent);
    for (int y = 0; y < 64; ++y) {
        for (int c = 0; c < 64; ++c) ASSERT_EQ(model.memory[y][c], bytes[static_cast<std::size_t>(y * 64 + c)]);
    }
}

TEST(BandSender, RejectsABandWiderThanThePanel) {
    RecordingTransport t;
    Ssd0323 display(t);
    std::vector<std::uint8_t> bytes(65 * 4);
    std::vector<std::uint16_t> depth(130 * 4);
    Gray4Target band{bytes, depth, 130, 64, {0, 4}, 0};
    EXPECT_EQ(send_band(display, nullptr, band), PanelStatus::window_outside_frame);
    EXPECT_TRUE(t.sent.empty());
}

}  // namespace
}  // namespace fxr::oled
