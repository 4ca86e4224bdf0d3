// Whole-file reading and all-or-nothing writing for the host tools.
#pragma once

#include <functional>
#include <iosfwd>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "result.hpp"

namespace fxr::host {

// The whole regular file's bytes, or the problem ("PATH: reason"); a FIFO, device or directory is
// refused without blocking.
// The file is read into one allocation of its size; when that fails the problem says how much was
// needed ("PATH: out of memory: reading it needs 412.3 MB").
Result<std::string> read_file(const std::string& path);

// "412.3 MB" (10^6 bytes), for messages.
std::string megabytes(std::size_t bytes);

struct OutputFile {
    std::string path;
    std::vector<unsigned char> bytes;
};

// Writes each file to a new temporary file beside it, and only when every one is written renames
// them over their paths: a reader never sees a half-written file, and a failure leaves none of them
// (nor any temporary) behind. An existing path that is not a regular file (a FIFO, a device, a
// directory) is refused before anything is written. A failure's problem says which file and why.
// `report`, where given, runs once every temporary is written and before the renames: it writes
// the program's report of them (standard output) and says whether that reached its stream; if not,
// nothing is renamed and the problem is kReportFailed (a run whose report fails leaves no file).
using ReportBeforeRename = std::function<bool()>;
Result<> write_files_atomic(std::span<const OutputFile> files, const ReportBeforeRename& report = {});
Result<> write_file_atomic(const std::string& path, std::span<const unsigned char> bytes);

// Whether write_files_atomic can write `path`, checked before any work: the problem where it cannot
// (a missing directory, a file in its place, a directory that takes no new file, `path` an existing
// non-regular file), in its words ("nodir/x.ppm: cannot create a file in nodir: No such file or
// directory"); a success when it looks writable. The write can still fail (a full disk), and
// reports so then.
Result<> check_output(const std::string& path);
// The problem of a report that did not reach standard output.
inline constexpr std::string_view kReportFailed = "standard output: cannot write the report (no file written)";
// write_files_atomic with `report` written to `out` before the renames; on failure says so on `err`
// as PROGRAM ("fxr render"): "cannot write to standard output (no WHAT written)" where the report
// failed, else "cannot write " and the problem.
bool write_files_reporting(std::span<const OutputFile> files, const std::string& report, std::ostream& out,
                           std::ostream& err, std::string_view program, std::string_view what);

// True when `output` exists and is the same file as `input` (the same device and inode, whatever
// the names: links, "./m.obj", "../d/m.obj"): writing it would destroy the input.
bool same_existing_file(const std::string& output, const std::string& input);
// The problem "refusing to write OUTPUT: it is the ROLE INPUT" when it is, else a success.
Result<> check_not_input(const std::string& output, const std::string& input, std::string_view role);

enum class ImageFormat { ppm, png, gif };
// The format a file name asks for: .ppm, .png or .gif (animations), in any case; none for any other name.
std::optional<ImageFormat> image_format(std::string_view path);

}  // namespace fxr::host
