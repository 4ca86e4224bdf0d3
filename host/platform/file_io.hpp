// Whole-file reading and all-or-nothing writing for the host tools.
#pragma once

#include <span>
#include <string>
#include <vector>

namespace fxr::host {

// Reads the whole regular file into `text`. On failure returns false and sets `error` ("PATH:
// reason"); a FIFO, device or directory is refused without blocking.
bool read_file(const std::string& path, std::string& text, std::string& error);

struct OutputFile {
    std::string path;
    std::vector<unsigned char> bytes;
};

// Writes each file to a new temporary file beside it, and only when every one is written renames
// them over their paths: a reader never sees a half-written file, and a failure leaves none of them
// (nor any temporary) behind. An existing path that is not a regular file (a FIFO, a device, a
// directory) is refused before anything is written. On failure returns false and sets `error`.
bool write_files_atomic(std::span<const OutputFile> files, std::string& error);
bool write_file_atomic(const std::string& path, std::span<const unsigned char> bytes, std::string& error);

} // namespace fxr::host
