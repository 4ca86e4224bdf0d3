#include "panel_program.hpp"

#include <chrono>
#include <memory>
#include <new>
#include <ostream>

#include "file_io.hpp"
#ifdef FXR_HAVE_WINDOW
#include "glass_window.hpp"
#endif
#include "ppm.hpp"
#include "panel_emulator.hpp"
#include "panel_messages.hpp"
#include "sender_buffers.hpp"
#include "spidev_transport.hpp"

namespace fxr::panel {

namespace {

using Clock = std::chrono::steady_clock;
constexpr auto kProgressEvery = std::chrono::seconds(2);

// "12.3": tenths from a count of thousandths.
std::string tenths(std::uint64_t thousandths) {
    const std::uint64_t t = (thousandths + 50) / 100;
    return std::to_string(t / 10) + "." + std::to_string(t % 10);
}

struct Interval {
    std::uint64_t frames = 0, render_us = 0, send_us = 0, bytes = 0, windows = 0;
};

void print_progress(std::ostream& out, std::uint64_t frame, const Interval& i) {
    const std::uint64_t frame_us = (i.render_us + i.send_us) / i.frames;
    out << "frame " << frame << ": " << tenths(frame_us) << " ms/frame (render " << tenths(i.render_us / i.frames)
        << " ms, send " << tenths(i.send_us / i.frames) << " ms), "
        << tenths(frame_us == 0 ? 0 : 1'000'000'000 / frame_us) << " fps, " << i.bytes / i.frames << " bytes in "
        << tenths(i.windows * 1000 / i.frames) << " windows/frame\n"
        << std::flush;
}

std::uint64_t micros(Clock::duration d) {
    return static_cast<std::uint64_t>(std::chrono::duration_cast<std::chrono::microseconds>(d).count());
}

void print_totals(std::ostream& out, const RunTotals& t, const Geometry& g, std::size_t bufsiz) {
    const std::size_t full = window_bytes({0, 0, g.width - 1, g.height - 1});
    // Five transfers open the window (CASET, its data, RASET, its data, RAMWR), the pixels take bufsiz each.
    const std::size_t full_transfers = 5 + (full - kWindowOpenBytes + bufsiz - 1) / bufsiz;
    out << "frames: " << t.frames << " (" << g.width << "x" << g.height << ", bufsiz " << bufsiz << ")\n"
        << "full frame: " << full << " bytes, 1 window, " << full_transfers << " transfers\n";
    if (t.frames < 2) return;
    const std::uint64_t n = t.frames - 1;
    out << "changed spans, mean over frames 2.." << t.frames << ": " << t.later.bytes / n << " bytes/frame ("
        << tenths(t.later.bytes * 100'000 / (n * full)) << " % of full), " << tenths(t.later_windows * 1000 / n)
        << " windows/frame, " << tenths(t.later.transfers * 1000 / n) << " transfers/frame, " << t.later_full_frames
        << " sent whole\n";
}

}  // namespace

std::string panel_usage() {
    return std::string(
               "usage: fxr-panel [MODEL.obj] [scene options] [panel options]\n"
               "Renders MODEL.obj (default: a built-in cow) turning about the vertical axis through the view\n"
               "point and streams the frames to an ST7789 / ILI9341 SPI panel (spidev + libgpiod).\n"
               "Scene options, as in fxr render (the panel sets the size):\n") +
           host::scene_help() + panel_options_help();
}

host::Result<> show_frames(PanelDriver& driver, const CountingTransport& counter, TurningBody& body,
                           const PanelOptions& options, const std::atomic<bool>& stop, std::ostream& progress,
                           RunTotals& totals, FrameObserver* observer) {
    const auto fail = [&driver](std::string message) {
        driver.force_off();
        return host::Result<>(host::fail(std::move(message)));
    };
    if (auto r = result_of(driver.start(), counter); !r) return fail(r.error());
    SenderBuffers buffers(driver.geometry());
    FrameSender sender(driver, options.full_refresh_every, buffers.storage());
    // Each frame's windows, for the observer.
    std::vector<Window> windows;
    const auto collect = [](void* context, const Window& w) {
        static_cast<std::vector<Window>*>(context)->push_back(w);
        return PanelStatus::ok;
    };
    const WindowSink collector{&windows, collect};
    if (observer != nullptr) sender.observe_windows(&collector);
    Interval interval;
    Clock::time_point last_report = Clock::now();
    for (std::uint64_t k = 0; !options.frames || k < static_cast<std::uint64_t>(*options.frames); ++k) {
        if (stop.load()) break;
        const Clock::time_point begin = Clock::now();
        if (auto r = body.render(k); !r) return fail(r.error());
        const Clock::time_point rendered = Clock::now();
        const BusCounts before = counter.counts();
        SendStats sent;
        windows.clear();
        if (auto r = result_of(sender.send(body.pixels(), sent), counter); !r) return fail(r.error());
        if (k == 0) {
            if (auto r = result_of(driver.display_on(), counter); !r) return fail(r.error());
        }
        const Clock::time_point done = Clock::now();
        const BusCounts frame{counter.counts().bytes - before.bytes, counter.counts().transfers - before.transfers};
        ++totals.frames;
        if (k > 0) {
            totals.later.bytes += frame.bytes;
            totals.later.transfers += frame.transfers;
            totals.later_windows += sent.windows;
            totals.later_full_frames += sent.full ? 1 : 0;
        }
        interval.frames += 1;
        interval.render_us += micros(rendered - begin);
        interval.send_us += micros(done - rendered);
        interval.bytes += frame.bytes;
        interval.windows += sent.windows;
        if (done - last_report >= kProgressEvery) {
            print_progress(progress, k + 1, interval);
            interval = {};
            last_report = done;
            // Standard output gone (a closed pipe, a full disk): stop as for a signal; run_panel
            // switches the panel off and fails without writing the glass.
            if (!progress.flush()) break;
        }
        bool observer_stops = false;
        if (observer != nullptr) {
            if (auto r = observer->frame_shown(k, sent, windows, observer_stops); !r) return fail(r.error());
        }
        if (observer_stops) break;
    }
    return {};
}

int run_panel(std::span<const std::string_view> args, std::ostream& out, std::ostream& err,
              const std::atomic<bool>& stop) {
    PanelOptions options;
    host::SceneOptions scene;
    host::Result<> usage = parse_panel_args(args, options, scene);
    const PanelSpec spec = options.spec();
    if (usage) usage = check_panel_spec(spec);
    if (usage && options.emulate) {
        for (const std::string& input : options.config_files) {
            if (usage) usage = host::check_not_input(*options.emulate, input, "config file");
        }
        if (usage && scene.model_path) usage = host::check_not_input(*options.emulate, *scene.model_path, "model");
    }
#ifndef FXR_HAVE_WINDOW
    if (usage && options.show_glass) {
        usage = host::fail("--show-glass needs SDL2, and this fxr-panel was built without it (Debian's libsdl2-dev)");
    }
#endif
    if (!usage) return host::usage_error(err, "fxr-panel", usage.error());
    if (options.emulate) {
        if (auto r = host::check_output(*options.emulate); !r) {  // said before the first frame
            err << "fxr-panel: cannot write " << r.error() << "\n";
            return 1;
        }
    }
    std::string source;
    host::LoadedBody body;
    if (auto r = host::load_model(scene.model_path, scene.body, body, source, scene.textures); !r) {
        err << "fxr-panel: " << r.error() << "\n";
        return 1;
    }
    host::print_notes(err, "fxr-panel", source, body);
    host::fit_scene_to_body(scene, body.body());
    // The transport: the emulated module the settings describe, or the board's spidev and lines.
    std::unique_ptr<PanelEmulator> emulator;
    std::unique_ptr<SpidevTransport> spidev;
    HostTransport* transport = nullptr;
    std::size_t bufsiz = kDefaultSpidevBufsiz;
    if (options.emulate || options.show_glass) {
        emulator = std::make_unique<PanelEmulator>(module_for(spec));
        transport = emulator.get();
    } else {
        const SpidevSettings settings{options.spidev,
                                      options.speed_hz,
                                      options.spi_mode,
                                      options.gpiochip,
                                      {options.dc_line, options.reset_line, options.backlight_line}};
        if (auto r = SpidevTransport::open(settings, spidev); !r) {
            err << "fxr-panel: " << r.error() << "\n";
            return 1;
        }
        transport = spidev.get();
        bufsiz = spidev->bufsiz();
    }
    CountingTransport counter(*transport, bufsiz);
    std::vector<std::uint8_t> bus_buffer(bufsiz);  // each write one spidev transfer
    PanelDriver driver(counter, spec, bus_buffer);
    const Geometry& g = driver.geometry();
    TurningBody frames(body, scene, g.width, g.height, options.turn_deg_q16);
    RunTotals totals;
    FrameObserver* observer = nullptr;
#ifdef FXR_HAVE_WINDOW
    std::unique_ptr<GlassWindow> glass;
    if (options.show_glass) {
        if (auto r =
                GlassWindow::open(*emulator, spec, options.glass_zoom, options.outline_updates, options.frames, glass);
            !r) {
            err << "fxr-panel: " << r.error() << "\n";
            return 1;
        }
        observer = glass.get();
    }
#endif
    host::Result<> streamed;
    try {
        streamed = show_frames(driver, counter, frames, options, stop, out, totals, observer);
    } catch (const std::bad_alloc&) {
        driver.force_off();
        streamed = host::fail("out of memory");
    }
    if (!streamed) {
        err << "fxr-panel: " << source << ": " << streamed.error() << "\n";
        return 1;
    }
#ifdef FXR_HAVE_WINDOW
    if (glass) glass->hold(stop);
#endif
    // What the panel shows, upright as the viewer holds it, before it is switched off.
    std::vector<std::uint16_t> shown;
    if (options.emulate)
        shown = turn_clockwise(emulator->visible(), spec.glass_width, spec.glass_height, 4 - spec.rotation);
    if (auto r = result_of(driver.stop(), counter); !r) {
        driver.force_off();
        err << "fxr-panel: " << r.error() << "\n";
        return 1;
    }
    // The report before the glass: a run whose standard output fails leaves no file behind.
    if (stop.load()) out << "stopped by signal after " << totals.frames << " frames\n";
    if (options.stats) print_totals(out, totals, g, bufsiz);
    if (!out.flush()) {
        err << "fxr-panel: cannot write to standard output (the panel is switched off"
            << (options.emulate ? ", no glass written)\n" : ")\n");
        return 1;
    }
    if (options.emulate) {
        if (auto r = host::write_file_atomic(*options.emulate, host::encode_ppm(shown, g.width, g.height)); !r) {
            err << "fxr-panel: cannot write " << r.error() << "\n";
            return 1;
        }
    }
    return 0;
}

}  // namespace fxr::panel
