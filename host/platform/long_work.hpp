// Long work (fxr render --turntable, fxr compare --grid): its progress on a terminal, and a clean
// stop on Ctrl-C (SIGINT) or SIGTERM: the work ends at the next step and writes nothing, since
// every output is written whole at the end (file_io.hpp).
#pragma once

#include <chrono>
#include <csignal>
#include <cstddef>
#include <iosfwd>
#include <string>
#include <string_view>

namespace fxr::host {

class LongWork {
public:
    // `total` steps of `unit` ("frame", "eye"). SIGINT and SIGTERM set a flag while this object
    // lives (the previous handlers come back with its end). Progress is shown where `err` is the
    // process's standard error and that is a terminal; elsewhere (a pipe, a file, a test's stream)
    // nothing is printed.
    LongWork(std::ostream& err, std::string_view program, std::string_view unit, std::size_t total);
    ~LongWork();
    LongWork(const LongWork&) = delete;
    LongWork& operator=(const LongWork&) = delete;

    // After `done` of the steps: false once a stop was asked. On a terminal it rewrites one line,
    // "fxr render: frame 12 of 3600, 0:45 elapsed, about 13:20 left", at most four times a second.
    bool step(std::size_t done);
    // The message of a stopped run: "stopped by signal after 12 of 3600 frames; nothing written".
    std::string stopped_message() const;
    // Takes the progress line away (before a message on the same stream; the end does it too).
    void clear_line();

private:
    std::ostream& err_;
    std::string program_, unit_;
    std::size_t total_, done_ = 0;
    bool terminal_;
    bool shown_ = false;
    std::chrono::steady_clock::time_point start_, last_shown_;
    struct sigaction previous_int_ {
    }, previous_term_{};
};

}  // namespace fxr::host
