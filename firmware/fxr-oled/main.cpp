// The LM3S6965 program: a body baked into flash (baked_bodies.hpp, from `fxr bake`) turning in
// front of the eye, rendered in bands of kBandRows rows of 4-bit grey (fxr::Gray4Target) and each
// band streamed to the evaluation board's SSD0323 OLED over SSI0 as soon as it is finished: the
// frame never exists whole in RAM, only one band (at the default 32 rows, 2 KB of pixels and 8 KB
// of depth) and the body's per-vertex scratch. 64 KB of SRAM hold it all (lm3s6965.ld).
//
// What it renders comes from the semihosting command line (qemu: -semihosting-config
// enable=on,arg=fxr-oled,arg=BODY,arg=FRAMES[,arg=whole][,arg=exit]): frames 1 to FRAMES of BODY,
// frame k with the body turned (k - 1) x kTurnDeg about the vertical under a fixed light
// (fxr::turned_body); from frame 2 on, each row sends only the bytes that may have changed
// (oled/ink_rows.hpp) unless `whole` is given. After each frame it writes over semihosting
//   frame K done: ssi C command bytes, D data bytes, stack S bytes; view --eye 0,0.6,3 --window HALF --turn DEG
// and after the last it idles (wfi) with the frame on the display, for a reader to take (qemu's
// screendump; tests/oled/oled_test.sh), or with `exit` ends the run (count_oled.sh). The host renders the same frame with
//   fxr render MODEL --size 128x64 --pixels gray4 --background 000000 VIEW...
//
// fxr_frame_begin() and fxr_frame_end() bracket each frame, rendering and sending, so that
// count_oled.sh counts its instructions from qemu's execution log.
#include <cstdint>
#include <cstring>

#include <fxr/fxr.hpp>

#include "baked_bodies.hpp"
#include "band_sender.hpp"
#include "semihosting.hpp"
#include "ssi0_transport.hpp"

extern "C" std::uint32_t __stack_bottom[], __stack_top[];  // lm3s6965.ld

extern "C" [[gnu::noinline, gnu::used]] void fxr_frame_begin() { asm volatile(""); }
extern "C" [[gnu::noinline, gnu::used]] void fxr_frame_end() { asm volatile(""); }

namespace {

using namespace fxr;
using namespace fxr::literals;
using Display = oled::Ssd0323<lm3s6965::Ssi0Transport>;

constexpr int kWidth = oled::kSsd0323Width;    // 128
constexpr int kHeight = oled::kSsd0323Height;  // 64
// Rows per band (FXR_OLED_BAND_ROWS, CMakeLists.txt): each band costs 64 x rows bytes of pixels
// and 256 x rows of depth, and projects the body again (render() per band; render_bands' bins,
// 12 bytes a triangle, would not fit beside the teddy's scratch).
constexpr int kBandRows = FXR_OLED_BAND_ROWS;
static_assert(kBandRows >= 1 && kBandRows <= kHeight);
constexpr std::size_t kBandPixels = std::size_t{kWidth} * kBandRows;
constexpr std::uint32_t kTurnDeg = 6;  // whole degrees per frame

// In SRAM (.bss): one band, the scratch of the largest baked body, the ink of each display row.
std::uint8_t band_bytes[kBandPixels / 2];
std::uint16_t band_depth_q16[kBandPixels];
ScreenVertex screen_vertices[baremetal::kMaxBakedVertices];
std::uint16_t vertex_intensities_q8[baremetal::kMaxBakedVertices];
oled::ByteSpan shown_ink[kHeight];

// The view of each body: the lab's projection with the square [-half, half]^2 through the body's
// centre on the 64 rows (a body placed in [-1, 1]: the teddy's height fills them; the cube's
// corners need 1.8); 1.5 for a body not named here.
// `half` says it as `fxr render` options.
struct BodyView {
    const char* body;
    Q16 window_half;
    const char* half;
};
constexpr BodyView kView[] = {
    {"teddy", 1.1_q16, "1.1"}, {"kocka", 1.8_q16, "1.8"}, {"dice", 1.8_q16, "1.8"}, {nullptr, 1.5_q16, "1.5"}};
constexpr Vec3q16 kEye{0_q16, 0.6_q16, 3_q16};
constexpr const char* kEyeOption = "--eye 0,0.6,3";

const BodyView& view_of(const char* body) {
    const BodyView* v = kView;
    while (v->body != nullptr && std::strcmp(v->body, body) != 0) ++v;
    return *v;
}

// Frame k's turn, (k - 1) x kTurnDeg modulo 360 degrees.
std::uint32_t turn_degrees(std::uint32_t frame) { return (frame - 1) % 360 * kTurnDeg % 360; }

Scene scene_of(const BodyView& view, std::uint32_t frame) {
    Scene scene;
    scene.camera.eye = kEye;
    scene.camera.projection = Projection::lab_window(view.window_half);
    return turned_body(scene, Q16{static_cast<std::int32_t>(turn_degrees(frame) << 16)});  // the light stays
}

// The stack's high-water mark: its words below the current frame filled with a mark at start, the
// deepest one overwritten since then says how deep it went.
constexpr std::uint32_t kStackMark = 0x5AC4DA7Au;
[[gnu::noinline]] void mark_stack() {
    std::uint32_t here;
    asm volatile("mov %0, sp" : "=r"(here));
    for (std::uint32_t* word = __stack_bottom; reinterpret_cast<std::uintptr_t>(word) < here - 64; ++word)
        *word = kStackMark;
}
std::uint32_t stack_used() {
    const std::uint32_t* word = __stack_bottom;
    while (*word == kStackMark) ++word;
    return static_cast<std::uint32_t>(reinterpret_cast<std::uintptr_t>(__stack_top) -
                                      reinterpret_cast<std::uintptr_t>(word));
}

void say(const char* a, const char* b = "", const char* c = "") {
    baremetal::write0(a);
    baremetal::write0(b);
    baremetal::write0(c);
}

// The command line: PROGRAM BODY FRAMES [whole] [exit], split in place.
struct Request {
    const char* body = nullptr;
    std::uint32_t frames = 0;
    bool whole = false;  // every row whole in every frame
    bool exit = false;   // end the run after the last frame instead of idling
};
bool parse_request(char* line, Request& request) {
    constexpr int kMaxWords = 5;
    const char* words[kMaxWords] = {};
    int count = 0;
    for (char* p = line; *p != '\0';) {
        while (*p == ' ') *p++ = '\0';
        if (*p == '\0') break;
        if (count == kMaxWords) return false;
        words[count++] = p;
        while (*p != ' ' && *p != '\0') ++p;
    }
    if (count < 3) return false;
    for (int w = 3; w < count; ++w) {
        if (std::strcmp(words[w], "whole") == 0)
            request.whole = true;
        else if (std::strcmp(words[w], "exit") == 0)
            request.exit = true;
        else
            return false;
    }
    request.body = words[1];
    std::uint32_t frames = 0;
    for (const char* d = words[2]; *d != '\0'; ++d) {
        if (*d < '0' || *d > '9' || frames > 100000) return false;
        frames = frames * 10 + static_cast<std::uint32_t>(*d - '0');
    }
    request.frames = frames;
    return frames > 0;
}

// One frame, band by band: each rendered, then its rows sent while the next waits. Not inlined:
// count_oled.sh counts what runs between the markers outside main.
[[gnu::noinline]] bool render_and_send(const Body& body, const Scene& scene, Display& display, oled::InkRows* ink) {
    const FrameScratch scratch{{screen_vertices, body.positions.size()},
                               {vertex_intensities_q8, body.positions.size()}};
    for (int first = 0; first < kHeight; first += kBandRows) {
        Gray4Target band{band_bytes, band_depth_q16, kWidth, kHeight, {first, first + kBandRows}, 0};
        band.clear();
        const Status status = render(body, scene, scratch, band);
        if (status != Status::ok) return say("cannot render: ", status_text(status), "\n"), false;
        const panel::PanelStatus sent = oled::send_band(display, ink, band);
        if (sent != panel::PanelStatus::ok) return say("cannot send: ", panel::status_text(sent), "\n"), false;
    }
    return true;
}

}  // namespace

int main() {
    char line[128];
    Request request;
    if (!baremetal::command_line(line, sizeof line) || !parse_request(line, request)) {
        say("usage (semihosting arguments): fxr-oled BODY FRAMES [whole] [exit]\n");
        return 1;
    }
    const baremetal::BakedBody* baked = nullptr;
    for (const baremetal::BakedBody& b : baremetal::kBakedBodies) {
        if (std::strcmp(b.name, request.body) == 0) baked = &b;
    }
    if (baked == nullptr) return say("no baked body named ", request.body, "\n"), 1;

    mark_stack();
    lm3s6965::Ssi0Transport transport;
    transport.begin();
    Display display(transport);
    if (display.start() != panel::PanelStatus::ok) return say("cannot start the display\n"), 1;
    oled::InkRows ink(shown_ink, kWidth / 2);
    const BodyView& view = view_of(baked->name);
    for (std::uint32_t frame = 1; frame <= request.frames; ++frame) {
        display.reset_counts();
        fxr_frame_begin();
        const bool ok = render_and_send(*baked->body, scene_of(view, frame), display, request.whole ? nullptr : &ink);
        fxr_frame_end();
        if (!ok) return 1;
        char number[11], commands[11], data[11], turn[11], stack[11];
        baremetal::decimal(frame, number);
        baremetal::decimal(display.counts().command_bytes, commands);
        baremetal::decimal(display.counts().data_bytes, data);
        baremetal::decimal(turn_degrees(frame), turn);
        baremetal::decimal(stack_used(), stack);
        say("frame ", number, " done: ssi ");
        say(commands, " command bytes, ", data);
        say(" data bytes, stack ", stack, " bytes; view ");
        say(kEyeOption, " --window ");
        say(view.half, " --turn ", turn);
        say("\n");
    }
    if (request.exit) return 0;
    for (;;) asm volatile("wfi");
}
