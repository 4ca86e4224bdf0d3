// fxr-panel: the board program. SIGINT, SIGTERM and SIGHUP (a dropped SSH session) ask the frame
// loop to stop; the panel is then switched off and the lines released before exit. SIGPIPE is
// ignored: a closed standard output is a failed write, which stops the loop the same way.
#include <atomic>
#include <csignal>
#include <iostream>
#include <new>
#include <string_view>
#include <vector>

#include "gpio_lines.hpp"
#include "panel_program.hpp"

namespace {

std::atomic<bool> stop_requested{false};
static_assert(std::atomic<bool>::is_always_lock_free, "the signal handler needs a lock-free flag");

extern "C" void request_stop(int) { stop_requested.store(true); }

}  // namespace

int main(int argc, char** argv) {
    const std::vector<std::string_view> args(argv + 1, argv + argc);
    for (const std::string_view arg : args) {
        if (arg == "--help" || arg == "-h") {
            std::cout << fxr::panel::panel_usage();
            return 0;
        }
        if (arg == "--version" || arg == "-v") {
            std::cout << "fxr-panel " << FXR_VERSION << " (" << fxr::panel::GpioLines::api() << ")\n";
            return 0;
        }
    }
    struct sigaction action {};
    action.sa_handler = request_stop;
    sigemptyset(&action.sa_mask);
    sigaction(SIGINT, &action, nullptr);
    sigaction(SIGTERM, &action, nullptr);
    sigaction(SIGHUP, &action, nullptr);
    std::signal(SIGPIPE, SIG_IGN);
    try {
        return fxr::panel::run_panel(args, std::cout, std::cerr, stop_requested);
    } catch (const std::bad_alloc&) {
        // Before the panel is started (the body, the frame buffers); run_panel catches it in the
        // frame loop itself, to switch the panel off first.
        std::cerr << "fxr-panel: out of memory\n";
        return 1;
    }
}
