// fxr: the host simulator. Subcommands live in their own files (render_command.cpp, ...).
#include <iostream>
#include <new>
#include <string_view>
#include <vector>

#include "bake_command.hpp"
#include "compare_command.hpp"
#include "info_command.hpp"
#include "render_command.hpp"

namespace {

constexpr const char* kUsage =
    "usage: fxr COMMAND [ARGS]\n"
    "  render    render a body to a PPM/PNG image (fxr render --help)\n"
    "  compare   measure the integer core against the float reference, as JSON (fxr compare --help)\n"
    "  bake      write a body as a C++ header for firmware (fxr bake --help)\n"
    "  info      counts, bounds, parts and winding of a model, and what repair changes (fxr info --help)\n"
    "  --help    this text\n"
    "  --version the version\n";

} // namespace

int main(int argc, char** argv) {
    const std::vector<std::string_view> args(argv + 1, argv + argc);
    if (args.empty()) {
        std::cerr << kUsage;
        return 2;
    }
    const std::string_view command = args[0];
    if (command == "--help" || command == "-h") {
        std::cout << kUsage;
        return 0;
    }
    if (command == "--version") {
        std::cout << "fxr " << FXR_VERSION << "\n";
        return 0;
    }
    const std::span<const std::string_view> rest(args.begin() + 1, args.end());
    struct Command {
        std::string_view name;
        std::string (*usage)();
        int (*run)(std::span<const std::string_view>, std::ostream&, std::ostream&);
    };
    const Command commands[] = {{"render", fxr::host::render_usage, fxr::host::run_render},
                                {"compare", fxr::host::compare_usage, fxr::host::run_compare},
                                {"info", fxr::host::info_usage, fxr::host::run_info},
                                {"bake", fxr::host::bake_usage, fxr::host::run_bake}};
    for (const Command& c : commands) {
        if (command != c.name) continue;
        for (const std::string_view arg : rest) {
            if (arg == "--help" || arg == "-h") {
                std::cout << c.usage();
                return 0;
            }
        }
        // The loader says how much a model needs (loaded_body.cpp); any other allocation that fails
        // (the frame, the reference's arrays) ends the command with this message, not an abort.
        try {
            return c.run(rest, std::cout, std::cerr);
        } catch (const std::bad_alloc&) {
            std::cerr << "fxr " << c.name << ": out of memory\n";
            return 1;
        }
    }
    std::cerr << "fxr: unknown command '" << command << "'\n" << kUsage;
    return 2;
}
