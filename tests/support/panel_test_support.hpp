// Shared by the firmware tests: the panels under test, the built-in body, the expected glass image
// of a frame, a transport that fails on purpose, one that records the stream, a plan as a list, a
// driver on an emulated panel, and the emulated panel with its driver and frame sender that the
// stream tests drive.
#pragma once

#include <cstdint>
#include <ostream>
#include <string>
#include <type_traits>
#include <vector>

#include <fxr_panel/changed_spans.hpp>
#include <fxr_panel/driver.hpp>
#include <fxr_panel/frame_sender.hpp>
#include <fxr_panel/geometry.hpp>
#include <fxr_panel/status.hpp>

#include <gtest/gtest.h>

#include "host_transport.hpp"
#include "loaded_body.hpp"
#include "panel_emulator.hpp"
#include "sender_buffers.hpp"

namespace fxr::panel {

// gtest prints a status by its name.
inline void PrintTo(PanelStatus status, std::ostream* out) { *out << status_text(status); }

}  // namespace fxr::panel

namespace fxr::panel::test {

// The built-in body (the cow `fxr render` draws without a model), loaded once per program.
inline const host::LoadedBody& builtin_body() {
    static host::LoadedBody body;
    static const host::Result<> loaded = body.load(host::default_body_text(), "cow");
    EXPECT_TRUE(loaded) << loaded.error();
    return body;
}

// The drivers' bus buffer in the tests: spidev's default bufsiz, as fxr-panel has it.
inline constexpr std::size_t kBusBytes = 4096;

struct PanelCase {
    Controller controller;
    int glass_width, glass_height;
};
inline constexpr PanelCase kPanelCases[] = {
    {Controller::st7789, 240, 240}, {Controller::st7789, 240, 320}, {Controller::ili9341, 240, 320}};

inline PanelSpec spec_for(const PanelCase& c, int rotation) {
    PanelSpec spec = default_spec(c.controller);
    spec.glass_width = c.glass_width;
    spec.glass_height = c.glass_height;
    spec.rotation = rotation;
    return spec;
}

// Where frame pixel (x, y) must appear on the glass (native orientation, gw x gh) in each
// rotation, written out per rotation from the datasheets' MADCTL description: the frame turned
// `rotation` quarter turns clockwise.
inline std::vector<std::uint16_t> expected_glass(const std::vector<std::uint16_t>& frame, int gw, int gh,
                                                 int rotation) {
    std::vector<std::uint16_t> glass(frame.size());
    const int fw = rotation % 2 == 0 ? gw : gh, fh = rotation % 2 == 0 ? gh : gw;
    for (int y = 0; y < fh; ++y) {
        for (int x = 0; x < fw; ++x) {
            int column = 0, row = 0;
            switch (rotation) {
            case 0: column = x, row = y; break;
            case 1: column = gw - 1 - y, row = x; break;
            case 2: column = gw - 1 - x, row = gh - 1 - y; break;
            default: column = y, row = gh - 1 - x; break;
            }
            glass[static_cast<std::size_t>(row * gw + column)] = frame[static_cast<std::size_t>(y * fw + x)];
        }
    }
    return glass;
}

// Passes everything on to `inner`, but fails the call numbered `fail_at` (writes and line sets
// counted together from 1; 0: none) and, when `stays_broken`, every write after it (a dead SPI
// bus whose GPIO lines still work).
class FailingTransport final : public HostTransport {
public:
    FailingTransport(HostTransport& inner, int fail_at, bool stays_broken)
        : inner_(inner), fail_at_(fail_at), stays_broken_(stays_broken) {}

    bool write(std::span<const std::uint8_t> bytes) override {
        return !fails("SPI transfer failed", true) && inner_.write(bytes);
    }
    bool set_line(Line line, bool high) override {
        return !fails("cannot set line", false) && inner_.set_line(line, high);
    }
    void delay_us(std::uint32_t microseconds) override { inner_.delay_us(microseconds); }
    const std::string& failure() const override { return failure_; }
    int calls() const { return calls_; }

private:
    bool fails(const char* what, bool is_write) {
        ++calls_;
        if (calls_ == fail_at_ || (stays_broken_ && is_write && fail_at_ > 0 && calls_ > fail_at_)) {
            failure_ = std::string(what) + " (injected at call " + std::to_string(calls_) + ")";
            return true;
        }
        return false;
    }

    HostTransport& inner_;
    int fail_at_;
    bool stays_broken_;
    int calls_ = 0;
    std::string failure_;
};

// What a transport was asked, call by call: a write's bytes, a line set, a delay.
struct BusEvent {
    enum class Kind : std::uint8_t { write, line, delay } kind;
    std::vector<std::uint8_t> bytes;  // write
    Line line = Line::dc;             // line
    bool high = false;
    std::uint32_t microseconds = 0;  // delay
    friend bool operator==(const BusEvent&, const BusEvent&) = default;
};
inline std::ostream& operator<<(std::ostream& out, const BusEvent& e) {
    if (e.kind == BusEvent::Kind::write)
        return out << "write " << e.bytes.size() << " bytes, first " << int{e.bytes.at(0)};
    if (e.kind == BusEvent::Kind::line) return out << "line " << int(e.line) << (e.high ? " high" : " low");
    return out << "delay " << e.microseconds << " us";
}

// Records every call, then passes it on to `inner`.
class RecordingTransport final : public HostTransport {
public:
    explicit RecordingTransport(HostTransport& inner) : inner_(inner) {}

    bool write(std::span<const std::uint8_t> bytes) override {
        events.push_back({BusEvent::Kind::write, {bytes.begin(), bytes.end()}});
        return inner_.write(bytes);
    }
    bool set_line(Line line, bool high) override {
        events.push_back({BusEvent::Kind::line, {}, line, high});
        return inner_.set_line(line, high);
    }
    void delay_us(std::uint32_t microseconds) override {
        events.push_back({BusEvent::Kind::delay, {}, Line::dc, false, microseconds});
        inner_.delay_us(microseconds);
    }
    const std::string& failure() const override { return inner_.failure(); }

    std::vector<BusEvent> events;

private:
    HostTransport& inner_;
};

// The changed-window plan from `shown` to `next` (width x height) as a list, in the order the
// planner finishes the windows.
struct UpdatePlan {
    std::vector<Window> windows;
    std::size_t bytes = 0;
};
inline UpdatePlan plan_of(const std::vector<std::uint16_t>& shown, const std::vector<std::uint16_t>& next, int width) {
    std::vector<Window> growing(changed_span_entries(width)), still_growing(growing.size());
    std::vector<SpanRun> runs(growing.size());
    UpdatePlan plan;
    const WindowSink sink{&plan.windows, [](void* windows, const Window& w) {
                              static_cast<std::vector<Window>*>(windows)->push_back(w);
                              return PanelStatus::ok;
                          }};
    PlanTotals totals;
    const PanelStatus status =
        plan_changed_windows({shown, next, width}, {growing, still_growing, runs}, &sink, totals);
    if (status != PanelStatus::ok || totals.windows != plan.windows.size()) plan.windows.clear();
    plan.bytes = totals.bytes;
    return plan;
}

// A driver of `spec` on the emulator with a bus buffer of kBusBytes, not yet started: for the tests
// of the init sequence and of the emulator itself. Not copied or moved: the driver holds
// references to the members before it.
struct DrivenPanel {
    explicit DrivenPanel(const PanelSpec& spec)
        : emulator(module_for(spec)), bus(kBusBytes), driver(emulator, spec, bus) {}
    DrivenPanel(const DrivenPanel&) = delete;
    DrivenPanel& operator=(const DrivenPanel&) = delete;

    PanelEmulator emulator;
    std::vector<std::uint8_t> bus;
    PanelDriver driver;
};

// Command `code` and its parameters (none: the command alone) written straight to the emulator,
// past the driver: DC low for the code, high for the parameters.
inline void send_command(PanelEmulator& emulator, std::uint8_t code, const std::vector<std::uint8_t>& parameters = {}) {
    ASSERT_TRUE(emulator.set_line(Line::dc, false));
    ASSERT_TRUE(emulator.write(std::vector<std::uint8_t>{code}));
    if (parameters.empty()) return;
    ASSERT_TRUE(emulator.set_line(Line::dc, true));
    ASSERT_TRUE(emulator.write(parameters));
}

// A panel of `spec` on the emulator, as the stream tests drive it: the driver on `Bus` (the
// emulator itself, or a transport over it: RecordingTransport, a bus that fails), with a bus buffer
// of `bus_bytes`, and a frame sender that sends the whole frame every `refresh_every` frames (0:
// only where that costs no more), with the changed-span storage or (`changed_spans` false) without.
// Not copied or moved: the driver and the sender hold references to the members before them.
template <typename Bus = PanelEmulator>
struct EmulatedPanel {
    static constexpr bool kOwnBus = !std::is_same_v<Bus, PanelEmulator>;
    struct None {  // the stand-in for the bus where the emulator itself is the transport
        explicit None(PanelEmulator&) {}
    };

    explicit EmulatedPanel(const PanelSpec& spec, int refresh_every = 0, std::size_t bus_bytes = kBusBytes,
                           bool changed_spans = true)
        : emulator(module_for(spec)),
          bus(emulator),
          bus_buffer(bus_bytes),
          driver(transport(), spec, bus_buffer),
          buffers(driver.geometry()),
          sender(driver, refresh_every, changed_spans ? buffers.storage() : SenderStorage{}) {}
    EmulatedPanel(const EmulatedPanel&) = delete;
    EmulatedPanel& operator=(const EmulatedPanel&) = delete;

    HostTransport& transport() {
        if constexpr (kOwnBus) return bus;
        return emulator;
    }
    const Geometry& geometry() const { return driver.geometry(); }

    PanelEmulator emulator;
    [[no_unique_address]] std::conditional_t<kOwnBus, Bus, None> bus;
    std::vector<std::uint8_t> bus_buffer;
    PanelDriver driver;
    SenderBuffers buffers;
    FrameSender sender;
};

}  // namespace fxr::panel::test
