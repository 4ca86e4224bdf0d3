// fxr_oled_check: the host side of the LM3S6965 OLED test (oled_test.sh).
//   fxr_oled_check screendump SOCKET OUT.ppm   QMP over the unix socket SOCKET (qemu -qmp
//       unix:SOCKET,server=on,wait=off): qmp_capabilities, screendump to OUT.ppm, then quit. Waits
//       up to 10 s for the socket; fails on an "error" answer.
//   fxr_oled_check compare DUMP.ppm HOST.ppm   DUMP is qemu's 512x256 screendump of the SSD0323
//       (each display pixel a 4x4 block), HOST the 128x64 frame of `fxr render --pixels gray4`;
//       every pixel of DUMP must equal its block's pixel of HOST, and every HOST pixel be a grey
//       17 n. Prints the grey levels seen.
//   fxr_oled_check png DUMP.ppm OUT.png          the dump as PNG (firmware/fxr-oled/README.md's).
#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

#include <cctype>
#include <cerrno>
#include <chrono>
#include <cstdint>
#include <cstring>
#include <iostream>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "file_io.hpp"
#include "png.hpp"
#include "result.hpp"
#include "unique_fd.hpp"

namespace {

using fxr::panel::UniqueFd;

// ---- QMP ----

// One line (QMP's messages end with "\r\n") from `fd`; false at the end of the stream.
bool read_line(int fd, std::string& line) {
    line.clear();
    char c;
    while (true) {
        const ssize_t n = ::read(fd, &c, 1);
        if (n <= 0) return false;
        if (c == '\n') return true;
        line += c;
    }
}

bool send_all(int fd, const std::string& text) {
    std::size_t sent = 0;
    while (sent < text.size()) {
        const ssize_t n = ::write(fd, text.data() + sent, text.size() - sent);
        if (n <= 0) return false;
        sent += static_cast<std::size_t>(n);
    }
    return true;
}

// Sends a command, then reads lines until its answer ("return" or "error"; events are skipped).
fxr::host::Result<> execute(int fd, const std::string& command) {
    if (!send_all(fd, command + "\r\n")) return fxr::host::fail("cannot send " + command);
    std::string line;
    while (read_line(fd, line)) {
        if (line.find("\"return\"") != std::string::npos) return {};
        if (line.find("\"error\"") != std::string::npos) return fxr::host::fail(command + ": " + line);
    }
    return fxr::host::fail("the connection closed before the answer to " + command);
}

int screendump(const std::string& socket_path, const std::string& out) {
    sockaddr_un address{};
    address.sun_family = AF_UNIX;
    if (socket_path.size() >= sizeof address.sun_path) return std::cerr << "fxr_oled_check: socket path too long\n", 2;
    std::memcpy(address.sun_path, socket_path.c_str(), socket_path.size() + 1);
    UniqueFd fd;
    for (int attempt = 0; attempt < 200 && !fd; ++attempt) {
        UniqueFd s(::socket(AF_UNIX, SOCK_STREAM, 0));
        if (!s) return std::cerr << "fxr_oled_check: socket: " << std::strerror(errno) << "\n", 1;
        if (::connect(s.get(), reinterpret_cast<const sockaddr*>(&address), sizeof address) == 0) {
            fd = std::move(s);
        } else {
            std::this_thread::sleep_for(std::chrono::milliseconds(50));
        }
    }
    if (!fd) return std::cerr << "fxr_oled_check: cannot connect to " << socket_path << " within 10 s\n", 1;
    std::string greeting;
    if (!read_line(fd.get(), greeting) || greeting.find("\"QMP\"") == std::string::npos) {
        return std::cerr << "fxr_oled_check: no QMP greeting on " << socket_path << "\n", 1;
    }
    // The file name goes into JSON as it is: refuse what would need escaping.
    if (out.find_first_of("\"\\") != std::string::npos) return std::cerr << "fxr_oled_check: bad file name\n", 2;
    fxr::host::Result<> done = execute(fd.get(), R"({"execute":"qmp_capabilities"})");
    if (done) done = execute(fd.get(), R"({"execute":"screendump","arguments":{"filename":")" + out + "\"}}");
    if (!done) return std::cerr << "fxr_oled_check: " << done.error() << "\n", 1;
    static_cast<void>(execute(fd.get(), R"({"execute":"quit"})"));  // qemu may close before it answers
    return 0;
}

// ---- the images ----

struct Image {
    int width = 0, height = 0;
    std::vector<unsigned char> rgb;  // 3 bytes a pixel
};

// A binary PPM with maxval 255 (what qemu's screendump and fxr render write).
fxr::host::Result<> read_ppm(const std::string& path, Image& image) {
    const fxr::host::Result<std::string> file = fxr::host::read_file(path);
    if (!file) return fxr::host::fail(file.error());
    const std::string& bytes = *file;
    std::size_t at = 0;
    std::string fields[4];
    for (std::string& field : fields) {
        while (at < bytes.size() && std::isspace(static_cast<unsigned char>(bytes[at]))) ++at;
        while (at < bytes.size() && !std::isspace(static_cast<unsigned char>(bytes[at]))) field += bytes[at++];
    }
    ++at;
    const auto is_size = [](const std::string& f) {
        return !f.empty() && f.size() <= 4 && f.find_first_not_of("0123456789") == std::string::npos;
    };
    if (fields[0] != "P6" || !is_size(fields[1]) || !is_size(fields[2]) || fields[3] != "255") {
        return fxr::host::fail(path + ": not a binary PPM with maxval 255");
    }
    image.width = std::stoi(fields[1]);
    image.height = std::stoi(fields[2]);
    const std::size_t size = 3 * static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height);
    if (bytes.size() != at + size) return fxr::host::fail(path + ": raster size does not match the header");
    image.rgb.assign(bytes.begin() + static_cast<std::ptrdiff_t>(at), bytes.end());
    return {};
}

int compare(const std::string& dump_path, const std::string& host_path) {
    constexpr int kBlock = 4;  // the model's MAGNIFY
    Image dump, host;
    fxr::host::Result<> read = read_ppm(dump_path, dump);
    if (read) read = read_ppm(host_path, host);
    if (!read) return std::cerr << "fxr_oled_check: " << read.error() << "\n", 1;
    if (host.width != 128 || host.height != 64 || dump.width != kBlock * host.width ||
        dump.height != kBlock * host.height) {
        std::cerr << "fxr_oled_check: the dump is " << dump.width << "x" << dump.height << ", the host frame "
                  << host.width << "x" << host.height << " (expected 512x256 and 128x64)\n";
        return 1;
    }
    std::set<int> levels;
    for (std::size_t i = 0; i < host.rgb.size(); i += 3) {
        const int grey = host.rgb[i];
        if (host.rgb[i + 1] != grey || host.rgb[i + 2] != grey || grey % 17 != 0) {
            return std::cerr << "fxr_oled_check: " << host_path << ": pixel " << i / 3 << " is not a grey 17 n\n", 1;
        }
        levels.insert(grey / 17);
    }
    long mismatches = 0;
    std::string first;
    for (int y = 0; y < dump.height; ++y) {
        for (int x = 0; x < dump.width; ++x) {
            const std::size_t d =
                3 * (static_cast<std::size_t>(y) * static_cast<std::size_t>(dump.width) + static_cast<std::size_t>(x));
            const std::size_t h = 3 *
                                  (static_cast<std::size_t>(y / kBlock) * 128 + static_cast<std::size_t>(x / kBlock));
            if (std::memcmp(&dump.rgb[d], &host.rgb[h], 3) == 0) continue;
            if (mismatches++ == 0) {
                first = "display pixel (" + std::to_string(x / kBlock) + "," + std::to_string(y / kBlock) +
                        "): board grey " + std::to_string(dump.rgb[d]) + ", host grey " + std::to_string(host.rgb[h]);
            }
        }
    }
    if (mismatches != 0) {
        std::cerr << "fxr_oled_check: " << mismatches
                  << " of the dump's 131072 pixels differ from the host's frame; first at " << first << "\n";
        return 1;
    }
    std::cout << "every pixel equal (" << levels.size() << " grey levels)\n";
    return 0;
}

int to_png(const std::string& dump_path, const std::string& out) {
    Image dump;
    fxr::host::Result<> done = read_ppm(dump_path, dump);
    if (done) done = fxr::host::write_file_atomic(out, fxr::host::encode_png_rgb888(dump.rgb, dump.width, dump.height));
    if (!done) return std::cerr << "fxr_oled_check: " << done.error() << "\n", 1;
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    const std::vector<std::string> args(argv + 1, argv + argc);
    if (args.size() == 3 && args[0] == "screendump") return screendump(args[1], args[2]);
    if (args.size() == 3 && args[0] == "compare") return compare(args[1], args[2]);
    if (args.size() == 3 && args[0] == "png") return to_png(args[1], args[2]);
    std::cerr << "usage: fxr_oled_check screendump SOCKET OUT.ppm | compare DUMP.ppm HOST.ppm | png DUMP.ppm OUT.png\n";
    return 2;
}
