// fxr: the host simulator. Subcommands live in their own files (render_command.cpp, ...).
#include <csignal>
#include <iostream>
#include <new>
#include <string_view>
#include <vector>

#include "bake_command.hpp"
#include "command_line.hpp"
#include "compare_command.hpp"
#include "info_command.hpp"
#include "render_command.hpp"
#ifdef FXR_HAVE_VIEW
#include "view_command.hpp"
#include "view_state.hpp"
#endif

namespace {

struct Command {
    std::string_view name;
    std::string_view summary;
    std::string (*usage)();
    int (*run)(std::span<const std::string_view>, std::ostream&, std::ostream&);
};

constexpr Command kCommands[] = {
    {"render", "render a body to a PPM/PNG image (or a turntable GIF)", fxr::host::render_usage, fxr::host::run_render},
#ifdef FXR_HAVE_VIEW
    {"view", "show a body in a window, turn it with the mouse", fxr::host::view_usage, fxr::host::run_view},
#endif
    {"compare", "measure the integer core against the float reference, as JSON", fxr::host::compare_usage,
     fxr::host::run_compare},
    {"bake", "write a body as a C++ header for firmware", fxr::host::bake_usage, fxr::host::run_bake},
    {"info", "counts, bounds, parts and winding of a model, and what repair changes", fxr::host::info_usage,
     fxr::host::run_info},
};

std::string usage() {
    std::string text = "usage: fxr COMMAND [ARGS]\n";
    for (const Command& c : kCommands) {
        text.append("  ").append(c.name).append(10 - c.name.size(), ' ').append(c.summary);
        text.append(" (fxr ").append(c.name).append(" --help)\n");
    }
    return text +
           "  help [COMMAND]  this text, or COMMAND's options (as fxr COMMAND --help)\n"
           "  --help, -h      this text\n"
           "  --version, -v   the version\n";
}

bool is_help(std::string_view arg) { return arg == "--help" || arg == "-h"; }

// The command named `name`, or a usage error naming the nearest command (exit 2).
const Command* find_command(std::string_view name) {
    for (const Command& c : kCommands) {
        if (c.name == name) return &c;
    }
    std::vector<std::string_view> names{"help", "--help", "--version"};
    for (const Command& c : kCommands) names.push_back(c.name);
    fxr::host::usage_error(std::cerr, "fxr",
                           "unknown command '" + std::string(name) + "'" + fxr::host::did_you_mean(name, names));
    return nullptr;
}

}  // namespace

int main(int argc, char** argv) {
    const std::vector<std::string_view> args(argv + 1, argv + argc);
    if (args.empty()) {
        std::cerr << usage();
        return 2;
    }
    const std::string_view name = args[0];
    if (is_help(name) || (name == "help" && (args.size() == 1 || is_help(args[1])))) {
        std::cout << usage();
        return 0;
    }
    if (name == "--version" || name == "-v") {
        std::cout << "fxr " << FXR_VERSION << "\n";
        return 0;
    }
    if (name == "help") {
        if (args.size() > 2) return fxr::host::usage_error(std::cerr, "fxr help", "one command at most");
        const Command* command = find_command(args[1]);
        if (command == nullptr) return 2;
        std::cout << command->usage();
        return 0;
    }
#ifndef FXR_HAVE_VIEW
    if (name == "view") {
        std::cerr << "fxr view: this fxr was built without SDL2 (Debian's libsdl2-dev; scripts/install-deps.sh)\n";
        return 1;
    }
#endif
    const Command* command = find_command(name);
    if (command == nullptr) return 2;
    // A closed standard output is a failed write (each command checks its report before it renames
    // its files into place), not a signal that ends the run with a temporary file left behind.
    std::signal(SIGPIPE, SIG_IGN);
    const std::span<const std::string_view> rest(args.begin() + 1, args.end());
    for (const std::string_view arg : rest) {
        if (is_help(arg)) {
            std::cout << command->usage();
            return 0;
        }
    }
    // The loader says how much a model needs (loaded_body.cpp); any other allocation that fails
    // (the frame, the reference's arrays) ends the command with this message, not an abort.
    try {
        return command->run(rest, std::cout, std::cerr);
    } catch (const std::bad_alloc&) {
        std::cerr << "fxr " << command->name << ": out of memory\n";
        return 1;
    }
}
