// What the two Cortex-M programs share (main.cpp: the core; twin_main.cpp: the bench's float twin):
// the frame markers that bench/arm_counts.sh counts between, the frames a run is asked for, and the
// numbers they print over semihosting.
#pragma once

#include <cstdint>

#include <span>

#include <fxr/body.hpp>
#include <fxr/scene.hpp>

// fxr_frame_begin() and fxr_frame_end() bracket each render call and nothing else, so that
// bench/arm_counts.sh counts the instructions of that call alone from qemu's execution log.
extern "C" void fxr_frame_begin();
extern "C" void fxr_frame_end();

namespace fxr::baremetal {

// The frames of a body: the bench scene (fxr::bench_scene) in each shading mode, and for a body with
// a surface (a textured one) its Gouraud frame unlit too (`fxr render --preset bench --mode gouraud
// --textures unlit`: the texel alone) and with its textures sampled bilinear (`--sampling
// bilinear`; the body as baked samples them nearest).
struct FrameMode {
    const char* name;
    ShadeMode shade;
    TextureUse textures;
    bool surfaces_only;     // rendered for bodies with a surface only
    bool bilinear = false;  // every texture of the body sampled bilinear (with_bilinear_textures)
};
inline constexpr FrameMode kModes[] = {{"wire", ShadeMode::wire, TextureUse::lit, false},
                                       {"flat", ShadeMode::flat, TextureUse::lit, false},
                                       {"gouraud", ShadeMode::gouraud, TextureUse::lit, false},
                                       {"phong", ShadeMode::phong, TextureUse::lit, false},
                                       {"unlit", ShadeMode::gouraud, TextureUse::unlit, true},
                                       {"bilinear", ShadeMode::gouraud, TextureUse::lit, true, true}};
inline constexpr std::size_t kModeCount = sizeof kModes / sizeof kModes[0];

// `body` with every texture sampled bilinear, its textures copied into `storage`: false where it
// has more textures than `storage` holds.
inline bool with_bilinear_textures(const Body& body, std::span<Texture> storage, Body& out) {
    if (body.textures.size() > storage.size()) return false;
    for (std::size_t k = 0; k < body.textures.size(); ++k) {
        storage[k] = body.textures[k];
        storage[k].sampling = Sampling::bilinear;
    }
    out = body;
    out.textures = storage.first(body.textures.size());
    return true;
}

// The bench scene of a frame mode.
constexpr Scene bench_scene_of(const FrameMode& mode) {
    Scene scene = bench_scene(mode.shade);
    scene.texturing.use = mode.textures;
    return scene;
}

// The frames a run renders, from the semihosting command line (qemu -append "WORD ..."): each word
// a body name or a mode name ("bunny gouraud", "teddy frog", "phong"), or `compare` (the twin
// program: compare each frame with the core's). No body named: every body; no mode named: every
// mode. An unknown word is printed and the run fails.
class FrameSelection {
public:
    // `bodies`: the names of the baked bodies. False (with a message printed) on an unknown word or a
    // command line too long to read.
    bool read(const char* const* bodies, std::size_t body_count);
    // Whether the run renders `mode` of `body`, which has a surface or not.
    bool wants(const char* body, const FrameMode& mode, bool surface) const;
    bool compare() const { return compare_; }

private:
    static constexpr std::size_t kMaxWords = 16;
    char text_[256]{};
    const char* bodies_[kMaxWords]{};
    std::size_t body_count_ = 0;
    bool modes_[kModeCount]{};
    bool any_mode_ = false;
    bool compare_ = false;
};

// Prints "BODY MODE" and, when `failure` is not null, ": cannot render: FAILURE\n".
void write_frame_name(const char* body, const FrameMode& mode, const char* failure);
// Prints " fnv1a64 HASH drawn N" of the RGB565 frame (fxr::frame_hash, fxr/frame_hash.hpp).
void write_hash_and_drawn(const std::uint16_t* pixels, std::size_t count, std::uint32_t drawn);

}  // namespace fxr::baremetal
