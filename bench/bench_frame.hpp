// One case of the bench (a body, the reference scene of `fxr render --preset bench` in one mode at
// one size) and the frame buffers its renderers draw into: the core, the float twin and the GLM
// reference, each from a cleared frame.
#pragma once

#include <cstdint>
#include <vector>

#include "bench_body.hpp"
#include "float_target.hpp"
#include "render_command.hpp"
#include <fxr/target.hpp>

namespace fxr::bench {

// The reference scene (RenderOptions::apply_bench_preset) in `mode` at `size`.
host::RenderOptions bench_options(ShadeMode mode, FrameSize size);

class BenchFrame {
public:
    BenchFrame(const BenchBody& body, const host::RenderOptions& options);
    BenchFrame(const BenchFrame&) = delete;
    BenchFrame& operator=(const BenchFrame&) = delete;

    // Colour to the background, depth to far: the state each renderer starts a frame from.
    void clear();
    Status render_core(RenderStats& stats);
    Status render_twin(RenderStats& stats);
    Status render_glm(host::ReferenceFrame& frame) const;

    // The pixels of the body in the frame drawn last (the figure of the bench's pixels/s): in the
    // filled modes those whose depth is nearer than far, in wire those not of the background
    // colour (the preset's white body on grey 40).
    std::size_t covered_pixels() const;
    const std::vector<std::uint16_t>& colour() const { return colour_; }

private:
    const BenchBody& body_;
    host::RenderOptions options_;
    Palette palette_;
    std::uint16_t background_;
    std::vector<std::uint16_t> colour_, depth_;
    std::vector<ScreenVertex> core_screen_;
    std::vector<std::uint16_t> core_intensity_;
    std::vector<std::uint32_t> core_drawn_faces_;
    std::vector<FloatScreenVertex> twin_screen_;
    std::vector<float> twin_intensity_;
    Rgb565Target core_target_;
    FloatRgb565Target twin_target_;
};

}  // namespace fxr::bench
