// Strip rendering straight to the panel: the core's render_bands hands each band to the frame
// sender (PanelBandSink) as it is finished, so no frame is ever held; the emulated glass must show
// what the whole-frame path shows, frame after frame, and a frame sent whole must be the same
// bytes. Also the band calls' errors.
#include <gtest/gtest.h>

#include <fxr/fxr.hpp>
#include <fxr_panel/band_sink.hpp>
#include <fxr_panel/frame_sender.hpp>

#include "loaded_body.hpp"
#include "panel_emulator.hpp"
#include "panel_test_support.hpp"
#include "sender_buffers.hpp"
#include "turning_body.hpp"

namespace fxr::panel {
namespace {

// What a board holds to render in bands: a band's pixels and depth, the bins, the frame scratch.
struct BandRenderer {
    BandRenderer(const host::LoadedBody& loaded, int frame_width, int frame_height, int rows)
        : body(loaded),
          width(frame_width),
          height(frame_height),
          band_rows(rows),
          pixels(static_cast<std::size_t>(frame_width * rows)),
          depth(pixels.size()),
          bins(band_bin_entries(loaded.body().triangles.size(), frame_height, rows)),
          intensities(intensity_entries(loaded.vertex_count(), host::SceneOptions{}.scene.lighting)),
          screen(loaded.vertex_count()),
          drawn_faces(drawn_face_words(loaded.body().triangles.size())) {}

    Status render(const Scene& scene, PanelBandSink& to_panel) {
        const host::SceneOptions options;
        const Palette palette = make_palette(options.color);
        Rgb565Target band{pixels, depth, width, height, &palette, kEveryRow, pack_rgb565(options.background)};
        RenderStats stats{};
        return render_bands(body.body(), scene, {screen, intensities, drawn_faces, bins}, band, band_rows,
                            to_panel.sink(), stats);
    }

    const host::LoadedBody& body;
    int width, height, band_rows;
    std::vector<std::uint16_t> pixels, depth;
    std::vector<std::uint32_t> bins;
    std::vector<std::uint16_t> intensities;
    std::vector<ScreenVertex> screen;
    std::vector<std::uint32_t> drawn_faces;
};

// One panel driven the whole-frame way (TurningBody, FrameSender::send), one in bands, both
// recorded; each frame's glass and (for frames sent whole) bytes compared.
void compare_paths(const PanelSpec& spec, int band_rows, bool changed_spans, int refresh_every) {
    test::EmulatedPanel<test::RecordingTransport> whole(spec, refresh_every);
    // A board's small bus buffer, and the changed spans or not.
    test::EmulatedPanel<test::RecordingTransport> banded(spec, refresh_every, 64, changed_spans);
    const Geometry& g = whole.geometry();
    TurningBody frames(test::builtin_body(), host::SceneOptions{}, g.width, g.height, 6 << 16);
    BandRenderer bands(test::builtin_body(), g.width, g.height, band_rows);
    ASSERT_EQ(whole.driver.start(), PanelStatus::ok);
    ASSERT_EQ(banded.driver.start(), PanelStatus::ok);
    std::size_t partial_frames = 0;
    for (std::uint64_t k = 0; k < 6; ++k) {
        SCOPED_TRACE("frame " + std::to_string(k));
        whole.bus.events.clear();
        banded.bus.events.clear();
        ASSERT_TRUE(frames.render(k));
        SendStats whole_sent, band_sent;
        ASSERT_EQ(whole.sender.send(frames.pixels(), whole_sent), PanelStatus::ok);

        PanelBandSink to_panel(banded.sender);
        ASSERT_EQ(banded.sender.begin_frame(), PanelStatus::ok);
        ASSERT_EQ(bands.render(frames.scene_at(k), to_panel), Status::ok);
        ASSERT_EQ(to_panel.status(), PanelStatus::ok);
        ASSERT_EQ(banded.sender.end_frame(band_sent), PanelStatus::ok);
        if (k == 0) {
            ASSERT_EQ(whole.driver.display_on(), PanelStatus::ok);
            ASSERT_EQ(banded.driver.display_on(), PanelStatus::ok);
        }
        const std::vector<std::uint16_t> frame(frames.pixels().begin(), frames.pixels().end());
        ASSERT_EQ(banded.emulator.visible(),
                  test::expected_glass(frame, spec.glass_width, spec.glass_height, spec.rotation));
        ASSERT_EQ(banded.emulator.visible(), whole.emulator.visible());
        partial_frames += band_sent.full ? 0 : 1;
        if (whole_sent.full && band_sent.full) {
            // The same bytes in the same order; only the writes' lengths differ (the bus buffers').
            const auto bytes_of = [](const std::vector<test::BusEvent>& events) {
                std::vector<std::uint8_t> bytes;
                for (const test::BusEvent& e : events) bytes.insert(bytes.end(), e.bytes.begin(), e.bytes.end());
                return bytes;
            };
            EXPECT_EQ(bytes_of(banded.bus.events), bytes_of(whole.bus.events));
            EXPECT_GT(banded.bus.events.size(), whole.bus.events.size());
        }
    }
    EXPECT_EQ(partial_frames, changed_spans ? 5u - (refresh_every > 0 ? 1u : 0u) : 0u);
    EXPECT_EQ(banded.emulator.violations(), std::vector<std::string>{});
}

TEST(BandStream, EveryFrameWholeInBandsOf16Rows) { compare_paths(default_spec(Controller::st7789), 16, false, 0); }

TEST(BandStream, ChangedSpansInBandsOf7RowsTheLastShorter) {
    PanelSpec spec = default_spec(Controller::st7789);
    spec.rotation = 3;
    compare_paths(spec, 7, true, 0);
}

TEST(BandStream, ChangedSpansWithRefreshInBandsOfOneRow) {
    PanelSpec spec = default_spec(Controller::ili9341);
    spec.rotation = 1;
    compare_paths(spec, 1, true, 3);
}

// A bus that fails every write while `broken`.
class BreakableBus final : public HostTransport {
public:
    explicit BreakableBus(HostTransport& inner) : inner_(inner) {}
    bool write(std::span<const std::uint8_t> bytes) override { return !broken && inner_.write(bytes); }
    bool set_line(Line line, bool high) override { return inner_.set_line(line, high); }
    void delay_us(std::uint32_t microseconds) override { inner_.delay_us(microseconds); }
    const std::string& failure() const override { return failure_; }
    bool broken = false;

private:
    HostTransport& inner_;
    std::string failure_ = "broken on purpose";
};

// The bus dies mid-frame: render_bands stops with sink_failed, the sink says why, and once the bus
// works again the next frame goes whole (what the panel holds is no longer known) and is right.
TEST(BandStream, FailedBusStopsTheFrameAndTheNextGoesWhole) {
    const PanelSpec spec = default_spec(Controller::st7789);
    test::EmulatedPanel<BreakableBus> rig(spec, 0, 64);
    ASSERT_EQ(rig.driver.start(), PanelStatus::ok);
    ASSERT_EQ(rig.driver.display_on(), PanelStatus::ok);
    const Geometry& g = rig.driver.geometry();
    TurningBody frames(test::builtin_body(), host::SceneOptions{}, g.width, g.height, 6 << 16);
    BandRenderer bands(test::builtin_body(), g.width, g.height, 20);
    const auto send_in_bands = [&](std::uint64_t k, PanelBandSink& to_panel) {
        EXPECT_EQ(rig.sender.begin_frame(), PanelStatus::ok);
        return bands.render(frames.scene_at(k), to_panel);
    };
    SendStats sent;
    for (std::uint64_t k = 0; k < 2; ++k) {
        PanelBandSink to_panel(rig.sender);
        ASSERT_EQ(send_in_bands(k, to_panel), Status::ok);
        ASSERT_EQ(rig.sender.end_frame(sent), PanelStatus::ok);
    }
    EXPECT_FALSE(sent.full);
    rig.bus.broken = true;
    PanelBandSink failing(rig.sender);
    EXPECT_EQ(send_in_bands(2, failing), Status::sink_failed);
    EXPECT_EQ(failing.status(), PanelStatus::write_failed);
    EXPECT_EQ(rig.sender.end_frame(sent), PanelStatus::rows_out_of_order);  // the frame was abandoned
    rig.bus.broken = false;
    PanelBandSink to_panel(rig.sender);
    ASSERT_EQ(send_in_bands(3, to_panel), Status::ok);
    ASSERT_EQ(rig.sender.end_frame(sent), PanelStatus::ok);
    EXPECT_TRUE(sent.full);
    ASSERT_TRUE(frames.render(3));
    const std::vector<std::uint16_t> frame(frames.pixels().begin(), frames.pixels().end());
    EXPECT_EQ(rig.emulator.visible(), test::expected_glass(frame, spec.glass_width, spec.glass_height, 0));
}

// Bands must come in order, as whole rows, and all of them; the storage must be as long as it says.
TEST(BandStream, RowsOutOfOrderAndShortStorageAreErrors) {
    const PanelSpec spec = default_spec(Controller::st7789);
    PanelEmulator emulator(module_for(spec));
    std::vector<std::uint8_t> buffer(64);
    PanelDriver driver(emulator, spec, buffer);
    ASSERT_EQ(driver.start(), PanelStatus::ok);
    const std::vector<std::uint16_t> rows(240 * 10, 0x1234);
    FrameSender sender(driver, 0);
    SendStats sent;
    EXPECT_EQ(sender.send_band(0, rows), PanelStatus::rows_out_of_order);  // no frame begun
    ASSERT_EQ(sender.begin_frame(), PanelStatus::ok);
    EXPECT_EQ(sender.send_band(10, rows), PanelStatus::rows_out_of_order);  // not the next rows
    ASSERT_EQ(sender.begin_frame(), PanelStatus::ok);
    EXPECT_EQ(sender.send_band(0, std::span(rows).first(239)), PanelStatus::rows_out_of_order);  // not whole rows
    ASSERT_EQ(sender.begin_frame(), PanelStatus::ok);
    ASSERT_EQ(sender.send_band(0, rows), PanelStatus::ok);
    EXPECT_EQ(sender.end_frame(sent), PanelStatus::rows_out_of_order);  // 230 rows missing
    std::vector<std::uint16_t> short_copy(240 * 239);
    FrameSender short_sender(driver, 0, {short_copy, {}});
    EXPECT_EQ(short_sender.begin_frame(), PanelStatus::storage_too_small);
    std::vector<std::uint8_t> no_buffer;
    PanelDriver unbuffered(emulator, spec, no_buffer);
    EXPECT_EQ(unbuffered.start(), PanelStatus::storage_too_small);
    ASSERT_EQ(driver.open_window({5, 5, 5, 5}), PanelStatus::ok);
    EXPECT_EQ(driver.write_pixels(std::span(rows).first(2)), PanelStatus::pixels_beyond_window);  // 1 pixel wide
    EXPECT_EQ(driver.open_window({0, 0, 240, 0}), PanelStatus::window_outside_frame);
}

}  // namespace
}  // namespace fxr::panel
