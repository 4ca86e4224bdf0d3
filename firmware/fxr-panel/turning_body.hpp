// Frames of the body turning: frame k is the scene of the body turned by k times the turn step under
// the lights, which stay (fxr::turned_body), rendered by the core into an RGB565 frame with
// per-frame scratch held here.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include <fxr/fxr.hpp>

#include "loaded_body.hpp"
#include "scene_options.hpp"
#include "result.hpp"

namespace fxr::panel {

class TurningBody {
public:
    // `scene` gives the scene and colours; the frame is width x height.
    TurningBody(const host::LoadedBody& body, const host::SceneOptions& scene, int width, int height,
                std::int32_t turn_deg_q16);

    host::Result<> render(std::uint64_t frame_index);
    // Frame k's scene: the body turned by k times the turn step (turned_body).
    Scene scene_at(std::uint64_t frame_index) const;
    std::span<const std::uint16_t> pixels() const { return pixels_; }

private:
    const host::LoadedBody& body_;
    Scene scene_;
    int width_, height_;
    std::int32_t turn_deg_q16_;
    Palette palette_;
    std::uint16_t background_;
    std::vector<std::uint16_t> pixels_, depth_, intensities_;
    std::vector<ScreenVertex> screen_;
    std::vector<std::uint32_t> drawn_faces_;
};

}  // namespace fxr::panel
