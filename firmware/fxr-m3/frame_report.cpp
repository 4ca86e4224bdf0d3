#include "frame_report.hpp"

#include <cstring>
#include <span>

#include <fxr/frame_hash.hpp>
#include "semihosting.hpp"

extern "C" [[gnu::noinline, gnu::used]] void fxr_frame_begin() { asm volatile(""); }
extern "C" [[gnu::noinline, gnu::used]] void fxr_frame_end() { asm volatile(""); }

namespace fxr::baremetal {

bool FrameSelection::read(const char* const* bodies, std::size_t body_count) {
    if (!command_line(text_, sizeof text_)) {
        write0("cannot read the semihosting command line (more than 255 characters?)\n");
        return false;
    }
    // Words separated by spaces; the first is the program's name.
    bool first = true;
    for (char* word = text_; *word != '\0';) {
        char* end = word;
        while (*end != '\0' && *end != ' ') ++end;
        const bool last = *end == '\0';
        *end = '\0';
        if (first || *word == '\0') {
            first = false;
        } else if (std::strcmp(word, "compare") == 0) {
            compare_ = true;
        } else {
            bool known = false;
            for (std::size_t m = 0; m < kModeCount; ++m) {
                if (std::strcmp(word, kModes[m].name) == 0) {
                    modes_[m] = true;
                    any_mode_ = true;
                    known = true;
                }
            }
            for (std::size_t b = 0; b < body_count && !known; ++b) {
                if (std::strcmp(word, bodies[b]) == 0 && body_count_ < kMaxWords) {
                    bodies_[body_count_++] = bodies[b];
                    known = true;
                }
            }
            if (!known) {
                write0("unknown word on the command line (not a baked body, a mode or `compare`): ");
                write0(word);
                write0("\n");
                return false;
            }
        }
        if (last) break;
        word = end + 1;
    }
    return true;
}

bool FrameSelection::wants(const char* body, const FrameMode& mode, bool surface) const {
    bool body_named = body_count_ == 0;
    for (std::size_t b = 0; b < body_count_; ++b) body_named = body_named || std::strcmp(bodies_[b], body) == 0;
    if (!body_named || (mode.surfaces_only && !surface)) return false;
    if (!any_mode_) return true;
    for (std::size_t m = 0; m < kModeCount; ++m) {
        if (&kModes[m] == &mode) return modes_[m];
    }
    return false;
}

void write_frame_name(const char* body, const FrameMode& mode, const char* failure) {
    write0(body);
    write0(" ");
    write0(mode.name);
    if (failure != nullptr) {
        write0(": cannot render: ");
        write0(failure);
        write0("\n");
    }
}

void write_hash_and_drawn(const std::uint16_t* pixels, std::size_t count, std::uint32_t drawn) {
    char hash[17], drawn_text[11];
    hex64(frame_hash(std::span<const std::uint16_t>{pixels, count}), hash);
    decimal(drawn, drawn_text);
    write0(" fnv1a64 ");
    write0(hash);
    write0(" drawn ");
    write0(drawn_text);
}

}  // namespace fxr::baremetal
