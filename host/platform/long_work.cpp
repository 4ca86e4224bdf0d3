#include "long_work.hpp"

#include <iostream>
#include <unistd.h>

namespace fxr::host {
namespace {

volatile std::sig_atomic_t stop_asked = 0;

extern "C" void ask_stop(int) { stop_asked = 1; }

// "0:45", "13:20", "2:05:07".
std::string clock_text(std::chrono::steady_clock::duration d) {
    const auto seconds = std::chrono::duration_cast<std::chrono::seconds>(d).count();
    const auto two = [](long long v) { return (v < 10 ? "0" : "") + std::to_string(v); };
    if (seconds >= 3600) return std::to_string(seconds / 3600) + ":" + two(seconds / 60 % 60) + ":" + two(seconds % 60);
    return std::to_string(seconds / 60) + ":" + two(seconds % 60);
}

}  // namespace

LongWork::LongWork(std::ostream& err, std::string_view program, std::string_view unit, std::size_t total)
    : err_(err),
      program_(program),
      unit_(unit),
      total_(total),
      terminal_(&err == &std::cerr && ::isatty(STDERR_FILENO) == 1),
      start_(std::chrono::steady_clock::now()),
      last_shown_(start_) {
    stop_asked = 0;
    struct sigaction action {};
    action.sa_handler = ask_stop;
    sigemptyset(&action.sa_mask);
    ::sigaction(SIGINT, &action, &previous_int_);
    ::sigaction(SIGTERM, &action, &previous_term_);
}

LongWork::~LongWork() {
    clear_line();
    ::sigaction(SIGINT, &previous_int_, nullptr);
    ::sigaction(SIGTERM, &previous_term_, nullptr);
}

bool LongWork::step(std::size_t done) {
    done_ = done;
    if (stop_asked != 0) return false;
    if (!terminal_) return true;
    const auto now = std::chrono::steady_clock::now();
    if (shown_ && now - last_shown_ < std::chrono::milliseconds(250) && done < total_) return true;
    last_shown_ = now;
    const auto elapsed = now - start_;
    std::string line = program_ + ": " + unit_ + " " + std::to_string(done) + " of " + std::to_string(total_) + ", " +
                       clock_text(elapsed) + " elapsed";
    if (done > 0 && done < total_) {
        const auto left = elapsed * static_cast<long long>(total_ - done) / static_cast<long long>(done);
        line += ", about " + clock_text(left) + " left";
    }
    err_ << '\r' << line << "\033[K" << std::flush;
    shown_ = true;
    return true;
}

std::string LongWork::stopped_message() const {
    return "stopped by signal after " + std::to_string(done_) + " of " + std::to_string(total_) + " " + unit_ +
           "s; nothing written";
}

void LongWork::clear_line() {
    if (!shown_) return;
    err_ << "\r\033[K" << std::flush;
    shown_ = false;
}

}  // namespace fxr::host
