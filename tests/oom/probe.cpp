// Loads MODEL through the host's loader (load_model) with the address space limited to what the
// process uses now plus EXTRA_MB (setrlimit RLIMIT_AS), and prints "loaded" or the loader's
// message. Exit 0 when loaded, 1 with a message, and an abort (134) is what oom_test.sh rules out.
//   oom_probe MODEL EXTRA_MB
#include <sys/resource.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>

#include "loaded_body.hpp"

namespace fxr::host {
// The loader's built-in body is the CLI's; this probe always names a file.
std::string_view default_body_text() { return {}; }
}  // namespace fxr::host

namespace {

// VmSize of this process, in bytes (/proc/self/status).
std::size_t address_space_in_use() {
    std::ifstream status("/proc/self/status");
    for (std::string line; std::getline(status, line);) {
        if (line.rfind("VmSize:", 0) == 0) return std::stoull(line.substr(7)) * 1024;  // kB
    }
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc != 3) return std::fprintf(stderr, "usage: oom_probe MODEL EXTRA_MB\n"), 2;
    const std::size_t limit = address_space_in_use() + std::stoull(argv[2]) * 1'000'000;
    const rlimit address_space{limit, limit};
    if (::setrlimit(RLIMIT_AS, &address_space) != 0) return std::perror("setrlimit"), 2;
    fxr::host::LoadedBody body;
    std::string source;
    if (auto r = fxr::host::load_model(std::string(argv[1]), {}, body, source); !r) {
        std::printf("%s\n", r.error().c_str());
        return 1;
    }
    std::printf("loaded %zu vertices\n", body.vertex_count());
    return 0;
}
