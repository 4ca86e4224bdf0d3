// Whole-file reading and all-or-nothing writing for the host tools.
#pragma once

#include <span>
#include <string>

namespace fxr::host {

// Reads the whole file into `text`. On failure returns false and sets `error` ("PATH: reason").
bool read_file(const std::string& path, std::string& text, std::string& error);

// Writes `bytes` to a temporary file beside `path`, then renames it over `path`: a reader never sees
// a half-written file and a failure leaves nothing behind. On failure returns false and sets `error`.
bool write_file_atomic(const std::string& path, std::span<const unsigned char> bytes, std::string& error);

} // namespace fxr::host
